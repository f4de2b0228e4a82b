#pragma once
/// \file report_pdf.hpp
/// The report model (rules::Report) as a PDF: the self-contained HTML of rules::renderHtml
/// laid out by Qt's QTextDocument on an A4 QPdfWriter, every inline SVG figure drawn by
/// QtSvg. The same findings, verdicts and figures as the HTML and JSON renderings.
/// No Qt type in this header: the CLI uses it without Qt includes.
#include <string>

#include "bulkshift/rules/report.hpp"

namespace bulkshift::pdf {

/// Writes `report` to `path` atomically (a temporary file beside it, renamed when complete;
/// nothing is left behind on failure). `creator` goes into the PDF's metadata. Works with
/// or without a running Qt application: without one (the CLI) it starts a headless
/// QGuiApplication (the "offscreen" platform unless QT_QPA_PLATFORM says otherwise) for
/// the call and keeps Qt's own messages off the terminal. Returns "" on success, else the
/// reason ("PATH: cannot write: ...").
std::string writeReportPdf(const rules::Report& report, const std::string& path, const std::string& creator);

}  // namespace bulkshift::pdf
