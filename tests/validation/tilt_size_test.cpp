// Label slow (tests/CMakeLists.txt: files named *_size_test.cpp are slow). The angle of
// repose of the virtual tilting-box test hardly depends on the particle size at the same mu
// and mu_r while the box stays over 40 diameters long (issue 3): 2 mm against 4 mm grains
// (uniform +/- 10 %) in a 160 x 50 mm box with the quick box's scaled grating, three
// seeds each, step-and-relax in 0.5 deg steps with 2 deg coarse steps.
//
// Tolerance 1.5 deg on the difference of the seed means (the bound). The box is 40 d
// long for the 4 mm grains and 80 d for the 2 mm ones; the finite-size term of a full box
// (a failure wedge a few grains thick, docs/tilting-test.md) is atan(3 d / L): 4.3 deg at
// 40 d and 2.1 deg at 80 d, so a difference of up to about 2 deg is physically expected at
// the 40 d limit; what this test shows is that the measured difference is within the
// issue's 1.5 deg.
#include <gtest/gtest.h>

#include <cmath>

#include "tilt_series_util.hpp"

TEST(TiltSize, ReposeHardlyChangesFrom2To4Millimetres) {
  auto sized = [](double d) {
    const std::string size = "/particles/size={\"distribution\": \"uniform\", \"d_min_m\": " + std::to_string(0.9 * d) +
                             ", \"d_max_m\": " + std::to_string(1.1 * d) + "}";
    return series::run({size, "/container/length_m=0.16", "/container/height_m=0.05", "/fill/height_m=0.05",
                        "/solver/threads=2"});
  };
  const double a2 = series::meanRepose(sized(0.002), "d = 2 mm");
  const double a4 = series::meanRepose(sized(0.004), "d = 4 mm");
  EXPECT_LE(std::fabs(a2 - a4), 1.5);
}
