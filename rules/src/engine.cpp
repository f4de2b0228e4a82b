// Rule evaluation (engine.hpp).
#include "bulkshift/rules/engine.hpp"

#include <algorithm>
#include <stdexcept>

namespace bulkshift::rules {

const char* toString(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "PASS";
    case Verdict::Fail: return "FAIL";
    case Verdict::Warn: return "WARN";
    case Verdict::NotApplicable: return "N/A";
    case Verdict::Manual: return "MANUAL";
  }
  return "?";
}
std::optional<Verdict> verdictFromString(const std::string& s) {
  for (Verdict v : {Verdict::Pass, Verdict::Fail, Verdict::Warn, Verdict::NotApplicable, Verdict::Manual})
    if (s == toString(v)) return v;
  return std::nullopt;
}

namespace {
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}
void addProvenance(Finding& f, const std::vector<std::string>& used, const FactSheet& sheet, const HoldFacts* hold,
                   const FactRegistry& reg) {
  for (const auto& name : used) {
    const FactDef* d = reg.find(name);
    const FactValue* v = nullptr;
    if (d && d->scope == FactScope::Hold && hold) {
      auto it = hold->facts.find(name);
      if (it != hold->facts.end()) v = &it->second;
    } else if (d && d->scope == FactScope::Ship) {
      auto it = sheet.ship.find(name);
      if (it != sheet.ship.end()) v = &it->second;
    }
    if (!v) continue;
    std::string line = name + ": " + toString(v->provenance);
    if (!v->source.empty()) line += " (" + v->source + ")";
    if (std::find(f.provenance.begin(), f.provenance.end(), line) == f.provenance.end()) f.provenance.push_back(line);
  }
  std::sort(f.provenance.begin(), f.provenance.end());
}
}  // namespace

Finding evaluateRule(const Ruleset& rs, const Rule& rule, const FactSheet& sheet, const HoldFacts* hold,
                     const FactRegistry& registry) {
  Finding f;
  f.rulesetId = rs.id;
  f.ruleId = rule.id;
  f.title = rule.title;
  f.code = rule.code;
  f.edition = rule.edition;
  f.amendment = rule.amendment;
  f.clause = rule.clause;
  f.subject = hold ? hold->name : "ship";
  f.kind = toString(rule.kind);
  f.severity = toString(rule.severity);
  f.confidence = toString(rule.confidence);
  f.toVerify = toVerify(rule.confidence);
  f.confidenceNote = rule.confidenceNote;
  f.tags = rule.tags;
  const EvalContext ctx{&sheet, hold, &registry};

  const EvalValue app = rule.applicability->evaluate(ctx);
  addProvenance(f, app.used, sheet, hold, registry);
  if (!app.known) {
    f.verdict = Verdict::Manual;
    f.missing = app.missing;
    f.message = "Whether the rule applies cannot be decided: missing " + join(app.missing) + ".";
    return f;
  }
  if (!app.boolean) {
    f.verdict = Verdict::NotApplicable;
    f.message = "Not applicable (" + rule.applicability->text() + " is false).";
    return f;
  }
  const Verdict bad = rule.severity == Severity::Fail ? Verdict::Fail : Verdict::Warn;
  switch (rule.checkType) {
    case CheckType::Manual:
      f.verdict = Verdict::Manual;
      f.message = rule.instruction;
      f.recommendation = rule.recommendation;
      return f;
    case CheckType::Condition: {
      const EvalValue c = rule.condition->evaluate(ctx);
      addProvenance(f, c.used, sheet, hold, registry);
      if (!c.known) {
        f.verdict = Verdict::Manual;
        f.missing = c.missing;
        f.message = "Not checked: missing " + join(c.missing) + ".";
        return f;
      }
      f.verdict = c.boolean ? Verdict::Pass : bad;
      break;
    }
    case CheckType::Compare: {
      const EvalValue a = rule.attained->evaluate(ctx), r = rule.required->evaluate(ctx);
      addProvenance(f, a.used, sheet, hold, registry);
      addProvenance(f, r.used, sheet, hold, registry);
      const std::string unit = rule.attained->type().unit.str();
      f.op = rule.op;
      if (a.known) f.attained = Quantity{a.number, unit};
      if (r.known) f.required = Quantity{r.number, unit};
      if (!a.known || !r.known) {
        std::vector<std::string> m = a.missing;
        for (const auto& x : r.missing)
          if (std::find(m.begin(), m.end(), x) == m.end()) m.push_back(x);
        std::sort(m.begin(), m.end());
        f.verdict = Verdict::Manual;
        f.missing = m;
        f.message = "Not checked: missing " + join(m) + ".";
        return f;
      }
      const bool below = rule.op == "<" || rule.op == "<=";
      f.margin = Quantity{below ? r.number - a.number : a.number - r.number, unit};
      const bool ok = rule.op == "<" ? a.number < r.number : rule.op == "<=" ? a.number <= r.number
                    : rule.op == ">" ? a.number > r.number : a.number >= r.number;
      f.verdict = ok ? Verdict::Pass : bad;
      break;
    }
  }
  if (f.verdict != Verdict::Pass) {
    f.message = rule.message;
    f.recommendation = rule.recommendation;
  }
  return f;
}

std::vector<Finding> evaluate(const Catalogue& catalogue, const FactSheet& sheet, const std::vector<std::string>& rulesetIds) {
  validate(sheet, catalogue.facts());
  // An id the catalogue does not have is refused: it used to select nothing, and a report
  // with no findings from that code is not a report that the code was checked.
  for (const auto& id : rulesetIds) {
    bool known = false;
    std::string have;
    for (const auto& rs : catalogue.rulesets()) {
      known = known || rs.id == id;
      have += (have.empty() ? "" : ", ") + rs.id;
    }
    if (!known) throw std::invalid_argument("evaluate: no rule set '" + id + "' in the catalogue (it has: " + have + ")");
  }
  std::vector<Finding> out;
  for (const auto& rs : catalogue.rulesets()) {
    if (!rulesetIds.empty() && std::find(rulesetIds.begin(), rulesetIds.end(), rs.id) == rulesetIds.end()) continue;
    for (const auto& rule : rs.rules) {
      if (rule.scope == FactScope::Ship) {
        out.push_back(evaluateRule(rs, rule, sheet, nullptr, catalogue.facts()));
      } else if (sheet.holds.empty()) {
        Finding f = evaluateRule(rs, rule, sheet, nullptr, catalogue.facts());
        f.subject = "(no hold)";
        if (f.verdict != Verdict::NotApplicable) {
          f.verdict = Verdict::Manual;
          f.message = "A hold rule, and the condition gives no hold facts.";
        }
        out.push_back(std::move(f));
      } else {
        for (const auto& h : sheet.holds) out.push_back(evaluateRule(rs, rule, sheet, &h, catalogue.facts()));
      }
    }
  }
  return out;
}

}  // namespace bulkshift::rules
