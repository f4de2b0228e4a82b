#pragma once
// Shared by the tilting-test parameter series (tilt_*_series_test.cpp): the quick box of
// examples/quick-tilt.json with coarse 2 deg steps while the bed is quiet, three seeds; and
// by the calibrated-material tests (runCase, meanRepose).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/core/vec.hpp"

namespace series {

inline std::string sourceDir() {
  const char* s = std::getenv("BULKSHIFT_SOURCE_DIR");
  return s ? s : ".";
}

/// Runs the tilt case `file` (relative to the source tree) with the --set edits `sets`.
inline bulkshift::assess::TiltResult runCase(const std::string& file, const std::vector<std::string>& sets) {
  auto req = bulkshift::assess::loadTiltCase(sourceDir() + "/" + file, sets);
  bulkshift::assess::NullProgress p;
  bulkshift::assess::CancelToken c;
  return bulkshift::assess::runTilt(req, p, c);
}

inline bulkshift::assess::TiltResult run(std::vector<std::string> sets, const std::string& file = "examples/quick-tilt.json") {
  sets.push_back("/tilt/coarse_step_deg=2");
  return runCase(file, sets);
}

/// The seed-mean repose angle in degrees; fails the test when a seed found none.
inline double meanRepose(const bulkshift::assess::TiltResult& r, const std::string& what) {
  std::printf("%s: repose %.2f deg (std %.2f), heap %.2f deg; per seed:", what.c_str(),
              r.repose.mean * bulkshift::core::kRadToDeg, r.repose.stdev * bulkshift::core::kRadToDeg,
              r.heapFormation.mean * bulkshift::core::kRadToDeg);
  for (const auto& v : r.repose.perSeed) std::printf(" %.2f", v ? *v * bulkshift::core::kRadToDeg : -1.0);
  std::printf("\n");
  EXPECT_EQ(r.repose.count, static_cast<int>(r.seeds.size())) << what;
  return r.repose.mean * bulkshift::core::kRadToDeg;
}

/// Runs the quick box at each value of the material field `pointer` and expects the mean
/// repose angle to rise by at least one tilt step (0.5 deg) from each value to the next.
inline void expectReposeRises(const std::string& pointer, const std::vector<double>& values) {
  double last = -1.0;
  for (double v : values) {
    const std::string what = pointer + " = " + std::to_string(v);
    const double mean = meanRepose(run({pointer + "=" + std::to_string(v)}), what);
    if (last >= 0.0) {
      EXPECT_GE(mean, last + 0.5) << what;
    }
    last = mean;
  }
}

}  // namespace series
