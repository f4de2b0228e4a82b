#pragma once
/// \file service.hpp
/// What `bulkshift rules list` and `bulkshift rules show ID` print (the CLI command is a thin
/// front end over these).
#include <optional>
#include <string>
#include <vector>

#include "bulkshift/rules/catalogue.hpp"

namespace bulkshift::rules {

struct RuleSummary {
  std::string id, rulesetId, code, edition, clause, title, kind, confidence, status;  ///< status from the controls
  bool toVerify = false;
};

/// Every rule of the catalogue, in catalogue order (ruleset id, then rule id).
std::vector<RuleSummary> listRules(const Catalogue& c);
/// A fixed-width text table of listRules() (one header line, one line per rule).
std::string formatRuleList(const Catalogue& c);
/// A multi-line description of one rule (all fields, the controls that cite it, its file and
/// hash); nullopt if no rule has that id.
std::optional<std::string> showRule(const Catalogue& c, const std::string& id);

}  // namespace bulkshift::rules
