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

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/core/vec.hpp"
#include "tilt_series_util.hpp"

using namespace bulkshift;
using core::kRadToDeg;

namespace {

/// Runs the quick box at each of `values` of the material field `pointer` on seeds 1..n and
/// expects every step of the series to rise by more than one tilt step (the one-sided 95 %
/// lower bound of the mean paired rise > 0.5 deg).
void expectRiseThroughEachStep(const std::string& pointer, const std::vector<double>& values, int n, int threads) {
  std::vector<assess::TiltResult> r;
  for (double v : values) {
    auto req = assess::loadTiltCase(series::sourceDir() + "/examples/quick-tilt.json",
                                    {pointer + "=" + std::to_string(v), "/tilt/coarse_step_deg=2",
                                     "/solver/threads=" + std::to_string(threads)});
    req.seeds.clear();
    for (int s = 1; s <= n; ++s) req.seeds.push_back(static_cast<std::uint64_t>(s));
    assess::NullProgress p;
    assess::CancelToken c;
    r.push_back(assess::runTilt(req, p, c));
    ASSERT_EQ(r.back().repose.count, n) << pointer << " = " << v << ": a seed found no angle of repose";
  }
  std::printf("%s; seed", pointer.c_str());
  for (double v : values) std::printf("  %7.2f", v);
  std::printf("  (repose, deg)\n");
  for (int i = 0; i < n; ++i) {
    std::printf("%4d", i + 1);
    for (const auto& x : r) std::printf(" %8.2f", *x.repose.perSeed[i] * kRadToDeg);
    std::printf("\n");
  }
  for (std::size_t k = 0; k + 1 < values.size(); ++k) {
    std::vector<double> d;
    for (int i = 0; i < n; ++i) d.push_back((*r[k + 1].repose.perSeed[i] - *r[k].repose.perSeed[i]) * kRadToDeg);
    const series::Paired pd = series::paired(d);
    std::printf("%s %.2f -> %.2f: means %.2f -> %.2f deg; paired rise mean %.2f, sd %.2f, se %.2f, one-sided 95 %% lower bound %.2f deg\n",
                pointer.c_str(), values[k], values[k + 1], r[k].repose.mean * kRadToDeg, r[k + 1].repose.mean * kRadToDeg,
                pd.mean, pd.sd, pd.se, pd.lower());
    EXPECT_GT(pd.lower(), 0.5) << "the rise of " << pointer << " from " << values[k] << " to " << values[k + 1] << " is not shown";
  }
}

}  // namespace

TEST(TiltSeries, ReposeRisesThroughEachStepOfFriction) {
  expectRiseThroughEachStep("/material/friction", {0.25, 0.5, 1.0}, series::envInt("BULKSHIFT_TILT_MONOTONE_SEEDS", 16, 2),
                            series::envInt("BULKSHIFT_TILT_MONOTONE_THREADS", 2, 1));
}

TEST(TiltSeries, ReposeRisesThroughEachStepOfRollingResistance) {
  expectRiseThroughEachStep("/material/rolling_friction", {0.0, 0.2, 0.4},
                            series::envInt("BULKSHIFT_TILT_MONOTONE_ROLLING_SEEDS", 40, 2),
                            series::envInt("BULKSHIFT_TILT_MONOTONE_THREADS", 2, 1));
}
