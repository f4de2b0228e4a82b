// The tilting test's pure parts (assess/tilt.hpp): the detection criteria on synthetic
// curves, the statistics over seeds, the result's JSON keys, tilt-case parsing.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/assess/tilt_session.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/core/vec.hpp"

using namespace bulkshift;
using assess::TiltSample;
using core::kDegToRad;

namespace {

assess::TiltScales scales() {
  assess::TiltScales s;
  s.dMean = 0.003;
  s.bedHeight = 0.03;   // one surface layer = 10 % of the bed
  s.bedLength = 0.09;
  return s;
}

/// A synthetic curve sampled every 0.5 deg up to 50 deg: still, then surface flow from
/// `heap` deg on (moved fraction `flow` per window, CoM drifting downhill), then a bulk
/// slide at `slide` deg (40 % moved, CoM jump of 0.01 L), `noise` added to the moved fraction.
std::vector<TiltSample> curve(double heap, double slide, double flow = 0.15, double noiseAt = -1.0) {
  std::vector<TiltSample> c;
  double com = 0.0;
  for (int k = 0; k <= 100; ++k) {
    TiltSample t;
    t.angle = 0.5 * k * kDegToRad;
    const double deg = 0.5 * k;
    if (deg >= heap && deg < slide) {
      t.movedFraction = flow;
      com -= 2e-4;
    }
    if (std::fabs(deg - slide) < 1e-9) {
      t.movedFraction = 0.4;
      com -= 0.01 * 0.09;
    }
    if (std::fabs(deg - noiseAt) < 1e-9) t.movedFraction = 0.12;  // one noisy window, no CoM motion
    t.comAlong = com;
    t.surfaceAngle = deg > slide ? (slide - 8.0) * kDegToRad : t.angle;
    c.push_back(t);
  }
  return c;
}

}  // namespace

TEST(TiltCriteria, FindsHeapAndReposeOnASyntheticCurve) {
  const assess::TiltCriteria c;
  const auto a = assess::detectAngles(curve(25.0, 42.0), c, scales());
  ASSERT_TRUE(a.heapFormation.found);
  ASSERT_TRUE(a.repose.found);
  EXPECT_NEAR(a.heapFormation.angle / kDegToRad, 25.0, 1e-9);
  EXPECT_NEAR(a.repose.angle / kDegToRad, 42.0, 1e-9);
  ASSERT_TRUE(a.surfaceAfterFailure.found);
  EXPECT_NEAR(a.surfaceAfterFailure.angle / kDegToRad, 34.0, 1e-9);  // 2 deg past: slide - 8
  EXPECT_NE(a.heapFormation.criterion.find("heap_formation"), std::string::npos);
  EXPECT_NE(a.repose.criterion.find("bulk_slide"), std::string::npos);
  EXPECT_NE(a.surfaceAfterFailure.criterion.find("surface_fit_after_failure"), std::string::npos);
}

TEST(TiltCriteria, OneNoisyWindowIsNotHeapFormation) {
  const assess::TiltCriteria c;
  const auto a = assess::detectAngles(curve(25.0, 42.0, 0.15, 10.0), c, scales());
  ASSERT_TRUE(a.heapFormation.found);
  EXPECT_NEAR(a.heapFormation.angle / kDegToRad, 25.0, 1e-9);  // not 10: not sustained, no CoM motion
}

TEST(TiltCriteria, ThresholdsAreRelativeToTheBed) {
  // The same curve on a bed twice as deep: one surface layer is half the fraction, so a
  // flow of 0.07 is surface flow there but not in the shallower bed.
  const assess::TiltCriteria c;
  auto s = scales();
  auto shallow = assess::detectAngles(curve(25.0, 42.0, 0.07), c, s);
  EXPECT_NEAR(shallow.heapFormation.angle / kDegToRad, 42.0, 1e-9);  // only the slide
  s.bedHeight *= 2.0;
  auto deep = assess::detectAngles(curve(25.0, 42.0, 0.07), c, s);
  EXPECT_NEAR(deep.heapFormation.angle / kDegToRad, 25.0, 1e-9);
  // Scaling every length (d, H, L and the displacements) changes nothing.
  auto big = curve(25.0, 42.0);
  for (auto& t : big) t.comAlong *= 10.0;
  s = scales();
  s.dMean *= 10;
  s.bedHeight *= 10;
  s.bedLength *= 10;
  const auto a = assess::detectAngles(big, c, s);
  EXPECT_NEAR(a.heapFormation.angle / kDegToRad, 25.0, 1e-9);
  EXPECT_NEAR(a.repose.angle / kDegToRad, 42.0, 1e-9);
}

