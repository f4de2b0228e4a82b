// The angle of repose of the virtual tilting-box test rises with the rolling resistance
// mu_r (issue 3, validation): the quick box (examples/quick-tilt.json, mu = 0.5) at mu_r = 0
// and 0.4, three seeds, the same seeds at both.
//
// Tolerance: the one-sided 95 % lower bound of the mean paired rise must exceed one tilt step
// (0.5 deg, the resolution of a single angle): series::expectReposeRises. Measured (2026-12-21
// build): 33.33 and 43.67 deg, rises 11.0, 9.0, 11.0 deg, lower bound 8.4 deg. A middle value
// was dropped that day: at mu_r = 0.2 the mean was 34.50 deg, paired rises from mu_r = 0 of
// -3.5, 1.5, 5.5 deg (lower bound -6.4 deg): within the seed noise (so was 0.1, 33.83 deg,
// before), and the old "each mean 0.5 deg above the last" passed on it by the seeds' luck.
// On 40 seeds the middle step is shown (tilt_monotone_test, label slow).
#include <gtest/gtest.h>

#include "tilt_series_util.hpp"

TEST(TiltSeries, ReposeRisesWithRollingResistance) { series::expectReposeRises("/material/rolling_friction", 0.0, 0.4); }
