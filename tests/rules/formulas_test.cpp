// Formulas behind fact definitions (weather-criterion phi1, grain heeling arms, test ages),
// the atomic writer, and the rules list / show service.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bulkshift/rules/atomic_write.hpp"
#include "bulkshift/rules/formulas.hpp"
#include "bulkshift/rules/service.hpp"
#include "rules_test_util.hpp"

using namespace bulkshift::rules;
using namespace rules_test;

// No published worked example of phi1 could be found (IMO's explanatory notes
// MSC.1/Circ.1281 and the A.749(18) pages on imorules.com give the procedure, not a worked
// case; searches for a textbook or class example gave none with all inputs and the result).
// So this is a hand calculation, kept here, for a handysize bulk carrier:
//   B = 23.0 m, d = 9.0 m, L_wl = 135 m, C_B = 0.80, A_k = 40 m2, KG = 8.2 m, GM = 1.6 m.
//   B/d = 2.5556 -> X1 = 0.98 - 0.5556 x 0.02 = 0.96889 (between 2.5 and 2.6)
//   C_B = 0.80 >= 0.70 -> X2 = 1.00
//   A_k 100/(L B) = 4000/3105 = 1.2882 -> k = 0.98 - 0.5765 x 0.03 = 0.96271 (between 1.0 and 1.5)
//   OG = KG - d = -0.8 m -> r = 0.73 + 0.6 (-0.8/9) = 0.67667
//   C = 0.373 + 0.023 x 2.5556 - 0.043 x 1.35 = 0.37373
//   T = 2 C B / sqrt(GM) = 17.1915 / 1.26491 = 13.591 s -> s = 0.065 - 0.7955 x 0.012 = 0.055454
//   phi1 = 109 x 0.96271 x 0.96889 x 1.00 x sqrt(0.67667 x 0.055454) = 19.69 deg
// The brief asks for 1 %; the arithmetic is exact, so the intermediates are held to 1e-4
// relative (the hand values are rounded to 5 digits) and phi1 to 0.1 %.
TEST(WeatherCriterion, RollAngleMatchesTheHandCalculation) {
  const auto t = WeatherTables::fromCatalogue(shipped());
  RollAngleInputs in;
  in.breadth_m = 23.0;
  in.draught_m = 9.0;
  in.lengthWaterline_m = 135.0;
  in.blockCoefficient = 0.80;
  in.bilgeKeelArea_m2 = 40.0;
  in.kg_m = 8.2;
  in.gm_m = 1.6;
  const auto r = rollAngle(t, in);
  auto rel = [](double a, double b) { return std::fabs(a - b) / std::fabs(b); };
  EXPECT_LT(rel(r.x1, 0.96889), 1e-4);
  EXPECT_DOUBLE_EQ(r.x2, 1.0);
  EXPECT_LT(rel(r.k, 0.96271), 1e-4);
  EXPECT_LT(rel(r.r, 0.67667), 1e-4);
  EXPECT_LT(rel(r.rollPeriod_s, 13.591), 1e-4);
  EXPECT_LT(rel(r.s, 0.055454), 1e-4);
  EXPECT_LT(rel(r.phi1_deg, 19.6946), 1e-3);
  // Sharp bilges: k = 0.7 whatever the keels.
  in.sharpBilge = true;
  EXPECT_LT(rel(rollAngle(t, in).phi1_deg, 19.6946 * 0.7 / 0.96271), 1e-3);
  // Ends of the tables are held: B/d = 2 -> X1 = 1; T = 5 s -> s = 0.100.
  EXPECT_DOUBLE_EQ(t.x1.interpolate(2.0), 1.0);
  EXPECT_DOUBLE_EQ(t.s.interpolate(5.0), 0.100);
  EXPECT_DOUBLE_EQ(t.s.interpolate(25.0), 0.035);
  in.gm_m = 0;
  EXPECT_THROW(rollAngle(t, in), std::invalid_argument);
  // Not a number is no end of a table (it read past the end before 2026-12-24), and a NaN
  // input is refused rather than turned into phi1 = 0 by the square root's guard.
  EXPECT_TRUE(std::isnan(t.x1.interpolate(std::nan(""))));
  EXPECT_TRUE(std::isnan(t.s.interpolate(std::numeric_limits<double>::infinity())));
  in.gm_m = 1.6;
  in.kg_m = std::nan("");
  EXPECT_THROW(rollAngle(t, in), std::invalid_argument);
  in.kg_m = 8.2;
  in.blockCoefficient = std::nan("");
  EXPECT_THROW(rollAngle(t, in), std::invalid_argument);
}

