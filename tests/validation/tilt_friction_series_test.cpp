// The angle of repose of the virtual tilting-box test rises with the sliding friction mu
// (issue 3, validation): the quick box (examples/quick-tilt.json, ~290 particles of
// 2.5-3.5 mm, mu_r = 0.1) at mu = 0.25, 0.5 and 1.0, means over three seeds.
//
// Tolerance: each mean must exceed the previous one by at least one tilt step (0.5 deg),
// the resolution of a single angle; a rise smaller than that is not a rise. The same seeds
// are used at every mu (common random numbers), so the packings differ only through mu.
#include <gtest/gtest.h>

#include "tilt_series_util.hpp"

TEST(TiltSeries, ReposeRisesWithFriction) { series::expectReposeRises("/material/friction", {0.25, 0.5, 1.0}); }
