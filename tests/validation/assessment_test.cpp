// The assessment's facts against hand calculations (docs/loading-condition.md, "Validation"):
// a box-shaped ship with an analytic GZ (wall-sided formula to deck-edge immersion / bilge
// emergence, the exact box formula beyond), the weather-criterion pieces, the Grain Code VHM of
// a rectangular hold against the closed form of a 15/25 deg surface shift, and every shipped
// example condition.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include <unistd.h>

#include <gtest/gtest.h>

#include "bulkshift/assess/assessment.hpp"
#include "bulkshift/assess/condition.hpp"
#include "bulkshift/assess/roll.hpp"
#include "bulkshift/rules/catalogue.hpp"
#include "bulkshift/rules/engine.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/core/vec.hpp"

namespace bulkshift::assess {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = core::kDegToRad;

// ---- the box ship: B 20 m, D 12 m, T 6 m, L 100 m, sea water, KG 7 m ---------------------
// KB = T/2 = 3, BM = B^2/(12 T) = 5.5556, GM = 1.5556 m. With T = D/2 the deck edge immerses
// and the bilge emerges at the same heel, atan(2 (D - T)/B) = atan(0.6) = 30.964 deg; beyond,
// the waterline passes through the box centre (0, 6) (symmetry keeps half the area under
// water) and the immersed section is the trapezoid (-10, 0), (6/tan, 0), (-6/tan, 12), (-10, 12).
constexpr double B = 20.0, D = 12.0, T = 6.0, L = 100.0, KG = 7.0, RHO = 1025.0;
constexpr double KB = T / 2, BM = B * B / (12 * T), GM = KB + BM - KG;

double handGz(double phi) {
  if (phi < 0.0) return -handGz(-phi);
  const double edge = std::atan(2 * (D - T) / B);
  if (phi <= edge) return std::sin(phi) * (GM + 0.5 * BM * std::tan(phi) * std::tan(phi));
  const double t = std::tan(phi);
  const double p[4][2] = {{-B / 2, 0}, {6.0 / t, 0}, {-6.0 / t, D}, {-B / 2, D}};
  double a2 = 0, cx = 0, cy = 0;
  for (int i = 0; i < 4; ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % 4];
    const double w = u[0] * v[1] - v[0] * u[1];
    a2 += w;
    cx += (u[0] + v[0]) * w;
    cy += (u[1] + v[1]) * w;
  }
  const double xb = cx / (3 * a2), yb = cy / (3 * a2);
  // GZ = (G - B) . e, e = the earth x axis in hull axes = (cos, -sin).
  return -KG * std::sin(phi) - xb * std::cos(phi) + yb * std::sin(phi);
}

/// Composite Simpson with 20000 intervals: exact to ~1e-12 on this smooth, piecewise curve.
double simpson(const std::function<double(double)>& f, double a, double b, int n = 20000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return s * h / 3.0;
}

nlohmann::json boxCondition() {
  return nlohmann::json::parse(R"({
    "schema": "bulkshift.condition/1", "name": "box",
    "ship": {
      "vessel": {"name": "box", "length_m": 100, "water_density_kg_per_m3": 1025,
                 "hull": {"kind": "box", "beam_m": 20, "depth_m": 12, "draft_m": 6},
                 "hull_mass_kg": 12300000, "hull_kg_m": 7, "hull_radius_of_gyration_m": 6},
      "block_coefficient": 1.0, "bilge_keel_area_m2": 0, "sharp_bilge": true,
      "windage_area_m2": 1500, "windage_lever_m": 10
    },
    "holds": []
  })");
}