TEST(TiltCriteria, SlideWithoutPriorFlowIsAlsoTheHeapAngle) {
  const assess::TiltCriteria c;
  const auto a = assess::detectAngles(curve(100.0, 30.0), c, scales());
  ASSERT_TRUE(a.repose.found);
  EXPECT_NEAR(a.repose.angle / kDegToRad, 30.0, 1e-9);
  EXPECT_NEAR(a.heapFormation.angle / kDegToRad, 30.0, 1e-9);
}

TEST(TiltCriteria, NothingFoundOnAStillCurveAndOnlineWaitsForTheSustainRange) {
  const assess::TiltCriteria c;
  auto still = curve(100.0, 100.0);
  const auto a = assess::detectAngles(still, c, scales());
  EXPECT_FALSE(a.heapFormation.found);
  EXPECT_FALSE(a.repose.found);
  EXPECT_FALSE(a.surfaceAfterFailure.found);
  // Online (incomplete) curve ending just after the onset: not yet decidable.
  auto partial = curve(25.0, 42.0);
  partial.resize(52);  // up to 25.5 deg; sustain needs up to 26
  EXPECT_FALSE(assess::detectAngles(partial, c, scales(), false).heapFormation.found);
  EXPECT_TRUE(assess::detectAngles(partial, c, scales(), true).heapFormation.found);
}

// The continuous window's implied speed: moveDisplacement d / (sampleAngle / rate), in
// sqrt(g d). Exact arithmetic, so the tolerances are rounding only.
TEST(TiltCriteria, WarnsWhenTheContinuousWindowIsTooShortForTheMovedTest) {
  assess::TiltCriteria c;  // moved: 0.5 d in a window; in motion: 0.05 sqrt(g d)
  c.movedSpeed = 0.0;      // the speed floor off: the moved test is a distance only
  const double g = 9.81;
  assess::TiltProtocol p;
  p.kind = assess::TiltProtocolKind::Continuous;
  // IMSBC 0.3 deg/s, 0.25 deg windows (0.833 s), 3 mm: 0.5 sqrt(d/g) / 0.833 s = 0.0105 sqrt(g d).
  p.rate = 0.3 * kDegToRad;
  p.sampleAngle = 0.25 * kDegToRad;
  EXPECT_FALSE(assess::windowSpeedWarning(p, c, 0.003, g).has_value());
  // The seed's hold probe: 30 deg/s, 0.5 deg windows (1/60 s), 5 mm:
  // 0.5 sqrt(0.005 / 9.81) x 60 = 0.677 sqrt(g d), above 0.05; the shortest window that
  // avoids it is (0.5 / 0.05) sqrt(d/g) x 30 deg/s = 6.77 deg, the fastest rate for 0.5 deg
  // windows 0.5 deg / (10 sqrt(d/g) = 0.2258 s) = 2.21 deg/s.
  p.rate = 30.0 * kDegToRad;
  p.sampleAngle = 0.5 * kDegToRad;
  const auto w = assess::windowSpeedWarning(p, c, 0.005, g);
  ASSERT_TRUE(w.has_value());
  EXPECT_NE(w->find("/tilt/sample_deg"), std::string::npos) << *w;
  EXPECT_NE(w->find("0.677 sqrt(g d_mean)"), std::string::npos) << *w;
  EXPECT_NE(w->find("at least 6.77 deg"), std::string::npos) << *w;
  EXPECT_NE(w->find("at most 2.21 deg/s"), std::string::npos) << *w;
  // The boundary: the window of exactly that length is not warned about; 1 % shorter is.
  p.sampleAngle = 10.0 * std::sqrt(0.005 / g) * p.rate * (1.0 + 1e-9);
  EXPECT_FALSE(assess::windowSpeedWarning(p, c, 0.005, g).has_value());
  p.sampleAngle *= 0.99;
  EXPECT_TRUE(assess::windowSpeedWarning(p, c, 0.005, g).has_value());
  // The default speed floor: moved above min(0.5 d, 0.05 sqrt(g d) x 1/60 s) = 0.05 sqrt(g d) x
  // 1/60 s here, which is the in-motion speed: nothing to warn about.
  p.sampleAngle = 0.5 * kDegToRad;
  const assess::TiltCriteria f;
  ASSERT_EQ(f.movedSpeed, 0.05);
  EXPECT_NEAR(assess::movedThreshold(p, f, 0.005, g), 0.05 * std::sqrt(g * 0.005) / 60.0, 1e-15);
  EXPECT_FALSE(assess::windowSpeedWarning(p, f, 0.005, g).has_value());
  // ... and at the IMSBC rate the distance governs (0.05 sqrt(g d) x 0.833 s = 2.4 d > 0.5 d).
  assess::TiltProtocol slow = p;
  slow.rate = 0.3 * kDegToRad;
  slow.sampleAngle = 0.25 * kDegToRad;
  EXPECT_DOUBLE_EQ(assess::movedThreshold(slow, f, 0.003, g), 0.5 * 0.003);
  // Step-and-relax: the window includes the hold, never warned, and the floor is not used.
  p.kind = assess::TiltProtocolKind::StepRelax;
  EXPECT_FALSE(assess::windowSpeedWarning(p, c, 0.005, g).has_value());
  EXPECT_DOUBLE_EQ(assess::movedThreshold(p, f, 0.005, g), 0.5 * 0.005);
}

