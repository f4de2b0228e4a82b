// Rule fixtures (tests/rules/fixtures/rule_fixtures.json): facts in, expected findings out,
// for every rule of the shipped catalogue, with each boundary. A coverage check makes sure
// every rule is seen both passing and not passing (manual rules: MANUAL and N/A).
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "bulkshift/rules/engine.hpp"
#include "rules_test_util.hpp"

using namespace bulkshift::rules;
using namespace rules_test;
using nlohmann::json;

namespace {

const json& fixtures() {
  static const json j = json::parse(readText(fs::path(std::getenv("BULKSHIFT_SOURCE_DIR")) / "tests/rules/fixtures/rule_fixtures.json"));
  return j;
}

FactValue factFrom(const json& v) {
  if (v.is_boolean()) return FactValue{v.get<bool>(), "", Provenance::Declared, "fixture"};
  if (v.is_string()) return FactValue{v.get<std::string>(), "", Provenance::Declared, "fixture"};
  return FactValue{v.at(0).get<double>(), v.at(1).get<std::string>(), Provenance::Declared, "fixture"};
}
void apply(std::map<std::string, FactValue>& into, const json& facts) {
  for (auto it = facts.begin(); it != facts.end(); ++it) into[it.key()] = factFrom(it.value());
}

FactSheet sheetFor(const json& c) {
  const json& base = fixtures().at("base");
  FactSheet s;
  apply(s.ship, base.at("ship"));
  for (const auto& h : base.at("holds")) apply(s.hold(h.at("name").get<std::string>()).facts, h.at("facts"));
  if (c.contains("ship")) apply(s.ship, c["ship"]);
  if (c.contains("hold 1")) apply(s.hold("hold 1").facts, c["hold 1"]);
  if (c.contains("extra_holds"))
    for (const auto& h : c["extra_holds"]) apply(s.hold(h.at("name").get<std::string>()).facts, h.at("facts"));
  if (c.contains("unset"))
    for (const auto& u : c["unset"]) {
      const std::string p = u.get<std::string>();
      const auto slash = p.find('/');
      const std::string where = p.substr(0, slash), name = p.substr(slash + 1);
      const std::size_t n = where == "ship" ? s.ship.erase(name) : s.hold(where).facts.erase(name);
      EXPECT_EQ(n, 1u) << "fixture unsets a fact it does not have: " << p;
    }
  return s;
}

const Finding* find(const std::vector<Finding>& fs, const std::string& rule, const std::string& subject) {
  for (const auto& f : fs)
    if (f.ruleId == rule && f.subject == subject) return &f;
  return nullptr;
}

}  // namespace

// Margins, limits and attained values are compared within 1e-9 in the rule's unit: the
// inputs are short decimals and the arithmetic (B/10, 0.8 x deck edge, a + 3) is exact to
// about 1e-15 relative; 1e-9 is far above that and far below any decimal in the fixtures.
constexpr double kTol = 1e-9;

TEST(RuleFixtures, EveryCaseGivesItsExpectedFindings) {
  const auto& cat = shipped();
  std::map<std::string, std::set<std::string>> seen;  // rule id -> verdicts asserted
  for (const auto& c : fixtures().at("cases")) {
    const std::string name = c.at("name").get<std::string>();
    SCOPED_TRACE(name);
    const auto findings = evaluate(cat, sheetFor(c));
    for (const auto& e : c.at("expect")) {
      const std::string rule = e.at("rule").get<std::string>();
      const std::string subject = e.value("subject", std::string("ship"));
      const Finding* f = find(findings, rule, subject);
      ASSERT_NE(f, nullptr) << "no finding for " << rule << " / " << subject;
      const std::string want = e.at("verdict").get<std::string>();
      EXPECT_EQ(toString(f->verdict), want) << rule << " / " << subject << ": " << f->message;
      seen[rule].insert(want);
      auto num = [&](const char* key, const std::optional<Quantity>& q) {
        if (!e.contains(key)) return;
        ASSERT_TRUE(q.has_value()) << rule << ": no " << key;
        EXPECT_NEAR(q->value, e[key].get<double>(), kTol) << rule << " " << key;
      };
      num("margin", f->margin);
      num("required", f->required);
      num("attained", f->attained);
    }
  }
  // Coverage: every rule of the catalogue is seen passing and not passing.
  for (const auto& rs : cat.rulesets())
    for (const auto& r : rs.rules) {
      const auto& v = seen[r.id];
      if (r.checkType == CheckType::Manual) {
        EXPECT_TRUE(v.count("MANUAL") && v.count("N/A")) << r.id << " needs MANUAL and N/A fixtures";
      } else {
        EXPECT_TRUE(v.count("PASS")) << r.id << " has no PASS fixture";
        EXPECT_TRUE(v.count("FAIL") || v.count("WARN")) << r.id << " has no FAIL/WARN fixture";
      }
    }
}

