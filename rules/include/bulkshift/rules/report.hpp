#pragma once
/// \file report.hpp
/// The report model: renderer-neutral data (header, rulesets with their hashes, free
/// sections with tables and figures, findings, overall verdict, cargo-shift risk,
/// recommendations, what was not checked). HTML and JSON renderers below; the PDF renderer
/// (Qt, later) reads the same model.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bulkshift/rules/catalogue.hpp"
#include "bulkshift/rules/engine.hpp"

namespace bulkshift::rules {

struct ReportHeader {
  std::string title = "Cargo-shift and stability assessment";
  std::string ship, condition, date, toolVersion;
  std::string inputFile, inputHash;  ///< the loading-condition file and its hash
  std::vector<std::uint64_t> seeds;  ///< simulation seeds
};

struct RulesetRef {
  std::string id, code, edition, amendment, hash;
  std::vector<FileHash> files;
};

struct ReportTable {
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

struct Figure {
  std::string title, caption;
  std::string svg;  ///< from svg::LinePlot::render() (or any SVG without external references)
};

/// A free section (cargo per hold, stability summary, GZ table, simulations) filled by assess.
struct ReportSection {
  std::string title;
  std::vector<std::string> paragraphs;
  std::vector<ReportTable> tables;
  std::vector<Figure> figures;
};

enum class OverallVerdict { Pass, PassWithWarnings, Incomplete, Fail };
const char* toString(OverallVerdict v);  ///< "PASS", "PASS WITH WARNINGS", "INCOMPLETE", "FAIL"
enum class RiskLevel { Low, Moderate, High, Unknown };
const char* toString(RiskLevel r);  ///< "LOW", "MODERATE", "HIGH", "UNKNOWN"

struct NotChecked {
  std::string rulesetId, clause, title, status, notes;  ///< status: manual / partial / "fact missing"
};

struct Report {
  ReportHeader header;
  std::vector<RulesetRef> rulesets;
  std::vector<ReportSection> sections;
  std::vector<Finding> findings;
  OverallVerdict overall = OverallVerdict::Incomplete;
  RiskLevel risk = RiskLevel::Unknown;
  std::vector<std::string> riskReasons;
  std::vector<std::string> recommendations;
  std::vector<NotChecked> notChecked;
};

/// Fills rulesets (with hashes), findings, overall verdict, risk level and reasons,
/// recommendations and the not-checked list from a catalogue and its findings.
/// Overall: FAIL if any FAIL; else INCOMPLETE if any MANUAL or none at all; else PASS WITH WARNINGS if any
/// WARN; else PASS. Risk (from findings tagged "cargo_shift"): HIGH if one FAILs, MODERATE if
/// one WARNs, UNKNOWN if none was evaluated (all N/A or MANUAL), else LOW.
void summarise(Report& report, const Catalogue& catalogue, std::vector<Finding> findings,
               const std::vector<std::string>& rulesetIds = {});
/// The overall verdict and the cargo-shift risk level of a list of findings, as summarise()
/// sets them (reportFromJson checks a stored report's against its findings).
OverallVerdict overallVerdictOf(const std::vector<Finding>& findings);
RiskLevel riskLevelOf(const std::vector<Finding>& findings);

/// Deterministic, pretty-printed JSON (schema_version 1). `findings` is a list of objects
/// with rule_id, clause, verdict, required, attained (objects {value, unit} or null), ...
std::string renderJson(const Report& report);
/// The inverse of renderJson (throws CatalogueError with pointers on malformed input, and
/// when the stored overall verdict or risk level is not the one its findings give).
Report reportFromJson(const std::string& text);
/// Self-contained HTML5: inline CSS and SVG, no external resource, no script; every text
/// HTML-escaped. An SVG figure that carries a script, an event handler, a link or any URL is
/// replaced by a note.
std::string renderHtml(const Report& report);

/// & < > " ' escaped.
std::string htmlEscape(const std::string& s);

}  // namespace bulkshift::rules
