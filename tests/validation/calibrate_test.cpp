// bulkshift calibrate (assess/calibrate.hpp): the search recovers a rolling resistance it
// was not told. The quick box (examples/quick-tilt.json, 2 seeds, coarse steps) is run at
// mu_r = 0.2 to make a "measured" angle of repose; the calibration then starts from
// mu_r = 0.02 and must find a mu_r that reproduces that angle within the 0.5 deg tolerance,
// write a material file that gives the same angle when run again, and land near 0.2.
//
// Tolerances: the angle within 0.5 deg is the calibration's own acceptance test; what can
// fail is whether it converges inside the evaluation budget (8) and the re-run of the
// written material (the test is deterministic, so it must give the same mean exactly).
// The recovered mu_r: on this 300-particle box the angle is a noisy, not even monotone,
// function of mu_r (measured with these 2 seeds: 29.75, 33.0, 33.75, 34.0, 38.5 and 34.25 deg
// at mu_r = 0.02, 0.07, 0.093, 0.10, 0.17 and 0.2): one seed's angle scatters by 2-3 deg, a
// 2-seed mean by about 2 deg, and the mean slope is about 40 deg per unit mu_r, so mu_r is
// identifiable to about +/- 0.05 (one standard deviation). The check is +/- 0.12 (2.4 of
// those); a calibration that wandered off (e.g. to a bound) fails it. The IMSBC box, 200
// grains long, has far less noise per seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "bulkshift/assess/calibrate.hpp"
#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/core/vec.hpp"
#include "tilt_series_util.hpp"

using namespace bulkshift;

TEST(Calibrate, RecoversARollingResistance) {
  const std::vector<std::string> base{"/tilt/seeds=2", "/solver/threads=2"};
  auto sets = base;
  sets.push_back("/material/rolling_friction=0.2");
  const auto truth = series::run(sets);
  ASSERT_EQ(truth.repose.count, 2);
  const double target = truth.repose.mean;
  std::printf("target (mu_r = 0.2): %.3f deg\n", target * core::kRadToDeg);

  assess::CalibrationRequest req;
  sets = base;
  sets.push_back("/material/rolling_friction=0.02");
  sets.push_back("/tilt/coarse_step_deg=2");
  req.tilt = assess::loadTiltCase(series::sourceDir() + "/examples/quick-tilt.json", sets);
  req.measuredRepose = target;
  req.vary = {{assess::CalibrationParameter::RollingFriction, 0.0, 0.5}};
  req.maxEvaluations = 8;
  const auto dir = std::filesystem::temp_directory_path() / "bulkshift-calibrate-test";
  std::filesystem::remove_all(dir);
  req.outDir = dir.string();
  assess::NullProgress p;
  assess::CancelToken c;
  const auto r = assess::runCalibration(req, p, c);
  for (const auto& e : r.evaluations)
    std::printf("mu_r %.4f: repose %.3f deg\n", e.values[0], e.repose.mean * core::kRadToDeg);
  ASSERT_TRUE(r.converged) << r.status;
  const double found = r.evaluations[r.best].values[0];
  EXPECT_NEAR(found, 0.2, 0.12);
  EXPECT_NEAR(r.evaluations[r.best].repose.mean, target, 0.5 * core::kDegToRad);

  // The written material, run again, gives the calibrated angle: its first seed alone (a
  // seed runs on its own, docs/tilting-test.md "Seeds side by side") must give that seed's
  // angle of the best evaluation exactly.
  const auto mat = assess::loadMaterialFile((dir / "calibrated-material.json").string());
  EXPECT_DOUBLE_EQ(mat.rollingFriction, found);
  auto again = req.tilt;
  again.base.world.materials.at(0) = mat;
  again.seeds.resize(1);
  assess::NullProgress p2;
  const auto check = assess::runTilt(again, p2, c);
  ASSERT_EQ(check.repose.perSeed.size(), 1u);
  ASSERT_TRUE(check.repose.perSeed[0].has_value());
  ASSERT_TRUE(r.evaluations[r.best].repose.perSeed.at(0).has_value());
  EXPECT_EQ(*check.repose.perSeed[0], *r.evaluations[r.best].repose.perSeed[0]);
  EXPECT_TRUE(std::filesystem::exists(dir / "calibration.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "final" / "result.json"));
}

// A material that never slides is not a match, however near max_angle the target lies. Its
// residual is made up (max_angle - target + 1 deg, to steer the bracket), and before
// 2026-12-24 that could fall within the tolerance: here the quick box tilted only to 5 deg
// (the grains hold to about 30) against a target of 4.5 deg with a 2 deg tolerance gave a
// residual of 1.5 deg, "converged", and a calibrated material with no angle of repose. Now
// the search goes on (two evaluations here) and ends not converged, every evaluation with
// no angle found.
TEST(Calibrate, AMaterialThatNeverSlidesIsNeverConverged) {
  assess::CalibrationRequest req;
  req.tilt = assess::loadTiltCase(series::sourceDir() + "/examples/quick-tilt.json",
                                  {"/tilt/seeds=1", "/solver/threads=2", "/tilt/max_angle_deg=5"});
  req.measuredRepose = 4.5 * core::kDegToRad;
  req.tolerance = 2.0 * core::kDegToRad;
  req.vary = {{assess::CalibrationParameter::RollingFriction, 0.0, 0.5}};
  req.maxEvaluations = 2;
  assess::NullProgress p;
  assess::CancelToken c;
  const auto r = assess::runCalibration(req, p, c);
  ASSERT_FALSE(r.evaluations.empty());
  for (const auto& e : r.evaluations) EXPECT_EQ(e.repose.count, 0);
  EXPECT_FALSE(r.converged) << r.status;
}

// A shipboard target is compared as its tilting-box value (+3 deg), which must lie below
// max_angle: 48 deg shipboard is 51 deg in the box, above the default 50 deg, and is refused
// before any tilt runs (before 2026-12-24 only the 48 was checked).
TEST(Calibrate, AShipboardTargetAboveMaxAngleInTheBoxIsRefused) {
  assess::CalibrationRequest req;
  req.tilt = assess::loadTiltCase(series::sourceDir() + "/examples/quick-tilt.json", {});
  req.measuredRepose = 48.0 * core::kDegToRad;
  req.method = assess::ReposeMethod::Shipboard;
  req.vary = {{assess::CalibrationParameter::RollingFriction, 0.0, 0.5}};
  assess::NullProgress p;
  assess::CancelToken c;
  try {
    (void)assess::runCalibration(req, p, c);
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--target-repose: expected an angle > 0 and < max_angle_deg (50 deg as its "
                                         "tilting-box value, shipboard + 3 deg), got 48 deg (51 deg tilting-box)"),
              std::string::npos)
        << e.what();
  }
  req.measuredRepose = 46.0 * core::kDegToRad;  // 49 deg in the box: accepted (not run here)
  req.maxEvaluations = 1;  // refused for another reason, after the target passed
  try {
    (void)assess::runCalibration(req, p, c);
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("--target-repose"), std::string::npos) << e.what();
  }
}

