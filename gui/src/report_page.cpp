#include "report_page.hpp"

#include <QComboBox>
#include <QDateTime>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QTextBrowser>
#include <QTextDocument>
#include <QVBoxLayout>

#include <algorithm>
#include <exception>

#include "bulkshift/assess/condition.hpp"
#include "bulkshift/assess/results_report.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/pdf/pdf_html.hpp"
#include "bulkshift/pdf/report_pdf.hpp"
#include "bulkshift/rules/problems.hpp"
#include "project.hpp"
#include "views.hpp"

namespace bulkshift::gui {

namespace {
bool writeText(const QString& path, const std::string& text, QString* error) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(text.data(), static_cast<qint64>(text.size())) != static_cast<qint64>(text.size()) ||
      !f.commit()) {
    if (error) *error = path + QObject::tr(": cannot write: ") + f.errorString();
    return false;
  }
  return true;
}

std::unique_ptr<rules::Catalogue> loadCatalogue(QString* why) {
  try {
    const auto root = rules::Catalogue::defaultRoot();
    if (root.empty()) {
      if (why) *why = QObject::tr("the rule catalogue was not found (set BULKSHIFT_CATALOGUE)");
      return nullptr;
    }
    return std::make_unique<rules::Catalogue>(rules::Catalogue::load(root));
  } catch (const std::exception& e) {
    if (why) *why = QString::fromStdString(e.what());
    return nullptr;
  }
}
}  // namespace

QStringList rulesetEditions() {
  QString why;
  const auto cat = loadCatalogue(&why);
  if (!cat) return {QObject::tr("(no rule catalogue: %1)").arg(why)};
  QStringList out;
  for (const auto& r : cat->rulesets())
    out << QStringLiteral("%1: %2 %3%4").arg(QString::fromStdString(r.id), QString::fromStdString(r.code), QString::fromStdString(r.edition),
                                             r.amendment.empty() ? QString() : QStringLiteral(", ") + QString::fromStdString(r.amendment));
  return out;
}

ReportPage::ReportPage(Project& project, QWidget* parent) : QWidget(parent), m_project(project) {
  auto* outer = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  m_assess = new QPushButton(tr("&Assess condition"), this);
  m_assess->setToolTip(tr("Assess this loading condition against the rule catalogue, as bulkshift assess (Ctrl+Shift+A)"));
  m_simulate = new QComboBox(this);
  m_simulate->addItem(tr("simulate: as the condition says"), QString());
  for (const char* m : {"none", "tilt", "roll", "all"}) m_simulate->addItem(tr("simulate: %1").arg(QLatin1String(m)), QString::fromLatin1(m));
  m_simulate->setToolTip(tr("Which simulations the assessment runs (bulkshift assess --simulate): none, the virtual "
                            "tilting test, the coupled roll, or both; by default the condition's /simulations/mode"));
  m_panel.create(this, tr("Stop the assessment (Esc)"));
  auto* refreshButton = new QPushButton(tr("Refresh"), this);
  refreshButton->setToolTip(tr("Rebuild the report from the project (the last assessment, or the results)"));
  bar->addWidget(m_assess);
  bar->addWidget(m_simulate);
  bar->addWidget(m_panel.cancelButton());
  bar->addWidget(m_panel.progress(), 1);
  bar->addWidget(m_panel.stage());
  bar->addWidget(refreshButton);
  outer->addLayout(bar);
  m_note = new QLabel(this);
  m_note->setWordWrap(true);
  m_note->setStyleSheet(QStringLiteral("color: #805000;"));
  outer->addWidget(m_note);
  outer->addWidget(m_panel.status());
  m_preview = new QTextBrowser(this);
  m_preview->setOpenLinks(false);
  outer->addWidget(m_preview, 1);
  connect(refreshButton, &QPushButton::clicked, this, &ReportPage::refresh);
  connect(m_assess, &QPushButton::clicked, this, [this] {
    QString e;
    if (!runAssessment(&e)) setStatus(e, true);
  });
  connect(m_panel.cancelButton(), &QPushButton::clicked, this, &ReportPage::cancel);
  m_panel.follow(m_watcher);
  connect(&m_watcher, &QFutureWatcher<AssessOutcome>::finished, this, &ReportPage::onAssessmentFinished);
  connect(&m_project, &Project::resultsChanged, this, &ReportPage::refresh);
  connect(&m_project, &Project::documentChanged, this, [this] {
    setStatus(QString());
    refresh();
  });
  QString why;
  m_catalogue = loadCatalogue(&why);
  refresh();
}

ReportPage::~ReportPage() { m_panel.stopAndWait(m_watcher); }

bool ReportPage::isRunning() const { return m_panel.running(); }
QString ReportPage::stageText() const { return m_panel.stage()->text(); }
QString ReportPage::statusText() const { return m_panel.status()->text(); }

void ReportPage::setStatus(const QString& text, bool error) { m_panel.setStatus(text, error); }

void ReportPage::setSimulate(const QString& mode) {
  const int i = m_simulate->findData(mode);
  m_simulate->setCurrentIndex(i < 0 ? 0 : i);
}

