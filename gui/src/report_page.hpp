#pragma once
// The report page: for a loading condition, runs the assessment (assess::runAssessment off
// the GUI thread, as `bulkshift assess`) and previews its report; for other documents, the
// report of the project's results. Export as self-contained HTML (rules::renderHtml), JSON
// (rules::renderJson) and PDF (gui/pdf: bulkshift_pdf, the same renderer as
// `bulkshift assess --format pdf`).
#include <QFutureWatcher>
#include <QWidget>

#include <memory>

#include "bulkshift/assess/assessment.hpp"
#include "job_runner.hpp"
#include "run_panel.hpp"

#include "bulkshift/rules/catalogue.hpp"
#include "bulkshift/rules/report.hpp"

class QComboBox;
class QLabel;
class QPushButton;
class QTextBrowser;
class QTextDocument;

namespace bulkshift::gui {

class Project;

class ReportPage final : public QWidget {
  Q_OBJECT
 public:
  explicit ReportPage(Project& project, QWidget* parent = nullptr);
  ~ReportPage() override;
  /// Rebuilds the report from the project and refreshes the preview.
  void refresh();
  const rules::Report& report() const { return m_report; }
  bool exportHtml(const QString& path, QString* error);
  bool exportJson(const QString& path, QString* error);
  bool exportPdf(const QString& path, QString* error);
  QString previewText() const;

  /// Assesses the project's loading condition (simulate: the combo box, by default the
  /// condition's /simulations/mode). False and `error` if it cannot start.
  bool runAssessment(QString* error = nullptr);
  /// "none", "tilt", "roll" or "all"; "" = the condition's own.
  void setSimulate(const QString& mode);
  void cancel();
  bool isRunning() const;
  QString stageText() const;
  /// The report on show is an assessment of the condition (not the results-only report).
  bool isAssessment() const { return m_isAssessment; }
  QString statusText() const;

 signals:
  void runningChanged(bool running);
  void runFinished(bool cancelled, const QString& error);

 private:
  void onAssessmentFinished();
  void showReport();
  void setStatus(const QString& text, bool error = false);
  Project& m_project;
  RunPanel m_panel;  ///< Cancel, progress, stage and status (no warnings box)
  QTextBrowser* m_preview = nullptr;
  QLabel* m_note = nullptr;
  QPushButton* m_assess = nullptr;
  QComboBox* m_simulate = nullptr;
  QFutureWatcher<AssessOutcome> m_watcher;
  bool m_isAssessment = false;
  rules::Report m_report;
  std::string m_html;
  std::unique_ptr<rules::Catalogue> m_catalogue;
};

/// The rule sets of the shipped catalogue as "id (code edition amendment)" lines, or why
/// there are none.
QStringList rulesetEditions();

}  // namespace bulkshift::gui
