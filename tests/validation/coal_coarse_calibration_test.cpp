// The shipped coarse-grained coal material (examples/materials/coal-coarse-grained.json)
// reproduces the angle of repose it was calibrated to: the coarse tilting box
// examples/coal-coarse-tilt.json (0.18-0.22 m discs, 45 x 15 d, the calibrated material by
// file name), three seeds, step-and-relax, gives a seed-mean angle of repose within the
// tolerance of the 34 deg tilting-box angle the handysize coal condition declares; and the
// shipped conditions name that case with material_calibrated true.
//
// Tolerance: 1.0 deg on the seed-mean angle, the tolerance the calibration accepted. It is
// the standard error of a three-seed mean on this box: the seed-to-seed standard deviation
// measured here was 1.53 deg (mu_r 0.1, density 1450 kg/m3, before the calibration), 0.87
// deg (mu_r 0.1) and 1.80 deg (mu_r 0.2, the calibrated point: 34.5, 35.5, 32.0 deg), so
// s / sqrt(3) = 0.5-1.0 deg; the 95 % half-width t s / sqrt(3) is 4.5 deg. (At mu_r 0.3 one
// seed held to 44 deg and the std was 5.0 deg: above the calibrated point the box is noisier.) The test is deterministic (same seeds,
// bit-identical for any thread count), so today it gives exactly the calibration's 34.00 deg:
// what it guards is that a change in the core, the fill or the criteria has not moved the
// calibrated material off its target by more than the calibration's own acceptance. A move
// beyond it means: calibrate again (docs/validation.md, "Ship-scale coal, coarse-grained").
// The seed-to-seed std is checked below 3.6 deg, twice the largest measured (1.80 deg).
//
// Label slow: one test of this box (about 680 particles, three seeds side by side on two
// threads) took 214 s in the calibration run and 365 s as this test (34.00 deg: 34.5, 35.5,
// 32.0), on two cores shared with other jobs; it has not been timed on a quiet machine, and
// is well above the 90 s of the validation label.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/core/vec.hpp"
#include "tilt_series_util.hpp"

using namespace bulkshift;

namespace {
constexpr double kTargetDeg = 34.0;     // handysize-coal.json: angle_of_repose_deg, tilting_box
constexpr double kToleranceDeg = 1.0;   // see the header
}  // namespace

TEST(CoalCoarse, ShippedConditionsNameTheCalibratedCase) {
  for (const char* name : {"handysize-coal.json", "default.json"}) {
    SCOPED_TRACE(name);
    std::ifstream f(series::sourceDir() + "/examples/conditions/" + name);
    ASSERT_TRUE(f.good());
    const nlohmann::json c = nlohmann::json::parse(f);
    const auto& cargo = c.at("holds").at(0).at("cargo");
    EXPECT_EQ(cargo.at("angle_of_repose_deg").get<double>(), kTargetDeg);
    EXPECT_EQ(cargo.at("aor_method"), "tilting_box");
    const auto& dem = cargo.at("dem");
    EXPECT_EQ(dem.at("tilt_case"), "../coal-coarse-tilt.json");
    EXPECT_TRUE(dem.at("material_calibrated").get<bool>());
  }
  std::ifstream f(series::sourceDir() + "/examples/coal-coarse-tilt.json");
  const nlohmann::json t = nlohmann::json::parse(f);
  EXPECT_EQ(t.at("material"), "materials/coal-coarse-grained.json");
}

TEST(CoalCoarse, CalibratedMaterialGivesTheTargetAngleOfRepose) {
  const auto r = series::runCase("examples/coal-coarse-tilt.json", {"/solver/threads=2"});
  ASSERT_EQ(r.seeds.size(), 3u);
  const double mean = series::meanRepose(r, "coal-coarse-grained");
  EXPECT_EQ(r.repose.count, 3);
  EXPECT_NEAR(mean, kTargetDeg, kToleranceDeg);
  // The seeds' scatter stays of the size the tolerance was set from (a change that made one
  // seed fail far from the others would show here even if the mean still fitted).
  EXPECT_LT(r.repose.stdev * core::kRadToDeg, 3.6);
  EXPECT_EQ(r.heapFormation.count, 3);
}