bool ReportPage::runAssessment(QString* error) {
  if (m_panel.running()) return false;
  if (m_project.kind() != assess::DocumentKind::Condition) {
    if (error) *error = tr("This project is not a loading condition (open one such as examples/conditions/default.json).");
    return false;
  }
  assess::AssessmentRequest req;
  try {
    req.condition = assess::parseCondition(m_project.document(), m_project.inputFile().toStdString(), m_project.baseDir().toStdString());
  } catch (const core::InputError& e) {
    if (error) *error = QString::fromStdString(e.diagnostics().str());
    return false;
  }
  req.simulate = req.condition.simulate.mode;
  if (const QString m = m_simulate->currentData().toString(); !m.isEmpty()) {
    const auto mode = assess::simulateModeFromString(m.toStdString());
    if (!mode) {
      if (error) *error = tr("--simulate: expected none, tilt, roll or all, got \"%1\"").arg(m);
      return false;
    }
    req.simulate = *mode;
  }
  req.formats.clear();  // nothing written: the page previews and exports
  req.outDir.clear();
  req.toolVersion = std::string("bulkshift-gui ") + BULKSHIFT_VERSION;
  const assess::CancelToken token =
      m_panel.begin(tr("Assessing %1 (simulate %2)...").arg(m_project.displayName(), QString::fromLatin1(assess::toString(req.simulate))));
  m_assess->setEnabled(false);
  emit runningChanged(true);
  m_watcher.setFuture(startAssessment(std::move(req), token));
  return true;
}

void ReportPage::cancel() { m_panel.cancel(); }

void ReportPage::onAssessmentFinished() {
  const AssessOutcome o = RunPanel::lastOutcome(m_watcher);
  if (!o.error.isEmpty()) {
    m_panel.failed(o.error);
  } else if (o.cancelled) {
    m_panel.cancelled(tr("Cancelled: no report (as bulkshift assess)."));
  } else if (o.hasValue) {
    const auto& rep = o.value.report;
    m_panel.done(tr("Overall: %1; cargo-shift risk: %2; %3 finding(s).")
                     .arg(QString::fromLatin1(rules::toString(rep.overall)), QString::fromLatin1(rules::toString(rep.risk)))
                     .arg(rep.findings.size()));
    // kept with the project as the report's JSON (read back by rules::reportFromJson)
    m_project.setResult("assessment", nlohmann::json::parse(rules::renderJson(rep)));  // refresh() follows
  } else {
    m_panel.failed(tr("The assessment ended without a result."));
  }
  m_assess->setEnabled(m_project.kind() == assess::DocumentKind::Condition);
  emit runningChanged(false);
  emit runFinished(o.cancelled, o.error);
}

void ReportPage::refresh() {
  const bool isCondition = m_project.kind() == assess::DocumentKind::Condition;
  m_assess->setEnabled(isCondition && !m_panel.running());
  m_simulate->setEnabled(isCondition);
  const auto& res = m_project.results();
  m_isAssessment = false;
  if (isCondition && res.contains("assessment")) {
    try {
      m_report = rules::reportFromJson(res["assessment"].dump());
      m_isAssessment = true;
      m_note->setText(tr("The assessment of this loading condition (the same report as bulkshift assess). "
                         "Export: File \u2192 Export report (HTML Ctrl+E, PDF Ctrl+P, JSON Ctrl+J)."));
    } catch (const rules::CatalogueError& e) {
      setStatus(QString::fromStdString(e.what()), true);
    }
  }
  if (!m_isAssessment) {
    assess::ResultsReportInput in;
    in.inputFile = m_project.inputFile().toStdString();
    in.document = m_project.document();
    in.toolVersion = std::string("bulkshift-gui ") + BULKSHIFT_VERSION;
    in.date = QDateTime::currentDateTime().toString(Qt::ISODate).toStdString();
    if (res.contains("tilt")) in.tilt = res["tilt"];
    if (res.contains("roll_frozen")) in.rollFrozen = res["roll_frozen"];
    if (res.contains("roll_granular")) in.rollGranular = res["roll_granular"];
    in.catalogue = m_catalogue.get();
    try {
      m_report = assess::resultsReport(in);
    } catch (const core::InputError& e) {
      m_report = rules::Report{};
      rules::ReportSection sec;
      sec.title = "The saved results could not be read";
      sec.paragraphs.push_back(e.diagnostics().str());
      m_report.sections.push_back(sec);
    }
    m_note->setText(isCondition ? tr("A loading condition: Assess it (Ctrl+Shift+A) to evaluate the rules and see its report.")
                                : tr("The report of this project's simulation results; no rule is evaluated (rules need a "
                                     "loading condition: open one, e.g. examples/conditions/default.json, and Assess it). "
                                     "Export: File \u2192 Export report (HTML Ctrl+E, PDF Ctrl+P, JSON Ctrl+J)."));
  }
  showReport();
}

void ReportPage::showReport() {
  m_html = rules::renderHtml(m_report);  // the HTML export
  auto* doc = m_preview->document();
  doc->clear();
  m_preview->setHtml(pdf::reportDocumentHtml(*doc, m_report, 1.0));  // the PDF's layout
}

bool ReportPage::exportHtml(const QString& path, QString* error) { return writeText(path, m_html, error); }

bool ReportPage::exportJson(const QString& path, QString* error) { return writeText(path, rules::renderJson(m_report), error); }

bool ReportPage::exportPdf(const QString& path, QString* error) {
  const std::string err = pdf::writeReportPdf(m_report, path.toStdString(), std::string("bulkshift-gui ") + BULKSHIFT_VERSION);
  if (!err.empty() && error) *error = QString::fromStdString(err);
  return err.empty();
}

QString ReportPage::previewText() const { return m_preview->toPlainText(); }

}  // namespace bulkshift::gui