// Two parameters: the finite-difference probes of the Jacobian stay within the bounds. With
// friction bounded to 0.4-0.6 from the case's 0.5, the probe step (a quarter of the value,
// 0.125) fits neither up nor down; before 2026-12-24 it went down anyway, to 0.375, and a
// probe can become the calibrated result. Now it goes to the bound with more room (0.6: both
// have 0.1, up first). Three evaluations: the start and one probe per parameter.
TEST(Calibrate, TheJacobianProbesStayWithinTheBounds) {
  assess::CalibrationRequest req;
  req.tilt = assess::loadTiltCase(series::sourceDir() + "/examples/quick-tilt.json", {"/tilt/seeds=1", "/solver/threads=2"});
  req.measuredRepose = 20.0 * core::kDegToRad;  // far from the box's ~34 deg: no evaluation converges
  req.targetHeap = 15.0 * core::kDegToRad;
  req.vary = {{assess::CalibrationParameter::Friction, 0.4, 0.6}, {assess::CalibrationParameter::RollingFriction, 0.0, 0.5}};
  req.maxEvaluations = 3;
  assess::NullProgress p;
  assess::CancelToken c;
  const auto r = assess::runCalibration(req, p, c);
  ASSERT_EQ(r.evaluations.size(), 3u) << r.status;
  for (const auto& e : r.evaluations) {
    EXPECT_GE(e.values[0], 0.4);
    EXPECT_LE(e.values[0], 0.6);
    EXPECT_GE(e.values[1], 0.0);
    EXPECT_LE(e.values[1], 0.5);
  }
  EXPECT_DOUBLE_EQ(r.evaluations[1].values[0], 0.6);
  EXPECT_FALSE(r.converged);
}
