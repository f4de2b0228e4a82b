#pragma once
// The report page: a preview of the report of the project's results and its export as
// self-contained HTML (rules::renderHtml), JSON (rules::renderJson) and PDF (the same HTML
// through QTextDocument onto a QPdfWriter, figures drawn from their SVG by QtSvg).
#include <QWidget>

#include <memory>

#include "bulkshift/rules/catalogue.hpp"
#include "bulkshift/rules/report.hpp"

class QTextBrowser;
class QTextDocument;
class QLabel;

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

 private:
  /// The report HTML with every inline <svg> replaced by an image resource of `doc`.
  QString htmlWithImages(QTextDocument& doc, double scale) const;
  Project& m_project;
  QTextBrowser* m_preview = nullptr;
  QLabel* m_note = nullptr;
  rules::Report m_report;
  std::string m_html;
  std::unique_ptr<rules::Catalogue> m_catalogue;
};

/// The rule sets of the shipped catalogue as "id (code edition amendment)" lines, or why
/// there are none.
QStringList rulesetEditions();

}  // namespace bulkshift::gui
