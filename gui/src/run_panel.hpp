#pragma once
// The run controls every page's long job shares (the tilting test, the roll, the sweep, the
// assessment), with one life cycle:
//   begin     a fresh cancel token, Cancel enabled, the bar at 0, the stage "starting", the
//             warnings cleared, the status line saying what runs;
//   cancel    the token set, the stage "cancelling" (the service stops at its next check);
//   the end   one of three, the stage saying which: failed (the error, in red), cancelled,
//             or done (the bar full).
// The page creates the widgets where its own ones would be (create(): the keyboard's tab order
// is the order of creation), places them in its layout and keeps its QFutureWatcher; follow()
// binds the watcher's progress to the bar and the stage.
#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QLabel>
#include <QObject>
#include <QProgressBar>
#include <QString>

#include "bulkshift/assess/progress.hpp"

class QPushButton;
class QWidget;

namespace bulkshift::gui {

class WarningBox;

class RunPanel {
 public:
  RunPanel() = default;
  RunPanel(const RunPanel&) = delete;
  RunPanel& operator=(const RunPanel&) = delete;
  /// Creates the widgets, children of `page`, in this order: Cancel (tool tip `cancelTip`),
  /// the bar (0..1000), the stage label (at least `stageWidth` pixels wide), the status line
  /// and, when `warningsName` is not empty, the warnings box (that object name). Once, before
  /// any other call.
  void create(QWidget* page, const QString& cancelTip, const QString& warningsName = {}, int stageWidth = 0);

  QPushButton* cancelButton() const { return m_cancel; }
  QProgressBar* progress() const { return m_progress; }
  QLabel* stage() const { return m_stage; }
  QLabel* status() const { return m_status; }
  /// nullptr when the page shows no warnings.
  WarningBox* warnings() const { return m_warnings; }

  bool running() const { return m_running; }
  /// For WarningBox::liveSink: warnings that arrive after the end are dropped.
  const bool* runningFlag() const { return &m_running; }

  /// A new run (see the top of this file); the token to hand the service.
  assess::CancelToken begin(const QString& status);
  /// Asks the running job to stop; nothing when none runs.
  void cancel();
  void failed(const QString& error);
  void cancelled(const QString& status);
  /// `stage` "" says "done".
  void done(const QString& status, const QString& stage = {});
  /// No run on show: the bar at 0, no stage.
  void clearProgress();
  void setStatus(const QString& text, bool error = false);
  /// ", 2 warnings." (WarningBox::statusSuffix and the full stop), or "." without a box.
  QString statusEnd() const;

  /// The watcher's progress value to the bar (with the time left, assess::TimeLeft, once it
  /// can be told: "42% - about 7 min left") and, with `stageText`, its text to the stage.
  template <class T>
  void follow(QFutureWatcher<T>& watcher, bool stageText = true) {
    QObject::connect(&watcher, &QFutureWatcher<T>::progressValueChanged, m_progress, [this](int v) { showProgress(v); });
    if (stageText) QObject::connect(&watcher, &QFutureWatcher<T>::progressTextChanged, m_stage, &QLabel::setText);
  }
  /// The last result the job reported (a default one if none).
  template <class T>
  static T lastOutcome(const QFutureWatcher<T>& watcher) {
    const int n = watcher.future().resultCount();
    return n > 0 ? watcher.resultAt(n - 1) : T{};
  }
  /// For the page's destructor: cancel and wait for the worker to return.
  template <class T>
  void stopAndWait(QFutureWatcher<T>& watcher) {
    m_token.cancel();
    watcher.waitForFinished();
  }

 private:
  void end(const QString& stage);
  void showProgress(int value);  ///< 0..1000
  QPushButton* m_cancel = nullptr;
  QProgressBar* m_progress = nullptr;
  QLabel *m_stage = nullptr, *m_status = nullptr;
  WarningBox* m_warnings = nullptr;
  assess::CancelToken m_token;
  bool m_running = false;
  assess::TimeLeft m_timeLeft;
  QElapsedTimer m_clock;  ///< since begin()
};

}  // namespace bulkshift::gui
