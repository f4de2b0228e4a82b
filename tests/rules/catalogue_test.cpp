// The loader: the shipped catalogue loads whole; malformed rule, controls, manifest, facts
// and table files are rejected naming the file, the JSON pointer and the reason.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <set>

#include <nlohmann/json.hpp>

#include "bulkshift/rules/catalogue.hpp"
#include "bulkshift/rules/hash.hpp"
#include "rules_test_util.hpp"

using namespace bulkshift::rules;
using namespace rules_test;

TEST(Catalogue, ShippedCatalogueLoadsWhole) {
  ASSERT_FALSE(sourceCatalogue().empty()) << "BULKSHIFT_SOURCE_DIR not set";
  const Catalogue* c = nullptr;
  try {
    c = &shipped();
  } catch (const CatalogueError& e) {
    FAIL() << e.what();
  }
  std::set<std::string> ids;
  for (const auto& rs : c->rulesets()) ids.insert(rs.id);
  EXPECT_EQ(ids, (std::set<std::string>{"bulkshift/1", "grain-code/1991", "imsbc/2008-amdt-07-23", "is-code/2008",
                                        "solas/xii-consolidated"}));
  std::size_t n = 0;
  for (const auto& rs : c->rulesets()) {
    n += rs.rules.size();
    EXPECT_FALSE(rs.controls.empty()) << rs.id;
    EXPECT_EQ(rs.hash.size(), 16u);
    for (const auto& r : rs.rules) {
      EXPECT_EQ(r.code, rs.code);
      EXPECT_FALSE(r.clause.empty()) << r.id;
      EXPECT_EQ(r.hash.size(), 16u) << r.id;
      if (r.kind == RuleKind::Tool) {
        EXPECT_FALSE(r.rationale.empty()) << r.id;
      }
      if (toVerify(r.confidence)) {
        EXPECT_FALSE(r.confidenceNote.empty()) << r.id;
      }
    }
  }
  EXPECT_EQ(n, 32u);  // the rules of docs/rules.md "Editions shipped"
}

// The Group A rules (liquefaction: IMSBC 4.5 and 7.3) are cargo-shift checks: a liquefied
// cargo shifts. Each is tagged cargo_shift, so that a FAIL of one raises the cargo-shift
// risk; 4.5.1 (the TML test's age) was untagged before 2026-12-24, and a stale TML test then
// failed the condition with the risk LOW ("every applicable cargo-shift check passed").
TEST(Catalogue, EveryGroupARuleIsACargoShiftCheck) {
  int groupA = 0;
  for (const auto& rs : shipped().rulesets())
    for (const auto& r : rs.rules) {
      const std::string text = readText(sourceCatalogue() / r.file);
      const auto j = nlohmann::json::parse(text);
      if (j.at("applicability").get<std::string>().find("cargo.group_a") == std::string::npos) continue;
      ++groupA;
      EXPECT_NE(std::find(r.tags.begin(), r.tags.end(), "cargo_shift"), r.tags.end()) << r.id;
    }
  EXPECT_EQ(groupA, 5);  // 4.5.1, 4.5.2 (two), 7.3.1, 7.3.2
}

TEST(Catalogue, HashesAreTheFnvOfTheFileBytes) {
  const auto& c = shipped();
  for (const auto& rs : c.rulesets())
    for (const auto& f : rs.files) EXPECT_EQ(f.hash, hex64(fnv1a64(readText(sourceCatalogue() / f.path)))) << f.path;
  // FNV-1a 64 reference values (the published test vectors: "" and "a").
  EXPECT_EQ(hex64(fnv1a64("")), "cbf29ce484222325");
  EXPECT_EQ(hex64(fnv1a64("a")), "af63dc4c8601ec8c");
}

TEST(Catalogue, RecalledValuesAreMarkedToVerify) {
  // rules.md tags the +3 deg conversion, the Section 5 clause numbers and the phi1 tables [R].
  const auto& c = shipped();
  for (const char* id : {"imsbc.app2.2.2.shipboard_conversion", "imsbc.5.3.3.trim_30_35", "imsbc.5.3.4.trim_over_35",
                         "is2008.a2.3.area_b_over_a", "is2008.a2.3.table_validity"}) {
    const Rule* r = c.findRule(id);
    ASSERT_NE(r, nullptr) << id;
    EXPECT_TRUE(toVerify(r->confidence)) << id;
  }
  EXPECT_FALSE(toVerify(c.findRule("is2008.a2.2.1.area_0_30")->confidence));
}

