// The report as PDF through Qt (report_pdf.hpp, pdf_html.hpp).
#include "bulkshift/pdf/report_pdf.hpp"

#include <QFileInfo>
#include <QFont>
#include <QGuiApplication>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgRenderer>
#include <QTextDocument>
#include <QUrl>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <optional>

#include "bulkshift/pdf/pdf_html.hpp"

namespace bulkshift::pdf {

namespace {

QString esc(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }

QString qty(const std::optional<rules::Quantity>& q) {
  if (!q) return {};
  return QString::number(q->value + 0.0, 'g', 4) + (q->unit == "1" ? QString() : QStringLiteral(" ") + esc(q->unit));
}

QString verdictColour(rules::Verdict v) {
  switch (v) {
    case rules::Verdict::Pass: return QStringLiteral("#1b7a1b");
    case rules::Verdict::Fail: return QStringLiteral("#b00020");
    case rules::Verdict::Warn: return QStringLiteral("#a05a00");
    case rules::Verdict::Manual: return QStringLiteral("#5a5a9a");
    case rules::Verdict::NotApplicable: break;
  }
  return QStringLiteral("#666666");
}

/// An SVG figure as an image resource of `doc`; "" for an empty SVG.
QString figureImage(QTextDocument& doc, const std::string& svg, double scale, int& counter) {
  if (svg.empty()) return {};
  QSvgRenderer r(QByteArray::fromStdString(svg));
  if (!r.isValid()) return QStringLiteral("<p><i>(figure not drawable)</i></p>");
  QSizeF sz = r.defaultSize();
  if (sz.isEmpty()) sz = QSizeF(760, 460);
  const double w = std::min(620.0, sz.width());
  const QSize px = (sz * (w / sz.width()) * scale * 2).toSize();
  QImage img(px, QImage::Format_ARGB32_Premultiplied);
  img.fill(Qt::white);
  {
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    r.render(&p);
  }
  const QUrl url(QStringLiteral("bsfig://%1").arg(counter++));
  doc.addResource(QTextDocument::ImageResource, url, img);
  return QStringLiteral("<img src=\"%1\" width=\"%2\">").arg(url.toString()).arg(static_cast<int>(w));
}

/// Qt's own messages (platform plugin notes, font fallbacks) stay off the CLI's terminal.
void quietHandler(QtMsgType, const QMessageLogContext&, const QString&) {}

/// A QGuiApplication for the duration of a call when the process has none (the CLI).
class HeadlessApp {
 public:
  HeadlessApp() {
    if (QCoreApplication::instance()) return;
    if (std::getenv("QT_QPA_PLATFORM") == nullptr) qputenv("QT_QPA_PLATFORM", "offscreen");
    m_previous = qInstallMessageHandler(quietHandler);
    m_app = std::make_unique<QGuiApplication>(m_argc, m_argv);
  }
  ~HeadlessApp() {
    if (!m_app) return;
    m_app.reset();
    qInstallMessageHandler(m_previous);
  }
  HeadlessApp(const HeadlessApp&) = delete;
  HeadlessApp& operator=(const HeadlessApp&) = delete;

