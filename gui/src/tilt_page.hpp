#pragma once
// The tilting-box page: run and cancel the virtual IMSBC tilting test (assess::runTiltBySeed
// off the GUI thread), progress, the particles in the box, the CoM displacement against
// tilt, the angles per seed and their mean.
#include <QFutureWatcher>
#include <QWidget>

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "bulkshift/assess/tilt.hpp"
#include "job_runner.hpp"
#include "run_panel.hpp"

class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace bulkshift::gui {

class Project;
class ParticleView;
class SvgView;

class TiltPage final : public QWidget {
  Q_OBJECT
 public:
  explicit TiltPage(Project& project, QWidget* parent = nullptr);
  ~TiltPage() override;

  /// Starts a run of the project's tilt case with `extraSets` ("POINTER=VALUE", the CLI's
  /// --set, applied to a copy; the project is not edited). False (and `error`) if it cannot start.
  bool run(const QStringList& edits, QString* error = nullptr);
  bool run() { return run(extraSets()); }
  void cancel();
  bool isRunning() const;
  QStringList extraSets() const;
  void setExtraSets(const QStringList& sets);

  int progressValue() const;  ///< 0..1000
  QString stageText() const;
  QString statusText() const;
  /// The warnings on show beneath the status line, as the service gave them ("path: message";
  /// those of the ProgressSink and of the result's `warnings`, each once, in order).
  QStringList warningsShown() const;
  /// The result on show (last run, or read back from the project).
  const std::optional<assess::TiltResult>& result() const { return m_result; }
  QTableWidget* anglesTable() const { return m_table; }
  /// Live views of the last run: observer samples received and particle frames drawn.
  int liveSamples() const { return m_liveSamples; }
  int liveFrames() const { return m_liveFrames; }

 signals:
  void runningChanged(bool running);
  void runFinished(bool cancelled, const QString& error);

 private:
  void onProgressText(const QString& text);
  void onResult(int index);
  void onFinished();
  void showResult(const assess::TiltResult& r, bool live);
  void onLiveSample(std::size_t seedIndex, const assess::TiltSample& s);
  void onLiveFrame(std::size_t seedIndex, const std::shared_ptr<const assess::TiltSnapshot>& snap);
  /// The CoM plot of the finished seeds plus the curves of the running ones.
  void showLivePlot();
  void loadFromProject();
  void updateButtons();
  void setStatus(const QString& text, bool error = false);
  Project& m_project;
  RunPanel m_panel;  ///< Cancel, progress, stage, status and warnings
  QPushButton* m_run = nullptr;
  QSpinBox* m_seeds = nullptr;
  QLineEdit* m_sets = nullptr;
  ParticleView* m_particles = nullptr;
  SvgView* m_plot = nullptr;
  QTableWidget* m_table = nullptr;
  QFutureWatcher<TiltOutcome> m_watcher;
  std::optional<assess::TiltResult> m_result;
  std::optional<double> m_liveAngle;
  double m_motionSpeed = 0.05;
  std::size_t m_seedCount = 0;
  assess::TiltProtocol m_protocol;
  std::vector<std::uint64_t> m_seedNumbers;
  std::map<std::size_t, std::vector<assess::TiltSample>> m_live;  ///< running seeds' curves so far
  int m_liveSamples = 0, m_liveFrames = 0;
};

}  // namespace bulkshift::gui
