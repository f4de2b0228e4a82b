#pragma once
/// \file engine.hpp
/// Evaluation: facts in, findings out. Rulesets in catalogue order (by id), rules by id,
/// subjects in order (the ship, or each hold in the sheet's order): the same sheet always
/// gives the same findings in the same order.
#include <optional>
#include <string>
#include <vector>

#include "bulkshift/rules/catalogue.hpp"
#include "bulkshift/rules/facts.hpp"

namespace bulkshift::rules {

/// PASS the check holds; FAIL / WARN it does not (by the rule's severity); NA the rule does
/// not apply; MANUAL a needed fact is missing, or the rule is a manual check.
enum class Verdict { Pass, Fail, Warn, NotApplicable, Manual };
const char* toString(Verdict v);  ///< "PASS", "FAIL", "WARN", "N/A", "MANUAL"
std::optional<Verdict> verdictFromString(const std::string& s);

struct Quantity {
  double value = 0.0;
  std::string unit;  ///< canonical unit text ("1" for dimensionless)
};

struct Finding {
  std::string rulesetId, ruleId, title, code, edition, amendment, clause;
  std::string subject;  ///< "ship" or the hold's name
  std::string kind;     ///< "regulation" or "tool"
  Verdict verdict = Verdict::NotApplicable;
  std::string severity;                 ///< "fail" or "warn"
  std::string op;                       ///< compare checks: "<", "<=", ">", ">="
  std::optional<Quantity> required;     ///< the limit
  std::optional<Quantity> attained;     ///< the value found
  std::optional<Quantity> margin;       ///< > 0 inside the limit, < 0 outside, 0 on it
  std::string message;                  ///< why (for FAIL, WARN, MANUAL, N/A)
  std::string recommendation;
  std::string confidence;               ///< primary / secondary / recalled / uncertain
  bool toVerify = false;                ///< confidence recalled or uncertain
  std::string confidenceNote;
  std::vector<std::string> missing;     ///< facts that were missing (MANUAL)
  std::vector<std::string> provenance;  ///< "fact: declared|simulated|computed" for facts read
  std::vector<std::string> tags;
};

/// Validates the sheet (FactError on a bad fact), then evaluates every rule of every ruleset
/// (or only those whose ids are in `rulesetIds`, if not empty; an id the catalogue does not
/// have throws std::invalid_argument naming it and the ids it has).
std::vector<Finding> evaluate(const Catalogue& catalogue, const FactSheet& sheet,
                              const std::vector<std::string>& rulesetIds = {});

/// One rule against one subject (hold == nullptr for ship scope). No validation.
Finding evaluateRule(const Ruleset& rs, const Rule& rule, const FactSheet& sheet, const HoldFacts* hold,
                     const FactRegistry& registry);

}  // namespace bulkshift::rules