TEST(AssessmentBox, IsCodeAreasAndGzAgainstTheHandCalculation) {
  const LoadingCondition c = parseCondition(boxCondition(), "box.json", "");
  const AssessmentResult r = computeFacts(c);
  const auto& d = r.details;
  EXPECT_NEAR(d.displacement, RHO * L * B * T, 1e-6);
  EXPECT_NEAR(d.draft, T, 1e-9);
  EXPECT_NEAR(d.gmFluid, GM, 1e-9);
  // Hand values (the closed forms above, integrated by Simpson): 0-30 also in closed form,
  // GM (1 - cos) + BM/2 (1/cos + cos - 2).
  const double c30 = std::cos(30 * kDeg);
  const double a30 = GM * (1 - c30) + 0.5 * BM * (1 / c30 + c30 - 2);
  EXPECT_NEAR(simpson(handGz, 0, 30 * kDeg), a30, 1e-10);
  const double a40 = simpson(handGz, 0, 40 * kDeg);
  const double a3040 = simpson(handGz, 30 * kDeg, 40 * kDeg);
  // Tolerance 0.5 % is the issue's; the computation (exact polygon clip, Gauss-Legendre on
  // 0.5-deg panels) agrees far better, so the test uses 1e-4 relative: a kink-sized error
  // in the panel that holds the deck-edge angle is ~1e-7 of the area.
  auto rel = [](double a, double b) { return std::fabs(a - b) / std::fabs(b); };
  EXPECT_LT(rel(d.isCode.area0to30, a30), 1e-4) << d.isCode.area0to30 << " vs " << a30;
  EXPECT_LT(rel(d.isCode.area0to40, a40), 1e-4) << d.isCode.area0to40 << " vs " << a40;
  EXPECT_LT(rel(d.isCode.area30to40, a3040), 1e-4) << d.isCode.area30to40 << " vs " << a3040;
  // Literal hand values (python/closed form, 6 digits) so a change of the formula shows here too.
  EXPECT_NEAR(a30, 0.265977, 1e-6);
  // GZ values at 10, 20, 30 (wall-sided), 40, 50 deg (trapezoid).
  for (double h : {10.0, 20.0, 30.0, 40.0, 50.0}) {
    double gz = 0;
    for (const auto& p : d.curve)
      if (std::fabs(p.first - h * kDeg) < 1e-9) gz = p.second;
    EXPECT_LT(rel(gz, handGz(h * kDeg)), 1e-6) << h;
  }
  // Largest GZ at 30 deg or more and the angle of the maximum: a scan of the hand curve.
  double best = -1, bestAt = 0;
  for (int i = 0; i <= 900000; ++i) {
    const double p = 90.0 * kDeg * i / 900000;
    if (handGz(p) > best) {
      best = handGz(p);
      bestAt = p;
    }
  }
  EXPECT_LT(rel(d.isCode.maxGz, best), 1e-6);
  EXPECT_NEAR(d.isCode.maxGzAngle, bestAt, 2e-4);  // the scan's step is 1e-4 deg; the maximum is flat
  EXPECT_LT(rel(d.isCode.maxGzFrom30, best), 1e-6);  // the maximum lies beyond 30 deg
  EXPECT_NEAR(d.deckEdgeImmersion, std::atan(0.6), 1e-8);
  EXPECT_FALSE(d.floodingAngle.has_value());
}

TEST(AssessmentBox, WeatherCriterionPiecesAgainstHandValues) {
  const LoadingCondition c = parseCondition(boxCondition(), "box.json", "");
  const AssessmentResult r = computeFacts(c);
  const auto& w = r.details.weather;
  ASSERT_TRUE(w.found);
  // lw1 = P A Z / (1000 g Delta_t) = 504 x 1500 x 10 / (1000 x 9.81 x 12300) = 0.0626538 m.
  const double lw1 = 504.0 * 1500.0 * 10.0 / (1000.0 * 9.81 * 12300.0);
  EXPECT_NEAR(lw1, 0.0626538, 1e-7);
  EXPECT_NEAR(w.lw1, lw1, 1e-12);
  EXPECT_NEAR(w.lw2, 1.5 * lw1, 1e-12);
  // phi0: Newton on the wall-sided formula (the intercept is at about 2.3 deg).
  auto newton = [](double arm) {
    double p = arm / GM;
    for (int i = 0; i < 50; ++i) {
      const double f = handGz(p) - arm, h = 1e-7;
      p -= f / ((handGz(p + h) - handGz(p - h)) / (2 * h));
    }
    return p;
  };
  const double phi0 = newton(lw1), phiLw2 = newton(1.5 * lw1);
  EXPECT_NEAR(w.phi0, phi0, 1e-9);
  EXPECT_NEAR(w.firstIntercept, phiLw2, 1e-9);
  EXPECT_NEAR(w.rollBack, phi0 - w.phi1, 1e-12);
  EXPECT_NEAR(w.phi2, 50 * kDeg, 1e-12);  // no flooding angle; lw2 meets GZ again beyond 50 deg
  ASSERT_TRUE(w.secondIntercept.has_value());
  EXPECT_GT(*w.secondIntercept, 50 * kDeg);
  const double a = simpson([&](double p) { return 1.5 * lw1 - handGz(p); }, phi0 - w.phi1, phiLw2);
  const double b = simpson([&](double p) { return handGz(p) - 1.5 * lw1; }, phiLw2, 50 * kDeg);
  // 1e-4 relative as above (a runs over negative heels: GZ(-phi) = -GZ(phi) for the box).
  EXPECT_LT(std::fabs(w.areaA - a) / a, 1e-4) << w.areaA << " vs " << a;
  EXPECT_LT(std::fabs(w.areaB - b) / b, 1e-4) << w.areaB << " vs " << b;
  // phi1 comes from rules::rollAngle() (its hand check is in tests/rules/formulas_test.cpp);
  // here B/d = 3.33, C_B = 1, k = 0.7 (sharp bilges): a sane value.
  EXPECT_GT(w.phi1, 5 * kDeg);
  EXPECT_LT(w.phi1, 30 * kDeg);
}

