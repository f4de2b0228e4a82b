// The rate study (assess/rate_study.hpp) shows the seed's Fig. 2 finding qualitatively: at a
// fast tilt rate more material flows after the first critical angle than in the
// quasi-static limit. The quick box (examples/quick-tilt.json, mu 0.5, mu_r 0.1, two
// seeds): continuous at 16 deg/s against step-and-relax.
//
// Measured (docs/tilting-test.md, "Rate study", default criteria): the downhill CoM shift
// over the 3 deg after the heap-formation angle is 1.84 grain diameters at 16 deg/s and
// 0.06 d quasi-statically; the angles are 36.75 and 35.5 deg (2.23 d and 38.0 deg at 16 deg/s
// with the moved test's speed floor off). Tolerances: the fast flow must exceed the quasi-static
// one by at least one grain diameter (about half the measured gap: a qualitative check that cannot
// pass by noise, since the quasi-static flow is a few hundredths of d), and the fast angle
// of repose must not be below the quasi-static one by more than one step (0.5 deg).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bulkshift/assess/rate_study.hpp"
#include "bulkshift/core/vec.hpp"
#include "tilt_series_util.hpp"

using namespace bulkshift;

TEST(TiltRate, FastTiltingFlowsMoreAfterTheFirstCriticalAngle) {
  assess::RateStudyRequest req;
  req.base = assess::loadTiltCase(series::sourceDir() + "/examples/quick-tilt.json", {"/tilt/seeds=2", "/solver/threads=2"});
  req.rates = {16.0 * core::kDegToRad};
  req.includeStep = true;
  assess::NullProgress p;
  assess::CancelToken c;
  const auto r = assess::runRateStudy(req, p, c);
  ASSERT_EQ(r.points.size(), 2u);
  const auto& fast = r.points[0];
  const auto& slow = r.points[1];
  for (const auto& pt : r.points)
    std::printf("%s: heap %.2f, repose %.2f deg, flow after heap %.3f d\n", pt.rate > 0 ? "16 deg/s" : "step",
                pt.heap.mean * core::kRadToDeg, pt.repose.mean * core::kRadToDeg, pt.flowMean);
  ASSERT_EQ(fast.heap.count, 2);
  ASSERT_EQ(slow.heap.count, 2);
  EXPECT_GT(fast.flowMean, slow.flowMean + 1.0);
  EXPECT_GE(fast.repose.mean, slow.repose.mean - 0.5 * core::kDegToRad);
}
