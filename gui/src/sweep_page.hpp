#pragma once
// The sweep page: roll cases over wave frequency x amplitude x cargo model (assess::runSweep
// off the GUI thread, `bulkshift sweep`), with progress and cancel; the response curves (mean
// roll amplitude and peak against w per amplitude, the seed paper's Fig. 5) and, on request,
// the critical wave amplitude A_crit(w), drawn from the SVG the service writes into the
// sweep folder; the table of cases. Finished cases stay in the folder, so a rerun resumes.
#include <QFutureWatcher>
#include <QWidget>

#include "bulkshift/assess/roll.hpp"
#include "job_runner.hpp"
#include "run_panel.hpp"

class QCheckBox;
class QDoubleSpinBox;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace bulkshift::gui {

class Project;
class SvgView;

class SweepPage final : public QWidget {
  Q_OBJECT
 public:
  explicit SweepPage(Project& project, QWidget* parent = nullptr);
  ~SweepPage() override;
  /// Starts the sweep with the page's fields (`error`: why it cannot start, the CLI's words).
  bool run(QString* error = nullptr);
  /// The table and plots of the cases already finished in the folder, running nothing
  /// (`bulkshift sweep --tabulate`): the others are "pending" rows.
  bool tabulate(QString* error = nullptr);
  void cancel();
  bool isRunning() const;
  QString stageText() const;
  /// Fields, for tests and the screenshot tour: "LO:HI:STEP" or "V,V,...".
  void setGrid(const QString& omegas, const QString& amplitudes, bool frozen, bool granular, double duration,
               bool critical = false);
  void setOutDir(const QString& dir);
  QString statusText() const;
  /// The warnings of the last sweep on show beneath the status line, as the service gave them
  /// ("path: message"; the ProgressSink's and those in the cases' results, each once, in order).
  QStringList warningsShown() const;
  int rowCount() const;
  /// The ensemble table (shown only for a sweep with fills per case): one row per case over its
  /// fills, the cells of assess::ensembleTable.
  const QTableWidget* ensembleTable() const { return m_ensembles; }
  bool hasResponsePlot() const;
  bool hasCriticalPlot() const;

 signals:
  void runningChanged(bool running);
  void runFinished(bool cancelled, const QString& error);

 private:
  /// Run (and Table so far) enabled while the project is a roll case and nothing runs; Cancel
  /// while something runs.
  void updateButtons();
  bool start(bool tabulateOnly, QString* error);
  void onFinished();
  void loadFromProject();
  void showSweep(const nlohmann::json& sweep, const QString& dir);
  void setStatus(const QString& text, bool error = false);
  Project& m_project;
  RunPanel m_panel;  ///< Cancel, progress, stage, status and warnings
  QLineEdit *m_omegas = nullptr, *m_amplitudes = nullptr, *m_outDir = nullptr;
  QCheckBox *m_frozen = nullptr, *m_granular = nullptr, *m_critical = nullptr;
  QDoubleSpinBox* m_duration = nullptr;
  QSpinBox* m_jobs = nullptr;
  QSpinBox* m_fills = nullptr;
  QPushButton *m_run = nullptr, *m_tabulate = nullptr;
  SvgView *m_response = nullptr, *m_responseGranular = nullptr, *m_criticalPlot = nullptr;
  QTableWidget* m_table = nullptr;
  QTableWidget* m_ensembles = nullptr;
  QFutureWatcher<SweepOutcome> m_watcher;
  QString m_runDir;
  bool m_tabulating = false;  ///< the job running (or last run) is a --tabulate one
};

}  // namespace bulkshift::gui