TEST(AssessmentGrain, RectangularHoldVhmAgainstTheClosedForm) {
  // Hold 10 m wide, 8 m high, 20 m long, filled 4 m: turning the level surface by theta about
  // its midpoint moves a wedge of (1/2)(b/2)(b/2 tan) from one side to the other, its centroid
  // 2/3 b apart: VHM = l b^3 tan(theta) / 12 (valid while (b/2) tan(theta) <= fill and room
  // above: 5 tan 25 = 2.33 m < 4 m).
  const std::vector<core::Vec2> hold{{-5, 1}, {5, 1}, {5, 9}, {-5, 9}};
  for (double deg : {15.0, 25.0}) {
    const auto v = surfaceShiftVhm(hold, 20.0, 5.0, deg * kDeg);
    const double closed = 20.0 * 1000.0 * std::tan(deg * kDeg) / 12.0;
    // Bisection to 1e-13 of the section's extent: 1e-9 relative is generous.
    EXPECT_NEAR(v.vhm, closed, 1e-9 * closed) << deg;
    EXPECT_GT(v.shiftX, 0.0);  // the cargo goes to -x, the side a positive heel immerses
  }
  EXPECT_NEAR(surfaceShiftVhm(hold, 20.0, 5.0, 25 * kDeg).vhm, 777.18, 0.01);
  // Level fill height for an area, and the fill resolution by mass.
  EXPECT_NEAR(fillHeightForArea(hold, 40.0), 5.0, 1e-10);
  HoldLoading h;
  h.section = hold;
  h.length = 20.0;
  h.fillKind = FillKind::Mass;
  h.fillValue = 800.0 * 1000.0;  // 800 t at 1 t/m3 = 800 m3 = 40 m2 x 20 m
  h.cargo.bulkDensity = 1000.0;
  const HoldFill f = resolveFill(h, "x.json", "/holds/0/fill");
  EXPECT_NEAR(f.height, 5.0, 1e-10);
  EXPECT_NEAR(f.centroid.y(), 3.0, 1e-10);
  EXPECT_NEAR(f.surfaceBreadth, 10.0, 1e-10);
  h.fillValue = 2000.0 * 1000.0;  // more than the 1600 m3 the hold takes
  try {
    (void)resolveFill(h, "x.json", "/holds/0/fill");
    FAIL() << "overfull hold accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.json: /holds/0/fill/mass_t: expected at most the hold's volume 1600 m3"),
              std::string::npos)
        << e.what();
  }
}

TEST(AssessmentGrain, GrainHeelOnTheBoxAgainstTheWallSidedIntercept) {
  // A partly filled grain hold gives lambda0 = VHM / (SF Delta); the heel is the first
  // intersection of the line lambda0 - 0.2 lambda0 phi/40deg with the hand GZ.
  StabilityCurve c;
  c.gz = handGz;
  c.maxHeel = 90 * kDeg;
  const double l0 = 0.2;
  const GrainHeel g = grainHeel(c, l0, 0.8 * l0);
  ASSERT_TRUE(g.found);
  EXPECT_NEAR(handGz(g.heel), l0 - 0.2 * l0 * g.heel / (40 * kDeg), 1e-10);
  EXPECT_NEAR(g.areaTo, 40 * kDeg, 1e-12);  // GZ - arm still grows at 40 deg
  const double res = simpson([&](double p) { return handGz(p) - (l0 - 0.2 * l0 * p / (40 * kDeg)); }, g.heel, 40 * kDeg);
  EXPECT_LT(std::fabs(g.residualArea - res) / res, 1e-4);
}