TEST(GrainCode, HeelingArms) {
  // VHM 12000 m4, SF 1.3 m3/t, Delta 30000 t: lambda0 = 12000 / 39000 = 0.30769 m.
  const auto a = grainHeelingArms(12000.0, 1.3, 30000.0);
  EXPECT_NEAR(a.lambda0_m, 12000.0 / 39000.0, 1e-15);
  EXPECT_NEAR(a.lambda40_m, 0.8 * 12000.0 / 39000.0, 1e-15);
  EXPECT_NEAR(grainHeelingArmAt(a, 20.0), 0.9 * a.lambda0_m, 1e-15);
  EXPECT_THROW(grainHeelingArms(1.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_DOUBLE_EQ(tiltingBoxFromShipboardDeg(35.0), 38.0);
}

TEST(TestAges, CalendarMonthsAndDays) {
  EXPECT_DOUBLE_EQ(monthsBetween("2026-01-15", "2026-07-15"), 6.0);
  EXPECT_GT(monthsBetween("2026-01-15", "2026-07-16"), 6.0);
  EXPECT_LT(monthsBetween("2026-01-15", "2026-07-14"), 6.0);
  EXPECT_NEAR(monthsBetween("2026-01-31", "2026-02-28"), 1.0, 1e-12);  // month end clamps
  EXPECT_EQ(daysBetween("2026-02-22", "2026-03-01"), 7);
  EXPECT_EQ(daysBetween("2024-02-22", "2024-03-01"), 8);  // leap year
  EXPECT_THROW(monthsBetween("2026-07-15", "2026-01-15"), std::invalid_argument);
  EXPECT_THROW(daysBetween("2026-02-30", "2026-03-01"), std::invalid_argument);
  EXPECT_THROW(daysBetween("15/01/2026", "2026-03-01"), std::invalid_argument);
}

TEST(AtomicWrite, WritesReplacesAndLeavesNoTemporary) {
  const auto d = freshDir("atomic");
  writeFileAtomic(d / "report.json", "first");
  writeFileAtomic(d / "report.json", "second");
  EXPECT_EQ(readText(d / "report.json"), "second");
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
  EXPECT_EQ(n, 1u);
  EXPECT_THROW(writeFileAtomic(d / "no/such/dir/x.json", "x"), std::runtime_error);
}

TEST(Service, ListAndShow) {
  const auto& c = shipped();
  const auto rows = listRules(c);
  std::size_t n = 0;
  for (const auto& rs : c.rulesets()) n += rs.rules.size();
  ASSERT_EQ(rows.size(), n);
  for (const auto& r : rows) EXPECT_FALSE(r.status.empty()) << r.id;  // every rule has a control
  const std::string list = formatRuleList(c);
  EXPECT_NE(list.find("imsbc.5.3.3.trim_30_35"), std::string::npos);
  EXPECT_NE(list.find("recalled (to verify)"), std::string::npos);
  const auto shown = showRule(c, "imsbc.5.3.3.trim_30_35");
  ASSERT_TRUE(shown);
  EXPECT_NE(shown->find("hold.surface_unevenness_m <= min(ship.breadth_m / 10, 1.5[m])"), std::string::npos);
  EXPECT_NE(shown->find("control:       5.3.3"), std::string::npos);
  EXPECT_NE(shown->find("to verify:"), std::string::npos);
  const auto tool = showRule(c, "bulkshift.roll_vs_repose");
  ASSERT_TRUE(tool);
  EXPECT_NE(tool->find("rationale:"), std::string::npos);
  EXPECT_FALSE(showRule(c, "no.such.rule"));
}
