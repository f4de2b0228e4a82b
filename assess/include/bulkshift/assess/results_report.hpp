#pragma once
/// \file results_report.hpp
/// A report (rules::Report) of the simulation results a front end holds, before the
/// assessment service evaluates any rule: the tilting-box angles per seed with their mean,
/// the CoM figure, the roll response of each cargo model with the roll-history figure, and
/// the rule sets of the catalogue named but not evaluated (overall INCOMPLETE, risk UNKNOWN).
/// Used by bulkshift-gui's report page until assess/assessment.hpp is committed.
#include <string>

#include <nlohmann/json.hpp>

#include "bulkshift/rules/catalogue.hpp"
#include "bulkshift/rules/report.hpp"

namespace bulkshift::assess {

struct ResultsReportInput {
  std::string title = "Cargo-shift simulation results (no rules evaluated)";
  std::string inputFile;            ///< the input document's file
  nlohmann::json document;          ///< the input document (its canonical dump is hashed)
  std::string toolVersion;
  std::string date;                 ///< as the caller wants it printed ("" : none)
  nlohmann::json tilt;              ///< a bulkshift.tilt-result/1 document, or null
  nlohmann::json rollFrozen, rollGranular;  ///< bulkshift.roll-result/1 documents (+ "history"), or null
  const rules::Catalogue* catalogue = nullptr;  ///< to name the rule sets (optional)
};

/// Throws core::InputError if a result document is malformed.
rules::Report resultsReport(const ResultsReportInput& in);

/// The roll-angle history of the results present (deg against s), both cargo models overlaid
/// ("history": {"t_s": [...], "phi_deg": [...]} of each result); "" if neither has one.
std::string rollHistorySvg(const nlohmann::json& rollFrozen, const nlohmann::json& rollGranular);

}  // namespace bulkshift::assess