// A filled-trimmed grain hold full to the deck: the 15 deg shift of a full section moves
// nothing, and what the Grain Code shifts there is the voids under the deck and hatch, which
// are not modelled. Its grain facts are then missing (MANUAL), as for a filled untrimmed hold,
// not a VHM of 0 that passes A 7. Filled short of the deck, the geometric VHM stands.
TEST(AssessmentGrain, AFilledTrimmedHoldFullToTheDeckNeedsTheGrainTables) {
  auto withHold = [](double fillHeight) {
    nlohmann::json j = boxCondition();
    j["holds"] = nlohmann::json::parse(R"([{"name": "h", "section_m": [[-5,1],[5,1],[5,9],[-5,9]], "length_m": 10,
        "compartment": "filled_trimmed", "cargo": {"bcsn": "WHEAT", "group": "C", "grain": true, "cohesive": false,
        "bulk_density_t_per_m3": 0.78, "angle_of_repose_deg": 25, "aor_method": "tilting_box"}}])");
    j["holds"][0]["fill"] = {{"height_m", fillHeight}};
    return computeFacts(parseCondition(j, "c.json", ""));
  };
  const AssessmentResult full = withHold(9.0);  // the level surface in hull axes: the deck
  EXPECT_EQ(full.facts.ship.count("grain.lambda0_m"), 0u);
  bool noted = false;
  for (const auto& n : full.details.notes) noted = noted || n.find("h: filled trimmed to the deck: give grain_table_vhm_m4") == 0;
  EXPECT_TRUE(noted);
  const AssessmentResult part = withHold(8.0);
  ASSERT_EQ(part.facts.ship.count("grain.lambda0_m"), 1u);
  EXPECT_GT(std::get<double>(part.facts.ship.at("grain.lambda0_m").value), 0.0);
}

// Declared angles reach the rules as they were written. Read in degrees and kept in rad, 30
// deg came back as 29.999999999999996 and 12 deg as 12.000000000000002, one unit in the last
// place from a rule's exact limit; the shipboard conversion rule (alpha_t <= alpha_s + 3 deg)
// compares two such round trips. Every tilting-box value on the 30 and 35 deg limits falls in
// the category the code gives it (30: grain provisions, 5.3.2; 35: 5.3.3), and no shipboard
// value from 20 to 45 deg by 0.1 fails its own conversion.
TEST(AssessmentCargo, DeclaredAnglesMeetTheRulesLimitsExactly) {
  const rules::Catalogue cat = rules::Catalogue::load(rules::Catalogue::defaultRoot());
  auto verdicts = [&](double aorDeg, const char* method) {
    nlohmann::json j = boxCondition();
    j["holds"] = nlohmann::json::parse(R"([{"name": "h", "section_m": [[-5,1],[5,1],[5,9],[-5,9]], "length_m": 10,
        "fill": {"height_m": 5}, "surface_unevenness_m": 0.5, "cargo": {"bcsn": "X", "group": "C", "cohesive": false,
        "bulk_density_t_per_m3": 0.8}}])");
    j["holds"][0]["cargo"]["angle_of_repose_deg"] = aorDeg;
    j["holds"][0]["cargo"]["aor_method"] = method;
    const AssessmentResult a = computeFacts(parseCondition(j, "c.json", ""));
    std::map<std::string, rules::Verdict> v;
    for (const auto& f : rules::evaluate(cat, a.facts)) v[f.ruleId] = f.verdict;
    return v;
  };
  const auto na = rules::Verdict::NotApplicable;
  for (double a : {29.9, 30.0, 30.1, 34.9, 35.0, 35.1}) {
    SCOPED_TRACE(a);
    const auto v = verdicts(a, "tilting_box");
    EXPECT_EQ(v.at("imsbc.5.3.2.grain_provisions") != na, a <= 30.0);
    EXPECT_EQ(v.at("imsbc.5.3.3.trim_30_35") != na, a > 30.0 && a <= 35.0);
    EXPECT_EQ(v.at("imsbc.5.3.4.trim_over_35") != na, a > 35.0);
  }
  for (int k = 200; k <= 450; ++k) {
    const double a = k / 10.0;
    EXPECT_EQ(verdicts(a, "shipboard").at("imsbc.app2.2.2.shipboard_conversion"), rules::Verdict::Pass) << a;
  }
}

