// The angle of repose of the virtual tilting-box test rises with the sliding friction mu
// (issue 3, validation): the quick box (examples/quick-tilt.json, ~290 particles of
// 2.5-3.5 mm, mu_r = 0.1) at mu = 0.25 and 1.0, three seeds, the same seeds at both.
//
// Tolerance: the one-sided 95 % lower bound of the mean paired rise must exceed one tilt step
// (0.5 deg, the resolution of a single angle): series::expectReposeRises. Measured (2026-12-21
// build): 27.83 and 36.17 deg, rises 9.0, 7.5, 8.5 deg, lower bound 7.0 deg. A middle value
// was dropped that day: at mu = 0.5 the mean was 33.83 deg, 2.3 deg below the mu = 1.0 mean,
// with paired rises -1.0, 2.5, 5.5 deg whose lower bound (-3.2 deg) shows nothing; the test
// passed the old "each mean 0.5 deg above the last" by the seeds' luck, not by a rise three
// seeds resolve. On 16 seeds the middle step is shown (tilt_monotone_test, label slow).
#include <gtest/gtest.h>

#include "tilt_series_util.hpp"

TEST(TiltSeries, ReposeRisesWithFriction) { series::expectReposeRises("/material/friction", 0.25, 1.0); }
