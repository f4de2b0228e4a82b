// The expression language: precedence, units, functions, three-valued logic, aggregates,
// and parse errors with their column.
#include <gtest/gtest.h>

#include "bulkshift/rules/expression.hpp"

using namespace bulkshift::rules;

namespace {
const FactRegistry& reg() {
  static const FactRegistry r = FactRegistry::parse(R"({"schema_version": 1, "facts": [
    {"name": "ship.b_m", "type": "number", "unit": "m", "scope": "ship", "description": "B"},
    {"name": "ship.heel_deg", "type": "number", "unit": "deg", "scope": "ship", "description": "heel"},
    {"name": "ship.area_m_rad", "type": "number", "unit": "m.rad", "scope": "ship", "description": "area"},
    {"name": "ship.ok", "type": "bool", "scope": "ship", "description": "ok"},
    {"name": "cargo.dense", "type": "bool", "scope": "hold", "description": "dense"},
    {"name": "cargo.method", "type": "enum", "values": ["a", "b"], "scope": "hold", "description": "m"}]})", "test-facts.json");
  return r;
}
FactSheet sheet() {
  FactSheet s;
  s.setNumber("ship.b_m", 23.0, "m");
  s.setNumber("ship.heel_deg", 10.0, "deg");
  s.setBool("ship.ok", true);
  s.hold("h1").facts["cargo.dense"] = FactValue{false, "", Provenance::Declared, ""};
  s.hold("h2").facts["cargo.method"] = FactValue{std::string("b"), "", Provenance::Declared, ""};
  return s;
}
EvalValue run(const std::string& text, FactScope scope = FactScope::Ship, int hold = -1) {
  std::string err;
  auto e = Expression::parse(text, reg(), scope, err);
  EXPECT_TRUE(e) << err;
  if (!e) return {};
  static FactSheet s;
  s = sheet();
  return e->evaluate({&s, hold >= 0 ? &s.holds[hold] : nullptr, &reg()});
}
std::string error(const std::string& text, FactScope scope = FactScope::Ship) {
  std::string err;
  auto e = Expression::parse(text, reg(), scope, err);
  EXPECT_FALSE(e) << text << " parsed";
  return err;
}
}  // namespace

TEST(Expression, ArithmeticPrecedenceAndUnits) {
  EXPECT_DOUBLE_EQ(run("ship.b_m / 10 + 1[m] * 2").number, 4.3);
  EXPECT_DOUBLE_EQ(run("min(ship.b_m / 10, 1.5[m])").number, 1.5);
  EXPECT_DOUBLE_EQ(run("max(ship.b_m / 10, 1.5[m], 2[m])").number, 2.3);
  EXPECT_DOUBLE_EQ(run("-(2[m]) + abs(-3[m])").number, 1.0);
  EXPECT_DOUBLE_EQ(run("sqrt(4[m2])").number, 2.0);
  EXPECT_NEAR(run("to_rad(ship.heel_deg)").number, 10.0 * 3.141592653589793 / 180.0, 1e-15);
  EXPECT_TRUE(run("ship.heel_deg <= 12[deg] and not (ship.b_m < 20[m])").boolean);
  EXPECT_TRUE(run("1 < 2 or 3 > 4 and false").boolean);  // and binds tighter than or
  EXPECT_DOUBLE_EQ(run("if(ship.ok, 1[m], 2[m])").number, 1.0);
  EXPECT_DOUBLE_EQ(run("1.5e1").number, 15.0);
  std::string err;
  auto e = Expression::parse("ship.area_m_rad / ship.b_m", reg(), FactScope::Ship, err);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->type().unit.str(), "rad");
  e = Expression::parse("ship.b_m * ship.b_m / 2[s]", reg(), FactScope::Ship, err);
  EXPECT_EQ(e->type().unit.str(), "m2/s");
}