// The weather criterion's tables come from the catalogue the assessment is given, the one
// whose rules it evaluates and whose hashes the report prints (before 2026-12-24 always from
// the default one). A copy with every X1 halved halves phi1 = 109 k X1 X2 sqrt(r s).
TEST(AssessmentBox, WeatherTablesComeFromTheGivenCatalogue) {
  const fs::path copy = fs::temp_directory_path() / ("bulkshift_catalogue_" + std::to_string(::getpid()));
  fs::remove_all(copy);
  fs::copy(rules::Catalogue::defaultRoot(), copy, fs::copy_options::recursive);
  const fs::path tf = copy / "is-code" / "2008" / "tables" / "weather_criterion.json";
  nlohmann::json t = nlohmann::json::parse(std::ifstream(tf));
  int halved = 0;
  for (auto& tab : t["tables"])
    if (tab["name"] == "X1")
      for (auto& pt : tab["points"]) {
        pt[1] = pt[1].get<double>() * 0.5;
        ++halved;
      }
  ASSERT_GT(halved, 5);
  std::ofstream(tf) << t.dump(1);
  const LoadingCondition c = parseCondition(boxCondition(), "box.json", "");
  const AssessmentResult def = computeFacts(c);
  const AssessmentResult half = computeFacts(c, copy.string());
  fs::remove_all(copy);
  ASSERT_GT(def.details.phi1, 0.0);
  EXPECT_NEAR(half.details.phi1, 0.5 * def.details.phi1, 1e-12 * def.details.phi1);
}

TEST(AssessmentExamples, EveryShippedConditionAssesses) {
  const char* src = std::getenv("BULKSHIFT_SOURCE_DIR");
  ASSERT_NE(src, nullptr);
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(src) / "examples" / "conditions")) {
    if (e.path().extension() != ".json") continue;
    ++n;
    SCOPED_TRACE(e.path().string());
    AssessmentRequest req;
    req.condition = loadCondition(e.path().string());
    NullProgress p;
    CancelToken cancel;
    const AssessmentResult r = runAssessment(req, p, cancel);
    EXPECT_GT(r.report.findings.size(), 20u);
    EXPECT_GT(r.details.gmFluid, 0.0);
    for (const auto& f : r.report.findings) EXPECT_FALSE(f.ruleId.empty());
  }
  EXPECT_GE(n, 3);
}

TEST(AssessmentCondition, EveryProblemAtOnceWithItsPointer) {
  nlohmann::json j = boxCondition();
  j["ship"]["block_coefficient"] = 1.5;
  j["ship"]["windage_area_m2"] = "big";
  j["holds"] = nlohmann::json::parse(R"([{"name": "h", "section_m": [[-5,1],[5,1],[5,9],[-5,9]], "length_m": 10,
      "fill": {"height_m": 4, "mass_t": 3}, "cargo": {"bcsn": "X", "group": "D", "cohesive": false,
      "bulk_density_t_per_m3": 0.8, "angle_of_repose_deg": 30}}])");
  try {
    (void)parseCondition(j, "c.json", "");
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("c.json: /ship/block_coefficient: expected a number in (0, 1], got 1.5"), std::string::npos) << m;
    EXPECT_NE(m.find("c.json: /ship/windage_area_m2: expected"), std::string::npos) << m;
    EXPECT_NE(m.find("c.json: /holds/0/fill: expected exactly one of mass_t, volume_m3, height_m"), std::string::npos) << m;
    EXPECT_NE(m.find("c.json: /holds/0/cargo/group: expected \"A\", \"B\", \"C\" or \"A and B\", got \"D\""), std::string::npos) << m;
    EXPECT_NE(m.find("c.json: /holds/0/cargo/aor_method: expected the method"), std::string::npos) << m;
  }
  // An inline vessel's own errors point into /ship/vessel.
  j = boxCondition();
  j["ship"]["vessel"]["hull"]["beam_m"] = -1;
  try {
    (void)parseCondition(j, "c.json", "");
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c.json: /ship/vessel/hull/beam_m"), std::string::npos) << e.what();
  }
}