 private:
  int m_argc = 1;
  char m_name[10] = "bulkshift";
  char* m_argv[2] = {m_name, nullptr};
  QtMessageHandler m_previous = nullptr;
  std::unique_ptr<QGuiApplication> m_app;
};

}  // namespace

QString reportDocumentHtml(QTextDocument& doc, const rules::Report& r, double scale) {
  doc.setDefaultStyleSheet(QStringLiteral(
      "body { font-size: 9pt; } h1 { font-size: 15pt; } h2 { font-size: 12pt; margin-top: 10px; } "
      "h3 { font-size: 10pt; } td, th { font-size: 7.5pt; } th { background-color: #e8e8e8; text-align: left; } "
      "td.msg { font-size: 7pt; color: #404040; } .small { font-size: 7pt; color: #505050; }"));
  int figures = 0;
  QString h;
  const QString table = QStringLiteral("<table width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"2\" style=\"border-collapse: collapse; border-color: #b0b0b0;\">");
  h += QStringLiteral("<h1>%1</h1>").arg(esc(r.header.title));
  h += table;
  auto row2 = [&](const QString& k, const QString& v) {
    if (!v.isEmpty()) h += QStringLiteral("<tr><th width=\"22%\">%1</th><td>%2</td></tr>").arg(k, v);
  };
  row2(QStringLiteral("Ship"), esc(r.header.ship));
  row2(QStringLiteral("Condition"), esc(r.header.condition));
  row2(QStringLiteral("Date"), esc(r.header.date));
  row2(QStringLiteral("Tool version"), esc(r.header.toolVersion));
  row2(QStringLiteral("Input"), esc(r.header.inputFile) + (r.header.inputHash.empty() ? QString() : QStringLiteral(" (hash %1)").arg(esc(r.header.inputHash))));
  if (!r.header.seeds.empty()) {
    QStringList seeds;
    for (auto s : r.header.seeds) seeds << QString::number(s);
    row2(QStringLiteral("Seeds"), seeds.join(QStringLiteral(", ")));
  }
  QStringList sets;
  for (const auto& rs : r.rulesets)
    sets << QStringLiteral("%1: %2 %3%4 (hash %5)")
                .arg(esc(rs.id), esc(rs.code), esc(rs.edition), rs.amendment.empty() ? QString() : QStringLiteral(", ") + esc(rs.amendment),
                     esc(rs.hash));
  row2(QStringLiteral("Rule sets"), sets.join(QStringLiteral("<br>")));
  h += QStringLiteral("</table>");

  h += QStringLiteral("<h2>Verdict</h2><p><b>Overall: %1</b><br><b>Cargo-shift risk: %2</b></p>")
           .arg(QString::fromLatin1(rules::toString(r.overall)), QString::fromLatin1(rules::toString(r.risk)));
  if (!r.riskReasons.empty()) {
    h += QStringLiteral("<ul>");
    for (const auto& x : r.riskReasons) h += QStringLiteral("<li>%1</li>").arg(esc(x));
    h += QStringLiteral("</ul>");
  }

  h += QStringLiteral("<h2>Findings</h2>");
  if (r.findings.empty()) {
    h += QStringLiteral("<p>No rule was evaluated.</p>");
  } else {
    h += table;
    h += QStringLiteral("<tr><th width=\"34%\">Rule (id above)</th><th width=\"14%\">Code, clause</th><th width=\"8%\">Subject</th>"
                        "<th width=\"11%\">Required</th><th width=\"11%\">Attained</th><th width=\"10%\">Margin</th>"
                        "<th width=\"12%\">Verdict</th></tr>");
    for (const auto& f : r.findings) {
      // the id on a row of its own (the full width: ids are long and must read back whole)
      h += QStringLiteral("<tr><td colspan=\"7\" bgcolor=\"#f2f2f2\"><b>%1</b></td></tr>").arg(esc(f.ruleId));
      h += QStringLiteral("<tr><td>%1%2</td><td>%3<br>%4</td><td>%5</td><td>%6%7</td>"
                          "<td>%8</td><td>%9</td><td><b><font color=\"%10\">%11</font></b>%12</td></tr>")
               .arg(QString(), esc(f.title), esc(f.code), esc(f.clause), esc(f.subject),
                    f.op.empty() || !f.required ? QString() : esc(f.op) + QStringLiteral(" "), qty(f.required), qty(f.attained),
                    qty(f.margin), verdictColour(f.verdict), QString::fromLatin1(rules::toString(f.verdict)),
                    f.toVerify ? QStringLiteral("<br><span class=\"small\">to verify</span>") : QString());
      QString msg = esc(f.message);
      if (!f.recommendation.empty()) msg += QStringLiteral("<br><i>Recommendation:</i> ") + esc(f.recommendation);
      if (!f.confidence.empty()) msg += QStringLiteral("<br><i>Confidence:</i> ") + esc(f.confidence) +
                                        (f.confidenceNote.empty() ? QString() : QStringLiteral(" - ") + esc(f.confidenceNote));
      if (!msg.isEmpty()) h += QStringLiteral("<tr><td class=\"msg\" colspan=\"7\">%1</td></tr>").arg(msg);
    }
    h += QStringLiteral("</table>");
  }

  if (!r.recommendations.empty()) {
    h += QStringLiteral("<h2>Recommendations</h2><ul>");
    for (const auto& x : r.recommendations) h += QStringLiteral("<li>%1</li>").arg(esc(x));
    h += QStringLiteral("</ul>");
  }

  for (const auto& sec : r.sections) {
    h += QStringLiteral("<h2>%1</h2>").arg(esc(sec.title));
    for (const auto& p : sec.paragraphs) h += QStringLiteral("<p>%1</p>").arg(esc(p));
    for (const auto& t : sec.tables) {
      if (!t.title.empty()) h += QStringLiteral("<h3>%1</h3>").arg(esc(t.title));
      h += table + QStringLiteral("<tr>");
      for (const auto& c : t.columns) h += QStringLiteral("<th>%1</th>").arg(esc(c));
      h += QStringLiteral("</tr>");
      for (const auto& row : t.rows) {
        h += QStringLiteral("<tr>");
        for (const auto& c : row) h += QStringLiteral("<td>%1</td>").arg(esc(c));
        h += QStringLiteral("</tr>");
      }
      h += QStringLiteral("</table>");
    }
    for (const auto& fig : sec.figures) {
      h += QStringLiteral("<h3>%1</h3>").arg(esc(fig.title));
      h += QStringLiteral("<p>%1</p>").arg(figureImage(doc, fig.svg, scale, figures));
      if (!fig.caption.empty()) h += QStringLiteral("<p class=\"small\">%1</p>").arg(esc(fig.caption));
    }
  }

  h += QStringLiteral("<h2>Not checked</h2>");
  if (r.notChecked.empty()) {
    h += QStringLiteral("<p>Every relevant clause of the rule sets was checked automatically.</p>");
  } else {
    h += table + QStringLiteral("<tr><th width=\"14%\">Rule set</th><th width=\"16%\">Clause</th><th width=\"30%\">What</th>"
                                "<th width=\"10%\">Status</th><th width=\"30%\">Notes</th></tr>");
    for (const auto& n : r.notChecked)
      h += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td><td>%5</td></tr>")
               .arg(esc(n.rulesetId), esc(n.clause), esc(n.title), esc(n.status), esc(n.notes));
    h += QStringLiteral("</table>");
  }
  return QStringLiteral("<html><body>") + h + QStringLiteral("</body></html>");
}

std::string writeReportPdf(const rules::Report& report, const std::string& path, const std::string& creator) {
  const HeadlessApp app;
  const QString file = QString::fromStdString(path);
  QSaveFile out(file);  // a temporary beside `file`, renamed by commit()
  if (!out.open(QIODevice::WriteOnly)) return path + ": cannot write: " + out.errorString().toStdString();
  {
    QPdfWriter writer(&out);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setResolution(150);
    writer.setTitle(QString::fromStdString(report.header.title));
    writer.setCreator(QString::fromStdString(creator));
    QTextDocument doc;
    // No ligatures or kerning: the PDF's text reads back exactly as the report's (pdftotext).
    QFont font = doc.defaultFont();
    font.setStyleStrategy(QFont::PreferNoShaping);
    doc.setDefaultFont(font);
    doc.setHtml(reportDocumentHtml(doc, report, 1.5));
    doc.print(&writer);
  }  // the writer finishes the file here
  if (out.size() == 0) {
    out.cancelWriting();
    return path + ": cannot write the PDF (Qt produced no output)";
  }
  if (!out.commit()) return path + ": cannot write: " + out.errorString().toStdString();
  return {};
}

}  // namespace bulkshift::pdf
