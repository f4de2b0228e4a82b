#pragma once
// Shared by the tilting-test parameter series (tilt_*_series_test.cpp: two values on the case's
// three seeds; tilt_monotone_test.cpp: every step of a longer series on more seeds), the
// paired statistics of two runs on the same seeds (also tilt_protocol_test.cpp), and the
// calibrated-material tests (runCase, meanRepose).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/core/vec.hpp"

namespace series {

inline std::string sourceDir() {
  const char* s = std::getenv("BULKSHIFT_SOURCE_DIR");
  return s ? s : ".";
}

/// The whole number in the environment variable `name` (`fallback` when unset or empty); a
/// value that is not a whole number from `lo` to 100000 fails the test and gives `fallback`.
inline int envInt(const char* name, int fallback, long lo) {
  const char* s = std::getenv(name);
  if (!s || !*s) return fallback;
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  if (*end != '\0' || v < lo || v > 100000) {
    ADD_FAILURE() << name << ": expected a whole number from " << lo << " to 100000, got '" << s << "'";
    return fallback;
  }
  return static_cast<int>(v);
}

/// The --set edits that make the quick box's grains frictionless discs (no sliding friction,
/// no rolling resistance, disc inertia): tilt_test.cpp and tilt_protocol_test.cpp.
inline std::vector<std::string> frictionlessDiscs() {
  return {R"(/material={"name": "frictionless", "density_kg_m3": 1310, "youngs_modulus_pa": 2e6, "restitution": 0.5,
                        "friction": 0, "rolling_friction": 0})",
          "/contact/rolling=none", "/particles/inertia=disc"};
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

/// One-sided 95 % quantile of Student's t with `df` degrees of freedom (df >= 1); between the
/// tabulated values the next lower df's quantile (the larger one: conservative).
inline double tQuantile95(int df) {
  static const double kTable[] = {6.314, 2.920, 2.353, 2.132, 2.015, 1.943, 1.895, 1.860, 1.833, 1.812,
                                  1.796, 1.782, 1.771, 1.761, 1.753, 1.746, 1.740, 1.734, 1.729, 1.725,
                                  1.721, 1.717, 1.714, 1.711, 1.708, 1.706, 1.703, 1.701, 1.699, 1.697};
  if (df < 1) return std::numeric_limits<double>::infinity();
  if (df <= 30) return kTable[df - 1];
  if (df < 40) return 1.697;
  if (df < 60) return 1.684;
  if (df < 120) return 1.671;
  return 1.658;
}

/// Mean, sample standard deviation and standard error of paired differences (deg).
struct Paired {
  double mean = 0.0, sd = 0.0, se = 0.0;
  int n = 0;
  /// The one-sided 95 % bounds of the mean (mean -/+ t(0.95, n-1) se); unbounded with fewer
  /// than two differences, which say nothing of the spread.
  double lower() const { return n < 2 ? -std::numeric_limits<double>::infinity() : mean - tQuantile95(n - 1) * se; }
  double upper() const { return n < 2 ? std::numeric_limits<double>::infinity() : mean + tQuantile95(n - 1) * se; }
};

inline Paired paired(const std::vector<double>& d) {
  Paired p;
  p.n = static_cast<int>(d.size());
  if (p.n == 0) return p;
  double sum = 0.0;
  for (double v : d) sum += v;
  p.mean = sum / p.n;
  double ss = 0.0;
  for (double v : d) ss += (v - p.mean) * (v - p.mean);
  p.sd = p.n > 1 ? std::sqrt(ss / (p.n - 1)) : 0.0;
  p.se = p.sd / std::sqrt(static_cast<double>(p.n));
  return p;
}

/// Runs the quick box at each of `values` of the material field `pointer` on seeds 1..n
/// (common random numbers: the packings differ only through the parameter), the seeds side by
/// side on `threads` threads, and expects every step of the series to rise: the one-sided 95 %
/// lower bound of the mean paired difference (seed by seed, each value minus the one before)
/// must exceed one tilt step (0.5 deg, the resolution of a single angle). Each step is its own
/// test at 5 % and all must pass (intersection-union: no correction for the number of steps).
inline void expectRiseThroughEachStep(const std::string& pointer, const std::vector<double>& values, int n, int threads) {
  std::vector<bulkshift::assess::TiltResult> r;
  for (double v : values) {
    auto req = bulkshift::assess::loadTiltCase(sourceDir() + "/examples/quick-tilt.json",
                                               {pointer + "=" + std::to_string(v), "/tilt/coarse_step_deg=2",
                                                "/solver/threads=" + std::to_string(threads)});
    req.seeds.clear();
    for (int s = 1; s <= n; ++s) req.seeds.push_back(static_cast<std::uint64_t>(s));
    bulkshift::assess::NullProgress p;
    bulkshift::assess::CancelToken c;
    r.push_back(bulkshift::assess::runTilt(req, p, c));
    ASSERT_EQ(r.back().repose.count, n) << pointer << " = " << v << ": a seed found no angle of repose";
  }
  std::printf("%s; seed", pointer.c_str());
  for (double v : values) std::printf("  %7.2f", v);
  std::printf("  (repose, deg)\n");
  for (int i = 0; i < n; ++i) {
    std::printf("%4d", i + 1);
    for (const auto& x : r) std::printf(" %8.2f", *x.repose.perSeed[i] * bulkshift::core::kRadToDeg);
    std::printf("\n");
  }
  for (std::size_t k = 0; k + 1 < values.size(); ++k) {
    std::vector<double> d;
    for (int i = 0; i < n; ++i) d.push_back((*r[k + 1].repose.perSeed[i] - *r[k].repose.perSeed[i]) * bulkshift::core::kRadToDeg);
    const Paired pd = paired(d);
    std::printf("%s %.2f -> %.2f: means %.2f -> %.2f deg; paired rise mean %.2f, sd %.2f, se %.2f, "
                "one-sided 95 %% lower bound %.2f deg\n",
                pointer.c_str(), values[k], values[k + 1], r[k].repose.mean * bulkshift::core::kRadToDeg,
                r[k + 1].repose.mean * bulkshift::core::kRadToDeg, pd.mean, pd.sd, pd.se, pd.lower());
    EXPECT_GT(pd.lower(), 0.5) << "the rise of " << pointer << " from " << values[k] << " to " << values[k + 1] << " is not shown";
  }
}

/// The two-value form, on the case's three seeds (1, 2, 3) and one thread: the rise from `low`
/// to `high`. Seed by seed the angle scatters by 2-5 deg on this 300-particle box, so three
/// seeds show a rise only between values far apart (tilt_monotone_test has the steps between,
/// on more seeds).
inline void expectReposeRises(const std::string& pointer, double low, double high) {
  expectRiseThroughEachStep(pointer, {low, high}, 3, 1);
}

}  // namespace series
