#pragma once
/// \file pdf_html.hpp
/// For Qt front ends: the report model laid out for QTextDocument (which has no SVG support
/// and a simple table layout): the same content as rules::renderHtml (header, rule sets,
/// verdict and risk, findings with their clause, required, attained, margin and verdict,
/// recommendations, what was not checked, the sections with their tables and figures) in a
/// print layout (fixed column widths, each finding's message on its own row), every SVG figure
/// drawn by QSvgRenderer into an image resource of `doc`. The PDF (report_pdf.hpp) and
/// bulkshift-gui's preview both use it, so the preview is what the PDF prints.
#include <QString>
#include <string>

#include "bulkshift/rules/report.hpp"

class QTextDocument;

namespace bulkshift::pdf {

/// Prepares `doc` (default style sheet, image resources) and returns the HTML to set on it;
/// figures at `scale` x 2 device pixels per CSS pixel.
QString reportDocumentHtml(QTextDocument& doc, const rules::Report& report, double scale);

}  // namespace bulkshift::pdf