// The bulk-slide test with the speed floor, at a fast rate: a window shorter than
// bulkComSpan = 0.5 d / (0.05 sqrt(g d)) = 10 sqrt(d/g) (0.175 s at 3 mm) is judged with the
// windows after it up to that span from its start (0.02 s windows: the window k and the 8
// after it, 0.18 s): all must pass the 20 % bulk fraction and the CoM must move 0.002 L over
// them; the angle is the first window's. Synthetic curve: bulk motion from 20 deg (k = 40),
// 0.000225 L of CoM shift per window (9 windows: 0.002025 L >= 0.002 L, one window: not
// enough), and a one-window transient at 10 deg (k = 20: 30 % moved, 0.003 L in 0.2 s after
// it spread over windows that do not pass the fraction) that must not count.
TEST(TiltCriteria, BulkSlideAtAFastRateMustLastTheFloorTime) {
  const auto sc = scales();  // d 3 mm, L 0.09 m
  assess::TiltCriteria c;
  EXPECT_NEAR(assess::bulkComSpan(c, sc), 10.0 * std::sqrt(0.003 / 9.81), 1e-12);
  std::vector<TiltSample> cv;
  double com = 0.0;
  for (int k = 0; k <= 60; ++k) {  // 0.5 deg windows at 25 deg/s: 0.02 s each
    TiltSample t;
    t.angle = 0.5 * k * kDegToRad;
    t.time = 0.02 * k;
    if (k == 20) t.movedFraction = 0.3;
    if (k >= 20 && k < 30) com -= 0.0003 * sc.bedLength;  // creep after the transient
    if (k >= 40) {
      t.movedFraction = 0.3;
      com -= 0.000225 * sc.bedLength;
    }
    t.comAlong = com;
    t.surfaceAngle = t.angle;
    cv.push_back(t);
  }
  const auto a = assess::detectAngles(cv, c, sc);
  ASSERT_TRUE(a.repose.found);
  EXPECT_NEAR(a.repose.angle / kDegToRad, 20.0, 1e-9);
  // While the run goes on, a candidate whose span is not complete is not reported yet; a
  // curve that ended inside the span is judged on what it has (5 windows: 0.001125 L, short).
  const std::vector<TiltSample> part(cv.begin(), cv.begin() + 45);
  EXPECT_FALSE(assess::detectAngles(part, c, sc, false).repose.found);
  EXPECT_FALSE(assess::detectAngles(part, c, sc, true).repose.found);
  const std::vector<TiltSample> upToSpan(cv.begin(), cv.begin() + 49);
  EXPECT_TRUE(assess::detectAngles(upToSpan, c, sc, false).repose.found);
  // The floor off: one window's shift must reach 0.002 L, which none does here.
  c.movedSpeed = 0.0;
  EXPECT_FALSE(assess::detectAngles(cv, c, sc).repose.found);
  // A curve without times (all 0) keeps the one-window rule.
  for (auto& t : cv) t.time = 0.0;
  EXPECT_FALSE(assess::detectAngles(cv, assess::TiltCriteria{}, sc).repose.found);
}

TEST(TiltStats, StudentTQuantiles) {
  EXPECT_NEAR(assess::studentT(0.95, 1), 12.706, 1e-3);
  EXPECT_NEAR(assess::studentT(0.95, 2), 4.303, 1e-3);
  EXPECT_NEAR(assess::studentT(0.95, 4), 2.776, 1e-3);
  EXPECT_NEAR(assess::studentT(0.95, 30), 2.042, 1e-3);
  EXPECT_NEAR(assess::studentT(0.95, 100000), 1.960, 1e-3);
}

