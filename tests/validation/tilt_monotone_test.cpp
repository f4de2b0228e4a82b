// The angle of repose rises through each step of a friction series and of a rolling-resistance
// series, not only between their ends (issue 3, validation; tilt_friction_series_test and
// tilt_rolling_series_test show the ends on three seeds). The quick box
// (examples/quick-tilt.json, ~290 grains, coarse 2 deg steps while the bed is quiet) at
// mu = 0.25, 0.5, 1.0 (mu_r 0.1) and at mu_r = 0, 0.2, 0.4 (mu 0.5), on the same seeds at every
// value (common random numbers: the packings differ only through the parameter):
// BULKSHIFT_TILT_MONOTONE_SEEDS (default 16) and BULKSHIFT_TILT_MONOTONE_ROLLING_SEEDS
// (default 40).
//
// Tolerance: for each step the one-sided 95 % lower bound of the mean paired rise must exceed
// one tilt step (0.5 deg, the resolution of one angle), as in the end-to-end series. Each step
// is its own test at 5 % and all must pass (an intersection-union test: no correction for the
// number of steps is needed for the claim "every step rises"). Three seeds could not show the
// middle steps (mu 0.5 -> 1.0: paired rises -1.0, 2.5, 5.5 deg; mu_r 0 -> 0.2: -3.5, 1.5,
// 5.5 deg). Measured 2026-12-22 (docs/validation.md, the data in docs/data/tilt-monotone-*):
// mu 0.25 -> 0.5 -> 1.0 on 16 seeds, rises 4.53 and 2.56 deg, bounds 3.03 and 1.26 deg;
// mu_r 0 -> 0.2 -> 0.4 on 40 seeds, rises 7.89 and 4.25 deg, bounds 6.52 and 3.07 deg (the
// first three seeds at mu_r = 0 were high, 33.3 deg against the 40-seed 28.3).
//
// Label slow (48 and 120 tilting tests: 5 and 13 min on two cores); the seeds run side by side
// on BULKSHIFT_TILT_MONOTONE_THREADS threads (default 2).
#include <gtest/gtest.h>

#include "tilt_series_util.hpp"

TEST(TiltSeries, ReposeRisesThroughEachStepOfFriction) {
  series::expectRiseThroughEachStep("/material/friction", {0.25, 0.5, 1.0},
                                    series::envInt("BULKSHIFT_TILT_MONOTONE_SEEDS", 16, 2),
                                    series::envInt("BULKSHIFT_TILT_MONOTONE_THREADS", 2, 1));
}

TEST(TiltSeries, ReposeRisesThroughEachStepOfRollingResistance) {
  series::expectRiseThroughEachStep("/material/rolling_friction", {0.0, 0.2, 0.4},
                                    series::envInt("BULKSHIFT_TILT_MONOTONE_ROLLING_SEEDS", 40, 2),
                                    series::envInt("BULKSHIFT_TILT_MONOTONE_THREADS", 2, 1));
}