// ---- the coupled roll's facts (setRollFacts) ------------------------------------------------
// A shift that leaves no equilibrium below the limiting angle (residualStability: found false,
// the heel at the limit, M1 = -1) is a capsize in the shift: the M1 and shift-heel rules must
// FAIL. Before 2026-12-24 neither fact was set, so both rules read MANUAL and the verdict was
// "incomplete" for a ship the simulation had capsized. A value that is not finite is left out
// with a warning (no NaN reaches the sheet, whose validate() would refuse it).
TEST(AssessmentRoll, NoEquilibriumAfterTheShiftFailsAndNonFiniteFactsAreLeftOut) {
  AssessmentResult a = computeFacts(parseCondition(boxCondition(), "box.json", ""));
  RollResult rol;
  rol.response.valid = true;
  rol.response.meanAmplitude = 10.0 * kDeg;
  rol.series.minEnergyMargin = 0.3;
  rol.residual.found = false;
  rol.residual.heel = -35.0 * kDeg;
  rol.residual.margin = -1.0;
  std::vector<std::string> warnings;
  setRollFacts(rol, "coupled roll test.json", a.facts, warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("no equilibrium below the limiting angle (35.00 deg)"), std::string::npos) << warnings[0];
  EXPECT_NEAR(std::get<double>(a.facts.ship.at("roll.shift_heel_deg").value), 35.0, 1e-12);
  EXPECT_EQ(std::get<double>(a.facts.ship.at("capsize.m1_margin").value), -1.0);
  const rules::Catalogue cat = rules::Catalogue::load(rules::Catalogue::defaultRoot());
  auto verdictOf = [&](const char* id) {
    for (const auto& f : rules::evaluate(cat, a.facts))
      if (f.ruleId == id) return f.verdict;
    ADD_FAILURE() << id << " not evaluated";
    return rules::Verdict::NotApplicable;
  };
  EXPECT_EQ(verdictOf("bulkshift.m1_residual"), rules::Verdict::Fail);
  EXPECT_EQ(verdictOf("bulkshift.shift_heel"), rules::Verdict::Fail);

  AssessmentResult b = computeFacts(parseCondition(boxCondition(), "box.json", ""));
  rol.residual.found = true;
  rol.residual.heel = 2.0 * kDeg;
  rol.residual.margin = std::nan("");
  warnings.clear();
  setRollFacts(rol, "coupled roll test.json", b.facts, warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("no finite residual-stability margin M1"), std::string::npos) << warnings[0];
  EXPECT_EQ(b.facts.ship.count("capsize.m1_margin"), 0u);
  EXPECT_NEAR(std::get<double>(b.facts.ship.at("roll.shift_heel_deg").value), 2.0, 1e-12);
}

// ---- hydrostatic tables ----------------------------------------------------------------------
// The box ship as booklet tables (its displacement, KG, KM and draught; GZ read off handGz).
nlohmann::json tablesCondition(double lastHeelDeg) {
  nlohmann::json j = boxCondition();
  nlohmann::json gz = nlohmann::json::array();
  for (double h = 0.0; h <= lastHeelDeg + 1e-9; h += 5.0) gz.push_back({h, handGz(h * kDeg)});
  j["ship"].erase("vessel");
  j["ship"]["tables"] = {{"displacement_t", 12300.0}, {"kg_m", KG}, {"km_m", KB + BM}, {"draft_m", T},
                         {"deck_edge_immersion_deg", 30.96}, {"gz_m", gz}};
  j["ship"]["length_m"] = L;
  j["ship"]["breadth_m"] = B;
  j["ship"]["depth_m"] = D;
  return j;
}

