// The shipped cellulose-acetate material calibrated to the seed's true angle of repose
// (examples/materials/cellulose-acetate-seed-repose.json) reproduces it: the seed's hold
// (examples/seed-hold-tilt.json) at the calibration's conditions (4.5-5.5 mm grains,
// E = 5e6 Pa, step-and-relax, seeds 1-3, stopped 1 deg after failure) gives a seed-mean angle
// of repose within the tolerance of the seed's 42 deg (Spandonidis & Spyrou, Fig. 2).
//
// Tolerance: 2.5 deg on the seed-mean angle, the calibration's own 95 % uncertainty of that
// mean (2.48 deg: t(2) s / sqrt 3 with the seeds' s of 1.0 deg at the best point). It is not
// the 0.5 deg the calibration asks for, which it did not reach: the three-seed mean is not a
// smooth function of mu_r in this hold (40.8 deg at mu_r 0.6537, 43.0 deg at 0.6543, 43.8 deg
// at 0.658 and 0.671; the search was stopped after 8 evaluations at +1.0 deg, docs/validation.md,
// "The seed's cellulose acetate"), so a three-seed mean is identifiable to about its own
// 95 % interval and no closer. The shipped mu_r is the search's 0.65426 rounded to 0.654.
// What the test guards: a change in the core, the fill or the criteria that moves the
// shipped material's angle off 42 deg by more than the calibration could resolve means
// calibrate again. The seed-to-seed std is checked below 4.5 deg, twice the largest measured
// in the search near the calibrated point (2.25 deg at mu_r 0.6537).
//
// The E = 5e6 Pa of the calibration is put back here: the shipped file carries E = 1e7 Pa,
// the roll case's stiffness (the angles are insensitive to E, docs/validation.md), and this
// test checks the calibrated point itself, not that insensitivity.
//
// Label slow: the three seeds run side by side on two threads; one evaluation of the search
// took about 270 s on two cores.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/core/vec.hpp"
#include "tilt_series_util.hpp"

using namespace bulkshift;

namespace {
constexpr double kTargetDeg = 42.0;     // the seed's true angle of repose (its Fig. 2)
constexpr double kToleranceDeg = 2.5;   // see the header
}  // namespace

TEST(SeedRepose, CalibratedMaterialGivesTheSeedsAngleOfRepose) {
  std::ifstream f(series::sourceDir() + "/examples/materials/cellulose-acetate-seed-repose.json");
  ASSERT_TRUE(f.good());
  nlohmann::json mat = nlohmann::json::parse(f);
  EXPECT_EQ(mat.at("rolling_friction").get<double>(), 0.654);
  EXPECT_EQ(mat.at("friction").get<double>(), 1.5);
  mat["youngs_modulus_pa"] = 5e6;
  const auto r = series::runCase("examples/seed-hold-tilt.json",
                                 {"/material=" + mat.dump(), "/particles/size/d_min_m=0.0045",
                                  "/particles/size/d_max_m=0.0055", "/tilt/stop_after_failure_deg=1",
                                  "/solver/threads=2"});
  ASSERT_EQ(r.seeds.size(), 3u);
  const double mean = series::meanRepose(r, "cellulose-acetate-seed-repose (5 mm, E 5e6)");
  EXPECT_EQ(r.repose.count, 3);
  EXPECT_NEAR(mean, kTargetDeg, kToleranceDeg);
  EXPECT_LT(r.repose.stdev * core::kRadToDeg, 4.5);
}
