// The angle of repose of the virtual tilting-box test rises with the rolling resistance
// mu_r (issue 3, validation): the quick box (examples/quick-tilt.json, mu = 0.5) at
// mu_r = 0, 0.2 and 0.4, means over three seeds (with 0, 0.1, 0.3 the means were 33.3, 33.8
// and 41.3 deg: the 0 to 0.1 rise was only at the one-step threshold, inside the seed noise).
//
// Tolerance: each mean must exceed the previous one by at least one tilt step (0.5 deg),
// the resolution of a single angle. Same seeds at every mu_r (common random numbers).
#include <gtest/gtest.h>

#include "tilt_series_util.hpp"

TEST(TiltSeries, ReposeRisesWithRollingResistance) { series::expectReposeRises("/material/rolling_friction", {0.0, 0.2, 0.4}); }