TEST(TiltStats, MeanStdInterval) {
  const double d = kDegToRad;
  const auto s = assess::angleStats({40 * d, 42 * d, 44 * d}, "c");
  EXPECT_EQ(s.count, 3);
  EXPECT_NEAR(s.mean / d, 42.0, 1e-12);
  EXPECT_NEAR(s.stdev / d, 2.0, 1e-12);
  EXPECT_NEAR(s.ci95Half / d, 4.303 * 2.0 / std::sqrt(3.0), 1e-3);
  EXPECT_NEAR(s.ci95Low / d, 42.0 - s.ci95Half / d, 1e-12);
  const auto j = s.toJson();
  for (const char* k : {"mean", "std", "ci95", "ci95_half_width", "per_seed", "found", "seeds", "criterion",
                        "mean_to_half_degree"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_NEAR(j["mean"].get<double>(), 42.0, 1e-9);
  EXPECT_EQ(j["per_seed"].size(), 3u);
  // A missing seed is reported as null and left out of the statistics; one value: no std.
  const auto m = assess::angleStats({40 * d, std::nullopt}, "c");
  EXPECT_EQ(m.count, 1);
  EXPECT_TRUE(m.toJson()["per_seed"][1].is_null());
  EXPECT_TRUE(m.toJson()["std"].is_null());
  EXPECT_TRUE(m.toJson()["ci95"].is_null());
}

TEST(TiltResultJson, HasTheRequiredKeys) {
  assess::TiltResult r;
  assess::TiltSeedResult s;
  s.seed = 7;
  s.curve = curve(25.0, 42.0);
  s.scales = scales();
  s.angles = assess::detectAngles(s.curve, r.criteria, s.scales);
  r.seeds.push_back(s);
  r.heapFormation = assess::angleStats({s.angles.heapFormation.angle}, "h");
  r.repose = assess::angleStats({s.angles.repose.angle}, "r");
  r.surfaceAfterFailure = assess::angleStats({s.angles.surfaceAfterFailure.angle}, "s");
  const auto j = r.toJson();
  for (const char* k : {"heap_formation_angle_deg", "repose_angle_deg", "surface_angle_after_failure_deg",
                        "tilt_rate_deg_per_s", "protocol", "criteria", "material", "curves", "seeds", "imsbc"})
    EXPECT_TRUE(j.contains(k)) << k;
  for (const char* k : {"mean", "std", "ci95", "per_seed"}) EXPECT_TRUE(j["repose_angle_deg"].contains(k)) << k;
  EXPECT_NEAR(j["repose_angle_deg"]["mean"].get<double>(), 42.0, 1e-9);
  EXPECT_NEAR(j["tilt_rate_deg_per_s"].get<double>(), 0.3, 1e-12);
  EXPECT_EQ(j["protocol"]["kind"], "continuous");
  EXPECT_EQ(j["curves"][0]["angle_deg"].size(), s.curve.size());
  EXPECT_NE(j["imsbc"]["shipboard_conversion"].get<std::string>().find("UNVERIFIED"), std::string::npos);
}

// A seed that never slid by the end of its tilt (max_angle 50 deg) has its angle of repose
// above 50 deg. The IMSBC figure used to be the mean of the seeds that slid (here 41 deg, from
// 40 and 42) with nothing said: it is now not given, with the reason, and the lower bound
// counts the missing seed at 50 deg: (40 + 42 + 50) / 3 = 44 deg exactly.
TEST(TiltResultJson, NoImsbcAngleWhenASeedNeverSlid) {
  const double d = kDegToRad;
  assess::TiltResult r;
  r.protocol.maxAngle = 50 * d;
  r.repose = assess::angleStats({40 * d, std::nullopt, 42 * d}, "r");
  EXPECT_FALSE(r.repose.everySeed());
  EXPECT_NEAR(r.repose.lowerBound(r.protocol.maxAngle) / d, 44.0, 1e-12);
  const auto j = r.toJson();
  EXPECT_TRUE(j["imsbc"]["angle_of_repose_deg"].is_null());
  EXPECT_TRUE(j["imsbc"]["shipboard_equivalent_deg"].is_null());
  EXPECT_NEAR(j["imsbc"]["lower_bound_deg"].get<double>(), 44.0, 1e-9);
  EXPECT_EQ(j["imsbc"]["not_given"].get<std::string>().rfind("1 of 3 seeds did not slide in bulk by the end of the tilt (50.0 deg)", 0), 0u)
      << j["imsbc"]["not_given"];
  // The statistics themselves still say which seeds found it.
  EXPECT_NEAR(j["repose_angle_deg"]["mean"].get<double>(), 41.0, 1e-9);
  EXPECT_EQ(j["repose_angle_deg"]["found"].get<int>(), 2);
  // All three found: the IMSBC figure is their mean to half a degree, and no bound is written.
  r.repose = assess::angleStats({40 * d, 41 * d, 42.4 * d}, "r");
  ASSERT_TRUE(r.repose.everySeed());
  const auto k = r.toJson();
  EXPECT_NEAR(k["imsbc"]["angle_of_repose_deg"].get<double>(), 41.0, 1e-12);
  EXPECT_FALSE(k["imsbc"].contains("lower_bound_deg"));
  EXPECT_FALSE(assess::angleStats({}, "r").everySeed());
}

// A result read back (the GUI's "open", `bulkshift report --tilt`) has the run's protocol and
// criteria, not the defaults: its criterion texts and the IMSBC lower bound come from them.
// The round trip gives the same protocol and criteria blocks (degrees rounded to 1e-9 at most).
TEST(TiltResultJson, ReadBackKeepsTheRunsProtocolAndCriteria) {
  const double d = kDegToRad;
  assess::TiltResult r;
  r.protocol.kind = assess::TiltProtocolKind::StepRelax;
  r.protocol.maxAngle = 48 * d;
  r.protocol.stopAfterFailure = -1.0;
  r.protocol.stepAngle = 0.4 * d;
  r.protocol.maxHold = 0.7;
  r.criteria.bulkFraction = 0.35;
  r.criteria.sustain = 1.5 * d;
  r.criteria.moveDisplacement = 0.8;
  assess::TiltSeedResult s;
  s.seed = 3;
  s.curve = curve(25.0, 42.0);
  s.scales = scales();
  s.angles = assess::detectAngles(s.curve, r.criteria, s.scales);
  r.seeds.push_back(s);
  r.repose = assess::angleStats({s.angles.repose.angle}, assess::reposeCriterionText(r.criteria));
  const auto j = r.toJson();
  const assess::TiltResult back = assess::tiltResultFromJson(j);
  EXPECT_EQ(back.toJson()["criteria"], j["criteria"]);
  EXPECT_EQ(back.toJson()["protocol"], j["protocol"]);
  EXPECT_EQ(back.repose.criterion, assess::reposeCriterionText(r.criteria));
  EXPECT_NEAR(back.protocol.maxAngle / d, 48.0, 1e-12);
  EXPECT_LT(back.protocol.stopAfterFailure, 0.0);
}

TEST(TiltCase, ParsesAndReportsErrors) {
  nlohmann::json doc = nlohmann::json::parse(R"({
    "container": {"type": "tilting_box", "length_m": 0.09, "height_m": 0.03},
    "fill": {"height_m": 0.03, "seed": 5},
    "tilt": {"protocol": "step", "step_deg": 0.5, "max_angle_deg": 45, "seeds": 2,
             "criteria": {"bulk_fraction": 0.3}, "output": {"vtk_frames": 4}}
  })");
  const auto t = assess::parseTiltCase(doc, "c.json", "");
  EXPECT_EQ(t.protocol.kind, assess::TiltProtocolKind::StepRelax);
  EXPECT_NEAR(t.protocol.stepAngle / kDegToRad, 0.5, 1e-12);
  EXPECT_NEAR(t.protocol.maxAngle / kDegToRad, 45.0, 1e-12);
  EXPECT_EQ(t.seeds, (std::vector<std::uint64_t>{5, 6}));
  EXPECT_DOUBLE_EQ(t.criteria.bulkFraction, 0.3);
  EXPECT_EQ(t.output.vtkFrames, 4);

  doc["tilt"] = nlohmann::json::parse(R"({"protocol": "fast", "rate_deg_per_s": -1, "step_deg": 60, "sedes": 3,
                                          "criteria": {"bulk_fraction": 2}})");
  doc["material"] = nlohmann::json::parse(R"({"friction": -0.2})");
  try {
    assess::parseTiltCase(doc, "c.json", "");
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("c.json: /material/friction: expected a number >= 0, got -0.2"), std::string::npos) << s;
    EXPECT_NE(s.find("c.json: /tilt/sedes: unknown key (did you mean \"seeds\"?)"), std::string::npos) << s;
    EXPECT_NE(s.find("c.json: /tilt/protocol: expected one of \"continuous\", \"step\", got \"fast\""), std::string::npos) << s;
    EXPECT_NE(s.find("c.json: /tilt/rate_deg_per_s: expected a number > 0, got -1"), std::string::npos) << s;
    EXPECT_NE(s.find("c.json: /tilt/step_deg: expected a number > 0 and <= max_angle_deg (50), got 60"), std::string::npos) << s;
    EXPECT_NE(s.find("c.json: /tilt/criteria/bulk_fraction: expected a number in (0, 1], got 2"), std::string::npos) << s;
  }
}