// A GZ table that stops short of the angles the checks reach (the IS Code areas to 40 deg, the
// weather criterion's phi2 to 50 deg) is refused: the curve used to be held flat past its last
// point, so a table to 20 deg passed the 30-40 deg area on made-up values. With a flooding
// angle below 50 deg the table need only reach it.
TEST(AssessmentTables, ACurveShortOfTheCriteriaAnglesIsRefused) {
  auto error = [](const nlohmann::json& j) {
    try {
      (void)parseCondition(j, "c.json", "");
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string m = error(tablesCondition(20.0));
  EXPECT_NE(m.find("c.json: /ship/tables/gz_m/4/0: expected a curve up to at least 50 deg"), std::string::npos) << m;
  EXPECT_NE(m.find("the last point's heel, got 20.0"), std::string::npos) << m;
  EXPECT_EQ(error(tablesCondition(50.0)), "accepted");
  nlohmann::json flooded = tablesCondition(35.0);
  flooded["ship"]["flooding_angle_deg"] = 35.0;
  EXPECT_EQ(error(flooded), "accepted");
  flooded["ship"]["flooding_angle_deg"] = 36.0;
  EXPECT_NE(error(flooded).find("expected a curve up to at least 36 deg"), std::string::npos) << error(flooded);
  // Accepted, the table gives the vessel's IS Code areas to the table's resolution (5 deg
  // chords of a convex-then-concave curve: within 1 %).
  const AssessmentResult r = computeFacts(parseCondition(tablesCondition(60.0), "c.json", ""));
  const AssessmentResult v = computeFacts(parseCondition(boxCondition(), "box.json", ""));
  EXPECT_NEAR(r.details.isCode.area0to40, v.details.isCode.area0to40, 0.01 * v.details.isCode.area0to40);
}

// Mirrored facts agree to round-off (1e-9 relative), except where a fact is the argument of a
// maximum: golden-section search for the angle of max GZ compares GZ values that differ by
// GZ''/2 w^2 at a bracket width w, so round-off of 1e-16 GZ decides the comparisons once w is
// about 1e-8 rad (the sqrt of the round-off). That angle is held to 2e-6 deg (3.5e-8 rad).
double mirrorTolerance(const std::string& name, double value) {
  if (name == "gz.angle_of_max_gz_deg") return 2e-6;
  return 1e-9 * std::max(1.0, std::fabs(value));
}

// The criteria are taken on the side the ship lists to. With G a distance t off the centreplane
// the box's GZ toward the list is handGz(phi) - t cos(phi) (the lever of G shortened by its
// offset), and away from it handGz(phi) + t cos(phi). The assessment used to take the positive
// heel (-x immersing) whatever the list, so G to +x read the better side: its 0-30 deg area
// came out 2 t sin 30 deg = 0.05 m rad too large at t = 0.05 m (a fifth of the area).
// Now both lists give the list-side values (the hand integral within 1e-4 relative, as in the
// IS Code test above) and the same facts as each other to round-off (mirrorTolerance: the mirrored
// box clips the same polygon with its vertices in another order).
TEST(AssessmentBox, TheCriteriaAreTakenOnTheSideTheShipListsTo) {
  auto withTcg = [](double t) {
    nlohmann::json j = boxCondition();
    j["ship"]["vessel"]["hull_tcg_m"] = t;
    return computeFacts(parseCondition(j, "box.json", ""));
  };
  constexpr double t = 0.05;
  const AssessmentResult plus = withTcg(t), minus = withTcg(-t), centred = withTcg(0.0);
  auto listGz = [](double p) { return handGz(p) - t * std::cos(p); };
  const double a30 = simpson(listGz, 0, 30 * kDeg), a40 = simpson(listGz, 0, 40 * kDeg);
  auto rel = [](double a, double b) { return std::fabs(a - b) / std::fabs(b); };
  for (const AssessmentResult* r : {&plus, &minus}) {
    EXPECT_LT(rel(r->details.isCode.area0to30, a30), 1e-4) << r->details.isCode.area0to30 << " vs " << a30;
    EXPECT_LT(rel(r->details.isCode.area0to40, a40), 1e-4) << r->details.isCode.area0to40 << " vs " << a40;
  }
  EXPECT_LT(plus.details.isCode.area0to30, centred.details.isCode.area0to30 - 0.9 * t * std::sin(30 * kDeg));
  ASSERT_TRUE(plus.details.weather.found);
  ASSERT_TRUE(minus.details.weather.found);
  for (const auto& [name, v] : minus.facts.ship) {
    if (!std::holds_alternative<double>(v.value)) continue;
    ASSERT_EQ(plus.facts.ship.count(name), 1u) << name;
    const double a = std::get<double>(plus.facts.ship.at(name).value), b = std::get<double>(v.value);
    EXPECT_NEAR(a, b, mirrorTolerance(name, b)) << name;
  }
  bool noted = false;
  for (const auto& n : plus.details.notes) noted = noted || n.find("G lies 0.0500 m to +x: the criteria are taken for a heel to +x") == 0;
  EXPECT_TRUE(noted);
}

// A condition and its mirror image are the same ship: every fact (IS Code, weather, grain,
// flooding angle, hold facts) comes out the same to round-off (mirrorTolerance). Here nothing is symmetric:
// a trapezoidal grain hold off to +x, a vent at +x above the deck (the flooding angle), the
// hull's G off the centreplane and a mass item to -x. Before the criteria followed the list, the
// condition with G to +x was read on its better side (and its vent, grain shift and GZ with it).
TEST(AssessmentCondition, AConditionAndItsMirrorImageGiveTheSameFacts) {
  auto mirrorX = [](nlohmann::json pts) {
    nlohmann::json m = nlohmann::json::array();
    for (auto it = pts.rbegin(); it != pts.rend(); ++it) m.push_back({-(*it)[0].get<double>(), (*it)[1]});
    return m;
  };
  nlohmann::json j = boxCondition();
  j["ship"]["vessel"]["hull_tcg_m"] = 0.08;
  j["ship"]["vessel"]["downflooding_points"] = nlohmann::json::parse(R"([{"name": "vent", "point_m": [8, 14]}])");
  j["holds"] = nlohmann::json::parse(R"([{"name": "h", "section_m": [[1,1],[9,1],[9,9],[3,9]], "length_m": 30,
      "compartment": "partly_filled", "fill": {"height_m": 5}, "cargo": {"bcsn": "WHEAT", "group": "C", "grain": true,
      "cohesive": false, "bulk_density_t_per_m3": 0.78, "angle_of_repose_deg": 25, "aor_method": "tilting_box"}}])");
  j["loading"] = nlohmann::json::parse(R"({"include_hull_mass": true, "masses": [{"name": "ballast", "mass_t": 300,
      "kg_m": 2, "tcg_m": -1}]})");
  nlohmann::json m = j;
  m["ship"]["vessel"]["hull_tcg_m"] = -0.08;
  m["ship"]["vessel"]["downflooding_points"][0]["point_m"] = {-8, 14};
  m["holds"][0]["section_m"] = mirrorX(j["holds"][0]["section_m"]);
  m["loading"]["masses"][0]["tcg_m"] = 1;
  const AssessmentResult a = computeFacts(parseCondition(j, "c.json", ""));
  const AssessmentResult b = computeFacts(parseCondition(m, "m.json", ""));
  // The condition lists to +x (the hold and the hull's G outweigh the ballast): check it does.
  bool plusX = false;
  for (const auto& n : a.details.notes) plusX = plusX || n.find("m to +x: the criteria are taken for a heel to +x") != std::string::npos;
  ASSERT_TRUE(plusX);
  for (const char* name : {"ship.flooding_angle_deg", "grain.lambda0_m", "grain.heel_deg", "weather.area_a_m_rad"})
    ASSERT_EQ(a.facts.ship.count(name), 1u) << name;
  auto same = [](const std::map<std::string, rules::FactValue>& x, const std::map<std::string, rules::FactValue>& y) {
    EXPECT_EQ(x.size(), y.size());
    for (const auto& [name, v] : x) {
      ASSERT_EQ(y.count(name), 1u) << name;
      if (!std::holds_alternative<double>(v.value)) continue;
      const double p = std::get<double>(v.value), q = std::get<double>(y.at(name).value);
      EXPECT_NEAR(p, q, mirrorTolerance(name, q)) << name;
    }
  };
  same(a.facts.ship, b.facts.ship);
  ASSERT_EQ(a.facts.holds.size(), b.facts.holds.size());
  for (std::size_t i = 0; i < a.facts.holds.size(); ++i) same(a.facts.holds[i].facts, b.facts.holds[i].facts);
}

}  // namespace
}  // namespace bulkshift::assess
