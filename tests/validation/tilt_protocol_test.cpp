// Issue 3's "step-and-relax against the slowest constant rate: within 1 degree", as a paired
// study on the quick box (examples/quick-tilt.json; frictionless discs, which fail early and so
// keep the continuous run short): for each seed the same packing is tilted by step-and-relax
// (0.5 deg steps turned at 10 deg/s, held until at rest) and by a slow continuous tilt
// (BULKSHIFT_TILT_PROTOCOL_RATE deg/s, default 0.3, the IMSBC rate and the product's default;
// sampled every 0.5 deg), and the difference of the two repose angles is taken.
//
// The claim is an equivalence, so the test is one (two one-sided tests at 5 %): it passes only
// when the 90 % confidence interval of the mean paired difference lies inside +/- 1 deg.
// Measured at 1 deg/s (2026-12-22, 32 seeds, 29 min on two cores): paired differences sd 2.50
// deg, mean -1.16 deg, 90 % interval [-1.91, -0.41] deg: not equivalent within 1 deg, and
// not zero either. The continuous run reads higher, by about the rate times the time a
// failure takes to develop (1 deg/s x 0.5-1 s), so 1 deg/s is not quasi-static on this box
// (docs/tilting-test.md, "When step-and-relax is equivalent to a constant rate"); 0.3 deg/s
// predicts a lag of about 0.3 deg. Measured at 0.3 deg/s, the default (2026-12-22, 32 seeds,
// 75 min on two cores): step 12.62 deg, continuous 12.56 deg, paired differences sd 2.52 deg,
// mean +0.06 deg, 90 % interval [-0.69, 0.82] deg: equivalent within 1 deg, the test passes.
// Label slow: BULKSHIFT_TILT_PROTOCOL_SEEDS sets the number of seeds (default 32; at 1 deg/s
// a seed's two runs took 92 s of one core, at 0.3 deg/s about 175 s); the seeds run side by
// side on BULKSHIFT_TILT_PROTOCOL_THREADS threads (default 2).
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

double envRate(const char* name, double fallback) {
  const char* s = std::getenv(name);
  if (!s || !*s) return fallback;
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (*end != '\0' || !(v > 0.0 && v <= 10.0)) {
    ADD_FAILURE() << name << ": expected a rate in deg/s above 0 and at most 10, got '" << s << "'";
    return fallback;
  }
  return v;
}

}  // namespace

TEST(TiltProtocol, StepAndRelaxMatchesASlowContinuousRate) {
  const int n = series::envInt("BULKSHIFT_TILT_PROTOCOL_SEEDS", 32, 2);
  const int threads = series::envInt("BULKSHIFT_TILT_PROTOCOL_THREADS", 2, 1);
  const double rateDeg = envRate("BULKSHIFT_TILT_PROTOCOL_RATE", 0.3);
  auto sets = series::frictionlessDiscs();
  sets.push_back("/solver/threads=" + std::to_string(threads));
  auto step = assess::loadTiltCase(series::sourceDir() + "/examples/quick-tilt.json", sets);
  step.seeds.clear();
  for (int s = 1; s <= n; ++s) step.seeds.push_back(static_cast<std::uint64_t>(s));
  step.protocol.kind = assess::TiltProtocolKind::StepRelax;
  step.protocol.stepRate = 10.0 * core::kDegToRad;
  auto cont = step;
  cont.protocol.kind = assess::TiltProtocolKind::Continuous;
  cont.protocol.rate = rateDeg * core::kDegToRad;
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
  std::printf("%d seeds: step %.2f deg, continuous (%.2f deg/s) %.2f deg; paired difference mean %.2f deg, sd %.2f, "
              "se %.2f; 90 %% interval [%.2f, %.2f] deg\n",
              n, a.repose.mean * kRadToDeg, rateDeg, b.repose.mean * kRadToDeg, pd.mean, pd.sd, pd.se, pd.lower(), pd.upper());
  EXPECT_GE(pd.lower(), -1.0) << "the 90 % interval of the mean paired difference is not inside +/- 1 deg";
  EXPECT_LE(pd.upper(), 1.0) << "the 90 % interval of the mean paired difference is not inside +/- 1 deg";
}
