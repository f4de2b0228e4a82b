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