// ---- a small writable catalogue for the rejection tests ------------------------------
namespace {
const char* kFacts = R"({"schema_version": 1, "facts": [
  {"name": "ship.gm0_m", "type": "number", "unit": "m", "scope": "ship", "description": "GM"},
  {"name": "ship.heel_deg", "type": "number", "unit": "deg", "scope": "ship", "description": "heel"},
  {"name": "cargo.group_a", "type": "bool", "scope": "hold", "description": "A"}]})";
const char* kManifest = R"({"schema_version": 1, "code": "TEST", "edition": "1", "amendment": "0", "title": "t"})";
const char* kControls = R"({"schema_version": 1, "code": "TEST", "edition": "1", "controls": [
  {"clause": "1", "title": "one", "status": "automated", "rules": ["t.gm"]}]})";
std::string rule(const std::string& check, const std::string& extra = "") {
  return R"({"schema_version": 1, "id": "t.gm", "title": "GM", "clause": "1", "code": "TEST", "edition": "1",
    "amendment": "0", "kind": "regulation", "scope": "ship", "applicability": "true", "check": )" + check +
         R"(, "severity": "fail", "message": "low GM", "confidence": "primary")" + extra + "}";
}
const char* kGoodCheck = R"({"type": "compare", "attained": "ship.gm0_m", "op": ">=", "required": "0.15[m]"})";

fs::path makeCatalogue(const std::string& name, const std::string& ruleText, const std::string& controls = kControls) {
  const fs::path d = freshDir(name);
  writeText(d / "facts.json", kFacts);
  writeText(d / "test/1/manifest.json", kManifest);
  writeText(d / "test/1/controls.json", controls);
  writeText(d / "test/1/rules/t.gm.json", ruleText);
  return d;
}
// Loads and returns the problems ("" if it loaded).
Problems problemsOf(const fs::path& d) {
  try {
    Catalogue::load(d);
  } catch (const CatalogueError& e) {
    return e.problems();
  }
  return {};
}
bool has(const Problems& p, const std::string& file, const std::string& pointer, const std::string& reasonPart) {
  for (const auto& x : p.items)
    if (x.file == file && x.pointer == pointer && x.reason.find(reasonPart) != std::string::npos) return true;
  return false;
}
const std::string kRuleFile = "test/1/rules/t.gm.json";
}  // namespace

TEST(CatalogueRejects, AGoodRuleLoads) {
  const auto d = makeCatalogue("good", rule(kGoodCheck));
  const Problems p = problemsOf(d);
  EXPECT_TRUE(p.empty()) << p.str();
}

TEST(CatalogueRejects, UnknownFact) {
  const auto p = problemsOf(makeCatalogue("unknown_fact", rule(R"({"type": "compare", "attained": "ship.gm_m", "op": ">=", "required": "0.15[m]"})")));
  EXPECT_TRUE(has(p, kRuleFile, "/check/attained", "unknown fact \"ship.gm_m\"")) << p.str();
  EXPECT_NE(p.str().find("t.gm.json: /check/attained: column 1: unknown fact"), std::string::npos) << p.str();
}

TEST(CatalogueRejects, UnknownOperatorInAnExpressionAndInTheCheck) {
  auto p = problemsOf(makeCatalogue("unknown_op_expr", rule(R"({"type": "compare", "attained": "ship.gm0_m % 2", "op": ">=", "required": "0.15[m]"})")));
  EXPECT_TRUE(has(p, kRuleFile, "/check/attained", "column 12: unknown operator or character '%'")) << p.str();
  p = problemsOf(makeCatalogue("unknown_op_check", rule(R"({"type": "compare", "attained": "ship.gm0_m", "op": "=>", "required": "0.15[m]"})")));
  EXPECT_TRUE(has(p, kRuleFile, "/check/op", "unknown operator \"=>\"")) << p.str();
  p = problemsOf(makeCatalogue("unknown_fn", rule(R"j({"type": "compare", "attained": "mean(ship.gm0_m, 1[m])", "op": ">=", "required": "0.15[m]"})j")));
  EXPECT_TRUE(has(p, kRuleFile, "/check/attained", "unknown function \"mean\"")) << p.str();
}