TEST(Expression, ThreeValuedLogicWithMissingFacts) {
  // ship.area_m_rad is not in the sheet.
  auto v = run("ship.area_m_rad >= 0.055[m.rad]");
  EXPECT_FALSE(v.known);
  EXPECT_EQ(v.missing, std::vector<std::string>{"ship.area_m_rad"});
  EXPECT_TRUE(run("false and ship.area_m_rad > 0[m.rad]").known);           // false decides
  EXPECT_FALSE(run("false and ship.area_m_rad > 0[m.rad]").boolean);
  EXPECT_TRUE(run("ship.ok or ship.area_m_rad > 0[m.rad]").boolean);        // true decides
  EXPECT_FALSE(run("true and ship.area_m_rad > 0[m.rad]").known);
  EXPECT_FALSE(run("not (ship.area_m_rad > 0[m.rad])").known);
  EXPECT_TRUE(run("present(ship.b_m) and not present(ship.area_m_rad)").boolean);
  EXPECT_FALSE(run("1[m] / (ship.b_m - 23[m]) > 0").known);  // division by zero is unknown, not infinite
}

TEST(Expression, AggregatesOverHolds) {
  EXPECT_FALSE(run("any_hold(cargo.dense)").known);  // h1 false, h2 unknown
  EXPECT_TRUE(run("any_hold(cargo.method == \"b\")").boolean);
  EXPECT_FALSE(run("all_hold(cargo.dense)").boolean);  // h1 false decides
  EXPECT_TRUE(run("cargo.method == \"b\"", FactScope::Hold, 1).boolean);
  EXPECT_FALSE(run("cargo.method == \"b\"", FactScope::Hold, 0).known);
}

TEST(Expression, ErrorsNameTheColumnAndTheReason) {
  EXPECT_EQ(error("ship.b_m <= 1.5"), "column 10: unit mismatch in a comparison: [m] against [1] (in \"ship.b_m <= 1.5\")");
  EXPECT_NE(error("ship.heel_deg < 0.2[rad]").find("[deg] against [rad]"), std::string::npos);
  EXPECT_NE(error("ship.b_m + ship.heel_deg > 0[m]").find("column 10: unit mismatch in '+'"), std::string::npos);
  EXPECT_NE(error("ship.beam_m > 1[m]").find("column 1: unknown fact \"ship.beam_m\""), std::string::npos);
  EXPECT_NE(error("ship.b_m ^ 2").find("column 10: unknown operator or character '^'"), std::string::npos);
  EXPECT_NE(error("cube(ship.b_m)").find("unknown function \"cube\""), std::string::npos);
  EXPECT_NE(error("ship.b_m > 1[furlong]").find("\"furlong\" is not a unit"), std::string::npos);
  EXPECT_NE(error("cargo.dense").find("hold fact \"cargo.dense\" in a ship-scope expression"), std::string::npos);
  EXPECT_NE(error("cargo.method == \"c\"", FactScope::Hold).find("\"c\" is not a value of cargo.method"), std::string::npos);
  EXPECT_NE(error("1 < 2 < 3").find("chained comparison"), std::string::npos);
  EXPECT_NE(error("ship.ok + 1").find("needs a number, got a boolean"), std::string::npos);
  EXPECT_NE(error("min(1[m])").find("min() takes 2 or more argument(s), got 1"), std::string::npos);
  EXPECT_NE(error("sqrt(ship.b_m)").find("sqrt() of [m] has no unit"), std::string::npos);
  EXPECT_NE(error("present(1)").find("present() takes one fact name"), std::string::npos);
  EXPECT_NE(error("(ship.b_m > 1[m]").find("expected ')'"), std::string::npos);
  EXPECT_NE(error("ship.b_m > 1[m] ship.ok").find("after the end of the expression"), std::string::npos);
  EXPECT_NE(error("any_hold(any_hold(cargo.dense))").find("cannot be nested"), std::string::npos);
  EXPECT_NE(error("to_rad(ship.b_m)").find("to_rad() needs a quantity in deg"), std::string::npos);
}

TEST(Units, ParseAndPrint) {
  for (const char* u : {"1", "m", "m.rad", "m4", "m3/t", "t/m3", "rad/s", "deg", "pct", "day", "month", "year"}) {
    auto p = parseUnit(u);
    ASSERT_TRUE(p) << u;
    EXPECT_EQ(p->str(), u);
  }
  EXPECT_EQ(parseUnit("rad.m")->str(), "m.rad");
  EXPECT_EQ(parseUnit("t.m")->str(), "m.t");
  for (const char* bad : {"", "kg", "m/", "/m", "m//s", "m..rad", "m1", "m/1", "m12"}) EXPECT_FALSE(parseUnit(bad)) << bad;
}
