// rules list / rules show (service.hpp).
#include "bulkshift/rules/service.hpp"

#include <algorithm>
#include <sstream>

namespace bulkshift::rules {

namespace {
std::string statusOf(const Ruleset& rs, const std::string& id) {
  // The weakest status among the controls that cite the rule (manual < partial < automated).
  std::string best;
  int rank = 3;
  for (const auto& c : rs.controls)
    if (std::find(c.rules.begin(), c.rules.end(), id) != c.rules.end()) {
      const int r = c.status == ControlStatus::Manual ? 0 : c.status == ControlStatus::Partial ? 1 : 2;
      if (r < rank) {
        rank = r;
        best = toString(c.status);
      }
    }
  return best;
}
}  // namespace

std::vector<RuleSummary> listRules(const Catalogue& c) {
  std::vector<RuleSummary> out;
  for (const auto& rs : c.rulesets())
    for (const auto& r : rs.rules)
      out.push_back({r.id, rs.id, r.code, r.edition, r.clause, r.title, toString(r.kind), toString(r.confidence),
                     statusOf(rs, r.id), toVerify(r.confidence)});
  return out;
}

std::string formatRuleList(const Catalogue& c) {
  const auto rows = listRules(c);
  std::size_t wId = 2, wClause = 6, wEd = 7;
  for (const auto& r : rows) {
    wId = std::max(wId, r.id.size());
    wClause = std::max(wClause, r.clause.size());
    wEd = std::max(wEd, r.code.size() + 1 + r.edition.size());
  }
  std::ostringstream o;
  auto pad = [](const std::string& s, std::size_t w) { return s + std::string(w > s.size() ? w - s.size() : 0, ' '); };
  o << pad("ID", wId) << "  " << pad("CLAUSE", wClause) << "  " << pad("EDITION", wEd) << "  " << pad("CONFIDENCE", 22)
    << "  " << pad("STATUS", 9) << "  TITLE\n";
  for (const auto& r : rows)
    o << pad(r.id, wId) << "  " << pad(r.clause, wClause) << "  " << pad(r.code + " " + r.edition, wEd) << "  "
      << pad(r.confidence + (r.toVerify ? " (to verify)" : ""), 22) << "  " << pad(r.status, 9) << "  " << r.title << "\n";
  return o.str();
}

std::optional<std::string> showRule(const Catalogue& c, const std::string& id) {
  const Ruleset* rs = nullptr;
  const Rule* r = c.findRule(id, &rs);
  if (!r) return std::nullopt;
  std::ostringstream o;
  o << r->id << ": " << r->title << "\n";
  o << "  code:          " << r->code << ", edition " << r->edition << ", amendment " << r->amendment << "\n";
  o << "  clause:        " << r->clause << "\n";
  o << "  ruleset:       " << rs->id << " (hash " << rs->hash << ")\n";
  o << "  file:          " << r->file << " (FNV-1a " << r->hash << ")\n";
  o << "  kind:          " << toString(r->kind) << (r->kind == RuleKind::Tool ? " (this tool's own criterion)" : "") << "\n";
  o << "  scope:         " << (r->scope == FactScope::Hold ? "each hold" : "ship") << "\n";
  o << "  applies if:    " << r->applicability->text() << "\n";
  switch (r->checkType) {
    case CheckType::Compare:
      o << "  check:         " << r->attained->text() << " " << r->op << " " << r->required->text() << "  ["
        << r->attained->type().unit.str() << "]\n";
      break;
    case CheckType::Condition: o << "  check:         " << r->condition->text() << "\n"; break;
    case CheckType::Manual: o << "  check:         manual: " << r->instruction << "\n"; break;
  }
  o << "  severity:      " << toString(r->severity) << "\n";
  o << "  message:       " << r->message << "\n";
  if (!r->recommendation.empty()) o << "  recommend:     " << r->recommendation << "\n";
  o << "  confidence:    " << toString(r->confidence) << (toVerify(r->confidence) ? " (to verify)" : "") << "\n";
  if (!r->confidenceNote.empty()) o << "  to verify:     " << r->confidenceNote << "\n";
  if (!r->rationale.empty()) o << "  rationale:     " << r->rationale << "\n";
  for (const auto& ref : r->references) o << "  reference:     " << ref << "\n";
  for (const auto& ctl : rs->controls)
    if (std::find(ctl.rules.begin(), ctl.rules.end(), id) != ctl.rules.end())
      o << "  control:       " << ctl.clause << " " << ctl.title << " (" << toString(ctl.status) << ")\n";
  return o.str();
}

}  // namespace bulkshift::rules