TEST(CatalogueRejects, WrongType) {
  auto p = problemsOf(makeCatalogue("wrong_type", rule(kGoodCheck, R"(, "references": "rules.md")")));
  EXPECT_TRUE(has(p, kRuleFile, "/references", "is a string; expected an array of strings")) << p.str();
  p = problemsOf(makeCatalogue("wrong_type2", rule(R"({"type": "compare", "attained": "ship.gm0_m", "op": ">=", "required": 0.15})")));
  EXPECT_TRUE(has(p, kRuleFile, "/check/required", "is a number (0.15); expected a string")) << p.str();
  // A boolean expression where a number is needed, a number where a boolean is needed.
  p = problemsOf(makeCatalogue("wrong_type3", rule(R"({"type": "condition", "expr": "ship.gm0_m"})")));
  EXPECT_TRUE(has(p, kRuleFile, "/check/expr", "expected a boolean")) << p.str();
}

TEST(CatalogueRejects, MissingField) {
  std::string r = rule(kGoodCheck);
  r.erase(r.find(R"("message": "low GM", )"), std::string(R"("message": "low GM", )").size());
  const auto p = problemsOf(makeCatalogue("missing", r));
  EXPECT_TRUE(has(p, kRuleFile, "/message", "missing field")) << p.str();
}

TEST(CatalogueRejects, UnitMismatch) {
  auto p = problemsOf(makeCatalogue("unit1", rule(R"({"type": "compare", "attained": "ship.gm0_m", "op": ">=", "required": "0.15[m.rad]"})")));
  EXPECT_TRUE(has(p, kRuleFile, "/check/required", "unit mismatch: attained is [m], required is [m.rad]")) << p.str();
  p = problemsOf(makeCatalogue("unit2", rule(R"j({"type": "condition", "expr": "ship.heel_deg <= to_rad(12[deg]) + ship.gm0_m"})j")));
  EXPECT_TRUE(has(p, kRuleFile, "/check/expr", "unit mismatch in '+': [rad] against [m]")) << p.str();
  p = problemsOf(makeCatalogue("unit3", rule(R"({"type": "condition", "expr": "ship.heel_deg <= 0.2[rad]"})")));
  EXPECT_TRUE(has(p, kRuleFile, "/check/expr", "unit mismatch in a comparison: [deg] against [rad]")) << p.str();
}

TEST(CatalogueRejects, AllProblemsAtOnceAndCrossFileChecks) {
  std::string r = rule(R"({"type": "compare", "attained": "ship.gm_m", "op": "=>", "required": "0.15[m]"})", R"(, "colour": "red")");
  r.replace(r.find(R"("confidence": "primary")"), std::string(R"("confidence": "primary")").size(), R"("confidence": "recalled")");
  const auto p = problemsOf(makeCatalogue("many", r,
                                          R"({"schema_version": 1, "code": "TEST", "edition": "1", "controls": [
    {"clause": "1", "title": "one", "status": "sometimes", "rules": ["t.nothing"]}]})"));
  EXPECT_TRUE(has(p, kRuleFile, "/check/attained", "unknown fact")) << p.str();
  EXPECT_TRUE(has(p, kRuleFile, "/check/op", "unknown operator")) << p.str();
  EXPECT_TRUE(has(p, kRuleFile, "/colour", "unknown field")) << p.str();
  EXPECT_TRUE(has(p, kRuleFile, "/confidence_note", "must say what is to verify")) << p.str();
  EXPECT_TRUE(has(p, "test/1/controls.json", "/controls/0/status", "expected automated, partial or manual")) << p.str();
  EXPECT_TRUE(has(p, "test/1/controls.json", "/controls/0/rules/0", "\"t.nothing\" is not a rule of test/1")) << p.str();
}

TEST(CatalogueRejects, RuleCitedByNoControlAndEditionMismatch) {
  auto p = problemsOf(makeCatalogue("uncited", rule(kGoodCheck), R"({"schema_version": 1, "code": "TEST", "edition": "1", "controls": [
    {"clause": "2", "title": "other", "status": "manual", "rules": [], "notes": "n"}]})"));
  EXPECT_TRUE(has(p, "test/1/controls.json", "/controls", "rule \"t.gm\" is cited by no control")) << p.str();
  std::string r = rule(kGoodCheck);
  r.replace(r.find(R"("edition": "1")"), 14, R"("edition": "2")");
  p = problemsOf(makeCatalogue("edition", r));
  EXPECT_TRUE(has(p, kRuleFile, "/edition", "the edition's manifest says \"1\"")) << p.str();
}

TEST(CatalogueRejects, HoldFactInAShipRule) {
  std::string r = rule(kGoodCheck);
  const std::string from = R"("applicability": "true")";
  r.replace(r.find(from), from.size(), R"("applicability": "cargo.group_a")");
  const auto p = problemsOf(makeCatalogue("scope", r));
  EXPECT_TRUE(has(p, kRuleFile, "/applicability", "hold fact \"cargo.group_a\" in a ship-scope expression")) << p.str();
}