TEST(RuleFixtures, BaseFindingsAreDeterministicAndOrdered) {
  const auto& cat = shipped();
  json base;
  base["name"] = "base";
  const auto a = evaluate(cat, sheetFor(base)), b = evaluate(cat, sheetFor(base));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].ruleId, b[i].ruleId);
    EXPECT_EQ(a[i].verdict, b[i].verdict);
  }
  // Rulesets by id, rules by id within a ruleset.
  for (std::size_t i = 1; i < a.size(); ++i) {
    EXPECT_LE(a[i - 1].rulesetId, a[i].rulesetId);
    if (a[i - 1].rulesetId == a[i].rulesetId) {
      EXPECT_LE(a[i - 1].ruleId, a[i].ruleId);
    }
  }
  std::size_t n = 0;
  for (const auto& rs : cat.rulesets()) n += rs.rules.size();
  EXPECT_EQ(a.size(), n);  // one hold: one finding per rule
}

TEST(RuleFixtures, FindingsCarryClauseEditionConfidenceAndProvenance) {
  const auto& cat = shipped();
  json c;
  c["hold 1"] = {{"cargo.angle_of_repose_deg", {35, "deg"}}, {"hold.surface_unevenness_m", {1.6, "m"}}};
  FactSheet s = sheetFor(c);
  s.hold("hold 1").facts["hold.surface_unevenness_m"].provenance = Provenance::Simulated;
  const auto fs = evaluate(cat, s);
  const Finding* f = find(fs, "imsbc.5.3.3.trim_30_35", "hold 1");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->verdict, Verdict::Fail);
  EXPECT_EQ(f->clause, "5.3.3");
  EXPECT_EQ(f->code, "IMSBC");
  EXPECT_EQ(f->edition, "2008 (MSC.268(85)) as amended");
  EXPECT_EQ(f->amendment, "07-23 (MSC.539(107))");
  EXPECT_EQ(f->confidence, "recalled");
  EXPECT_TRUE(f->toVerify);
  EXPECT_EQ(f->op, "<=");
  EXPECT_EQ(f->required->unit, "m");
  EXPECT_FALSE(f->message.empty());
  EXPECT_FALSE(f->recommendation.empty());
  const auto& p = f->provenance;
  EXPECT_NE(std::find(p.begin(), p.end(), "hold.surface_unevenness_m: simulated (fixture)"), p.end());
  EXPECT_NE(std::find(p.begin(), p.end(), "ship.breadth_m: declared (fixture)"), p.end());
  const Finding* g = find(fs, "is2008.a2.2.1.area_0_30", "ship");
  ASSERT_NE(g, nullptr);
  EXPECT_FALSE(g->toVerify);
  EXPECT_EQ(g->confidence, "primary");
}

TEST(RuleFixtures, BadFactsAreRejectedWithTheirPointer) {
  const auto& cat = shipped();
  FactSheet s;
  s.setNumber("ship.gm0_m", 1.0, "deg");
  s.setNumber("ship.gm_m", 1.0, "m");
  s.setBool("cargo.group_a", true);
  s.hold("hold 1").facts["cargo.aor_method"] = FactValue{std::string("eyeball"), "", Provenance::Declared, ""};
  s.hold("hold 1").facts["cargo.tml_pct"] = FactValue{true, "", Provenance::Declared, ""};
  try {
    evaluate(cat, s);
    FAIL() << "bad facts accepted";
  } catch (const FactError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("/ship/ship.gm0_m: is in \"deg\"; expected \"m\""), std::string::npos) << m;
    EXPECT_NE(m.find("/ship/ship.gm_m: unknown fact"), std::string::npos) << m;
    EXPECT_NE(m.find("/ship/cargo.group_a: is a hold-scope fact given for the ship"), std::string::npos) << m;
    EXPECT_NE(m.find("/holds/0/cargo.aor_method: is \"eyeball\"; expected one of: tilting_box, shipboard, simulated"), std::string::npos) << m;
    EXPECT_NE(m.find("/holds/0/cargo.tml_pct: is not a number"), std::string::npos) << m;
  }
}

TEST(RuleFixtures, HoldRulesWithoutHoldsAreManualNotSilent) {
  const auto& cat = shipped();
  FactSheet s;
  s.setNumber("ship.length_m", 180, "m");
  const auto fs = evaluate(cat, s);
  const Finding* f = find(fs, "imsbc.5.3.3.trim_30_35", "(no hold)");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->verdict, Verdict::Manual);
  const Finding* g = find(fs, "is2008.a2.2.4.gm0", "ship");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->verdict, Verdict::Manual);
  EXPECT_EQ(g->missing, std::vector<std::string>{"ship.gm0_m"});
}
