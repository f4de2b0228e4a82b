// Issue 3's "step-and-relax against the slowest constant rate: within 1 degree", as a paired
// study on the quick box (examples/quick-tilt.json; frictionless discs, which fail early and so
// keep the continuous run short): for each seed the same packing is tilted by step-and-relax
// (0.5 deg steps turned at 10 deg/s, held until at rest) and by a slow continuous tilt
// (1 deg/s, sampled every 0.5 deg), and the difference of the two repose angles is taken.
//
// The claim is an equivalence, so the test is one (two one-sided tests at 5 %): it passes only
// when the 90 % confidence interval of the mean paired difference lies inside +/- 1 deg,
// i.e. |mean| + t(0.95, n-1) * s / sqrt(n) <= 1 deg. Few seeds cannot pass it: on this box a
// seed's failure is one marginal event and the two protocols differ by up to 4-6 deg seed by
// seed (docs/tilting-test.md, "When step-and-relax is equivalent to a constant rate"), so the interval
// is narrow enough only with many seeds (about 100 at a standard deviation of 5.7 deg). Label
// slow: BULKSHIFT_TILT_PROTOCOL_SEEDS sets the number of seeds (default 32; a seed's two runs
// take about 110 s of one core, so about 30 min on two); the seeds run side by side on
// BULKSHIFT_TILT_PROTOCOL_THREADS threads (default 2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/core/vec.hpp"
#include "tilt_series_util.hpp"

using namespace bulkshift;
using core::kRadToDeg;

namespace {

int envInt(const char* name, int fallback) {
  const char* s = std::getenv(name);
  if (!s || !*s) return fallback;
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  if (*end != '\0' || v < 2 || v > 100000) {
    ADD_FAILURE() << name << ": expected a whole number from 2 to 100000, got '" << s << "'";
    return fallback;
  }
  return static_cast<int>(v);
}

}  // namespace

TEST(TiltProtocol, StepAndRelaxMatchesASlowContinuousRate) {
  const int n = envInt("BULKSHIFT_TILT_PROTOCOL_SEEDS", 32);
  const int threads = envInt("BULKSHIFT_TILT_PROTOCOL_THREADS", 2);
  auto step = assess::loadTiltCase(series::sourceDir() + "/examples/quick-tilt.json",
                                   {R"(/material={"name": "frictionless", "density_kg_m3": 1310, "youngs_modulus_pa": 2e6, "restitution": 0.5,
                                                  "friction": 0, "rolling_friction": 0})",
                                    "/contact/rolling=none", "/particles/inertia=disc",
                                    "/solver/threads=" + std::to_string(threads)});
  step.seeds.clear();
  for (int s = 1; s <= n; ++s) step.seeds.push_back(static_cast<std::uint64_t>(s));
  step.protocol.kind = assess::TiltProtocolKind::StepRelax;
  step.protocol.stepRate = 10.0 * core::kDegToRad;
  auto cont = step;
  cont.protocol.kind = assess::TiltProtocolKind::Continuous;
  cont.protocol.rate = 1.0 * core::kDegToRad;
  cont.protocol.sampleAngle = step.protocol.stepAngle;
  assess::NullProgress p;
  assess::CancelToken c;
  const auto a = assess::runTilt(step, p, c);
  const auto b = assess::runTilt(cont, p, c);
  ASSERT_EQ(a.repose.count, n);
  ASSERT_EQ(b.repose.count, n);

  std::vector<double> d;
  std::printf("seed  step  continuous  difference (deg)\n");
  for (int i = 0; i < n; ++i) {
    d.push_back((*a.repose.perSeed[i] - *b.repose.perSeed[i]) * kRadToDeg);
    std::printf("%4d %6.2f %8.2f %10.2f\n", i + 1, *a.repose.perSeed[i] * kRadToDeg, *b.repose.perSeed[i] * kRadToDeg, d.back());
  }
  const series::Paired pd = series::paired(d);
  std::printf("%d seeds: step %.2f deg, continuous %.2f deg; paired difference mean %.2f deg, sd %.2f, "
              "se %.2f; 90 %% interval [%.2f, %.2f] deg\n",
              n, a.repose.mean * kRadToDeg, b.repose.mean * kRadToDeg, pd.mean, pd.sd, pd.se, pd.lower(), pd.upper());
  EXPECT_GE(pd.lower(), -1.0) << "the 90 % interval of the mean paired difference is not inside +/- 1 deg";
  EXPECT_LE(pd.upper(), 1.0) << "the 90 % interval of the mean paired difference is not inside +/- 1 deg";
}
