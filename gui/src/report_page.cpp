#include "report_page.hpp"

#include <QDateTime>
#include <QFile>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QPainter>
#include <QPdfWriter>
#include <QPushButton>
#include <QRegularExpression>
#include <QSaveFile>
#include <QSvgRenderer>
#include <QTextBrowser>
#include <QTextDocument>
#include <QUrl>
#include <QVBoxLayout>

#include <algorithm>
#include <exception>

#include "bulkshift/assess/results_report.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "project.hpp"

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
  auto* refreshButton = new QPushButton(tr("Refresh"), this);
  refreshButton->setToolTip(tr("Rebuild the report from the project's results"));
  bar->addWidget(refreshButton);
  bar->addStretch(1);
  outer->addLayout(bar);
  m_note = new QLabel(tr("Rules are not evaluated yet: the assessment service (bulkshift assess) is not available in this "
                         "build, so the report lists the simulation results and names the rule sets as not evaluated "
                         "(overall INCOMPLETE). Export: File \u2192 Export report (HTML Ctrl+E, PDF Ctrl+P, JSON Ctrl+J)."),
                      this);
  m_note->setWordWrap(true);
  m_note->setStyleSheet(QStringLiteral("color: #805000;"));
  outer->addWidget(m_note);
  m_preview = new QTextBrowser(this);
  m_preview->setOpenLinks(false);
  outer->addWidget(m_preview, 1);
  connect(refreshButton, &QPushButton::clicked, this, &ReportPage::refresh);
  connect(&m_project, &Project::resultsChanged, this, &ReportPage::refresh);
  connect(&m_project, &Project::documentChanged, this, &ReportPage::refresh);
  QString why;
  m_catalogue = loadCatalogue(&why);
  refresh();
}

ReportPage::~ReportPage() = default;

void ReportPage::refresh() {
  assess::ResultsReportInput in;
  in.inputFile = m_project.inputFile().toStdString();
  in.document = m_project.document();
  in.toolVersion = std::string("bulkshift-gui ") + BULKSHIFT_VERSION;
  in.date = QDateTime::currentDateTime().toString(Qt::ISODate).toStdString();
  const auto& res = m_project.results();
  if (res.contains("tilt")) in.tilt = res["tilt"];
  if (res.contains("roll_frozen")) in.rollFrozen = res["roll_frozen"];
  if (res.contains("roll_granular")) in.rollGranular = res["roll_granular"];
  in.catalogue = m_catalogue.get();
  try {
    m_report = assess::resultsReport(in);
  } catch (const core::InputError& e) {
    m_report = rules::Report{};
    rules::ReportSection s;
    s.title = "The saved results could not be read";
    s.paragraphs.push_back(e.diagnostics().str());
    m_report.sections.push_back(s);
  }
  m_html = rules::renderHtml(m_report);
  auto* doc = m_preview->document();
  doc->clear();
  m_preview->setHtml(htmlWithImages(*doc, 1.0));
}

QString ReportPage::htmlWithImages(QTextDocument& doc, double scale) const {
  QString html = QString::fromStdString(m_html);
  static const QRegularExpression svgRe(QStringLiteral("<svg\\b.*?</svg>"), QRegularExpression::DotMatchesEverythingOption);
  QString out;
  qsizetype pos = 0;
  int n = 0;
  auto it = svgRe.globalMatch(html);
  while (it.hasNext()) {
    const auto m = it.next();
    out += html.mid(pos, m.capturedStart() - pos);
    pos = m.capturedEnd();
    QSvgRenderer r(m.captured(0).toUtf8());
    QSizeF sz = r.defaultSize();
    if (sz.isEmpty()) sz = QSizeF(760, 460);
    const double w = std::min(640.0, sz.width());
    const QSize px = (sz * (w / sz.width()) * scale * 2).toSize();
    QImage img(px, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::white);
    {
      QPainter p(&img);
      p.setRenderHint(QPainter::Antialiasing);
      r.render(&p);
    }
    const QUrl url(QStringLiteral("bsfig://%1").arg(n++));
    doc.addResource(QTextDocument::ImageResource, url, img);
    out += QStringLiteral("<img src=\"%1\" width=\"%2\">").arg(url.toString()).arg(static_cast<int>(w));
  }
  out += html.mid(pos);
  return out;
}

bool ReportPage::exportHtml(const QString& path, QString* error) { return writeText(path, m_html, error); }

bool ReportPage::exportJson(const QString& path, QString* error) { return writeText(path, rules::renderJson(m_report), error); }

bool ReportPage::exportPdf(const QString& path, QString* error) {
  QPdfWriter writer(path);
  writer.setPageSize(QPageSize(QPageSize::A4));
  writer.setResolution(150);
  writer.setTitle(QString::fromStdString(m_report.header.title));
  writer.setCreator(QStringLiteral("bulkshift-gui ") + QStringLiteral(BULKSHIFT_VERSION));
  QTextDocument doc;
  doc.setHtml(htmlWithImages(doc, 1.5));
  doc.print(&writer);
  QFile f(path);
  if (!f.exists() || f.size() == 0) {
    if (error) *error = path + tr(": cannot write the PDF");
    return false;
  }
  return true;
}

QString ReportPage::previewText() const { return m_preview->toPlainText(); }

}  // namespace bulkshift::gui
