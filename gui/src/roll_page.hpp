#pragma once
// The roll page: coupled roll in regular beam seas (assess::runRoll off the GUI thread),
// frozen and granular cargo, the hull section with its waterline and hold, the roll-angle
// history of both cargo models overlaid, the response metrics and the capsize status.
#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

#include "bulkshift/assess/roll.hpp"
#include "job_runner.hpp"
#include "run_panel.hpp"

class QLabel;
class QPushButton;
class QTableWidget;

namespace bulkshift::gui {

class Project;
class HullView;
class SvgView;

class RollPage final : public QWidget {
  Q_OBJECT
 public:
  explicit RollPage(Project& project, QWidget* parent = nullptr);
  ~RollPage() override;
  bool run(assess::CargoMode mode, const QStringList& edits = {}, QString* error = nullptr);
  void cancel();
  bool isRunning() const;
  QString stageText() const;
  QString statusText() const;
  /// The warnings of the last run on show beneath the status line, as the service gave them
  /// ("path: message"; those of the ProgressSink and of RollResult::warnings, each once, in order).
  QStringList warningsShown() const;
  /// Live views of the last run: observer samples received and frames drawn.
  int liveSamples() const { return m_liveSamples; }
  int liveFrames() const { return m_liveFrames; }
  /// The response table (rows: the quantities of result.json; columns: name, frozen, granular).
  const QTableWidget* metricsTable() const { return m_metrics; }

 signals:
  void runningChanged(bool running);
  void runFinished(bool cancelled, const QString& error);

 private:
  /// The two Run buttons enabled while the project is a roll case and nothing runs; Cancel
  /// while something runs.
  void updateButtons();
  void onFinished();
  void loadFromProject();
  void showResults();
  void onLiveSample(double t, double phi, core::Vec2 com);
  void onLiveFrame(const std::shared_ptr<const assess::RollFrame>& f);
  void showLiveHistory();
  void setStatus(const QString& text, bool error = false);
  Project& m_project;
  RunPanel m_panel;  ///< Cancel, progress, stage, status and warnings
  QPushButton *m_runFrozen = nullptr, *m_runGranular = nullptr;
  QLabel* m_capsize = nullptr;
  HullView* m_hull = nullptr;
  SvgView* m_history = nullptr;
  QTableWidget* m_metrics = nullptr;
  QFutureWatcher<RollOutcome> m_watcher;
  assess::CargoMode m_mode = assess::CargoMode::Frozen;
  std::vector<double> m_liveT, m_livePhi;  ///< s, deg: the running case's history so far
  std::optional<core::Vec2> m_liveCom;
  QElapsedTimer m_plotClock;
  int m_liveSamples = 0, m_liveFrames = 0;
};

/// A roll result as the project keeps it: RollResult::toJson plus "history" (t_s, phi_deg,
/// at most `maxPoints` evenly picked samples).
nlohmann::json rollResultForProject(const assess::RollResult& r, std::size_t maxPoints = 2000);

}  // namespace bulkshift::gui