TEST(CatalogueRejects, InvalidJsonAndStrayFiles) {
  const auto d = makeCatalogue("json", "{\"schema_version\": 1, \"id\": ");
  writeText(d / "test/1/notes.txt", "x");
  const auto p = problemsOf(d);
  EXPECT_TRUE(has(p, kRuleFile, "", "not valid JSON")) << p.str();
  EXPECT_TRUE(has(p, "test/1/notes.txt", "", "unexpected file")) << p.str();
}

// A key twice in one object is refused at its pointer: the parser keeps the last silently, so
// a check with two "required" fields used to test whichever came second. Nested objects and
// arrays of objects give their own pointers; the same key in two sibling objects is fine.
TEST(CatalogueRejects, DuplicateKeys) {
  const auto d = makeCatalogue("dup", rule(R"({"type": "compare", "attained": "ship.gm0_m", "op": ">=",
      "required": "0.15[m]", "required": "0.05[m]"})", R"(, "tags": ["cargo_shift"], "severity": "warn")"));
  writeText(d / "test/1/controls.json", R"({"schema_version": 1, "code": "TEST", "edition": "1", "controls": [
    {"clause": "1", "title": "one", "status": "automated", "rules": ["t.gm"]},
    {"clause": "2", "title": "two", "title": "deux", "status": "automated", "rules": []}]})");
  const auto p = problemsOf(d);
  EXPECT_TRUE(has(p, kRuleFile, "/check/required", "duplicate key")) << p.str();
  EXPECT_TRUE(has(p, kRuleFile, "/severity", "duplicate key")) << p.str();
  EXPECT_TRUE(has(p, "test/1/controls.json", "/controls/1/title", "duplicate key")) << p.str();
  std::size_t dups = 0;
  for (const auto& x : p.items) dups += x.reason.find("duplicate key") != std::string::npos;
  EXPECT_EQ(dups, 3u) << p.str();  // "clause", "rules" and "status" in both controls are not
}

// A tag steers the report (cargo_shift: the cargo-shift risk), so a misspelt one is refused.
TEST(CatalogueRejects, UnknownTag) {
  const auto d = makeCatalogue("tag", rule(kGoodCheck, R"(, "tags": ["cargo_shift", "cargo-shift"])"));
  const auto p = problemsOf(d);
  EXPECT_TRUE(has(p, kRuleFile, "/tags/1", "is \"cargo-shift\"; expected a known tag: cargo_shift")) << p.str();
  std::size_t inRule = 0;  // the rule is then not loaded, so controls.json's citation of it fails too
  for (const auto& x : p.items) inRule += x.file == kRuleFile;
  EXPECT_EQ(inRule, 1u) << p.str();  // the known tag before it is accepted
}

TEST(CatalogueRejects, BadFactsRegistry) {
  const auto d = makeCatalogue("facts", rule(kGoodCheck));
  writeText(d / "facts.json", R"({"schema_version": 1, "facts": [
    {"name": "ship.gm0_m", "type": "number", "unit": "deg", "scope": "ship", "description": "GM"},
    {"name": "ship.flag", "type": "boolean", "scope": "ship", "description": "x"},
    {"name": "Ship", "type": "number", "unit": "furlong", "scope": "deck", "description": "x"}]})");
  const auto p = problemsOf(d);
  EXPECT_TRUE(has(p, "facts.json", "/facts/0/unit", "ends in a suffix for \"m\"")) << p.str();
  EXPECT_TRUE(has(p, "facts.json", "/facts/1/type", "expected number, bool or enum")) << p.str();
  EXPECT_TRUE(has(p, "facts.json", "/facts/2/name", "is not a fact name")) << p.str();
  EXPECT_TRUE(has(p, "facts.json", "/facts/2/unit", "\"furlong\" is not a unit")) << p.str();
  EXPECT_TRUE(has(p, "facts.json", "/facts/2/scope", "expected ship or hold")) << p.str();
}

TEST(CatalogueRejects, BadTable) {
  const auto d = makeCatalogue("table", rule(kGoodCheck));
  writeText(d / "test/1/tables/t.json", R"({"schema_version": 1, "tables": [
    {"name": "X1", "x": "B/d", "y": "X1", "clause": "c", "confidence": "primary", "points": [[2.5, 0.98], [2.4, 1.0]]}]})");
  const auto p = problemsOf(d);
  EXPECT_TRUE(has(p, "test/1/tables/t.json", "/tables/0/points/1/0", "expected ascending x")) << p.str();
}
