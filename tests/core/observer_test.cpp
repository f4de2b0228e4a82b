// The observer hooks of the tilting test and the roll (tilt.hpp TiltObserver, roll.hpp
// RollObserver): a run with an observer gives the same results, bit for bit, as one without,
// and the observer saw every sample (in order, per seed) and some frames.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "bulkshift/assess/roll.hpp"
#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/assess/tilt_session.hpp"

using namespace bulkshift;
using namespace bulkshift::assess;

namespace {

std::string source(const std::string& rel) {
  const char* s = std::getenv("BULKSHIFT_SOURCE_DIR");
  return std::string(s ? s : ".") + "/" + rel;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectSameCurve(const std::vector<TiltSample>& a, const std::vector<TiltSample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_TRUE(sameBits(a[k].angle, b[k].angle)) << k;
    EXPECT_TRUE(sameBits(a[k].comAlong, b[k].comAlong)) << k;
    EXPECT_TRUE(sameBits(a[k].comNormal, b[k].comNormal)) << k;
    EXPECT_TRUE(sameBits(a[k].kineticEnergy, b[k].kineticEnergy)) << k;
    EXPECT_TRUE(sameBits(a[k].movedFraction, b[k].movedFraction)) << k;
    EXPECT_EQ(a[k].particles, b[k].particles) << k;
  }
}

/// Records what it is told; calls may come from several threads at once.
class RecordingTilt final : public TiltObserver {
 public:
  void sample(std::size_t seed, const TiltSample& s) override {
    const std::lock_guard<std::mutex> lock(mu);
    samples[seed].push_back(s);
  }
  void frame(std::size_t seed, double angle, const TiltSnapshot& f) override {
    const std::lock_guard<std::mutex> lock(mu);
    ++frames[seed];
    EXPECT_EQ(f.x.size(), f.r.size());
    EXPECT_EQ(f.x.size(), f.ke.size());
    EXPECT_FALSE(f.x.empty());
    EXPECT_GE(angle, 0.0);
  }
  std::mutex mu;
  std::map<std::size_t, std::vector<TiltSample>> samples;
  std::map<std::size_t, int> frames;
};

/// Two seeds of the quick box, half filled (about 140 grains: half the pour) and tilted to
/// 6 deg: what is checked is the observer's plumbing, not the angles.
TiltRequest shortTilt(int threads) {
  return loadTiltCase(source("examples/quick-tilt.json"), {"/tilt/seeds=2", "/tilt/max_angle_deg=6", "/fill/height_m=0.015",
                                                          "/solver/threads=" + std::to_string(threads)});
}

}  // namespace

TEST(TiltObserver, SameCurvesWithAndWithoutAndEverySampleSeen) {
  NullProgress quiet;
  const CancelToken cancel;
  // Two threads: the seeds run side by side, so the observer is called from two threads.
  TiltRequest plain = shortTilt(2);
  const TiltResult a = runTilt(plain, quiet, cancel);
  TiltRequest watched = shortTilt(2);
  auto rec = std::make_shared<RecordingTilt>();
  watched.observer = rec;
  watched.frameInterval = 0.0;  // every probe
  const TiltResult b = runTilt(watched, quiet, cancel);
  ASSERT_EQ(a.seeds.size(), 2u);
  ASSERT_EQ(b.seeds.size(), 2u);
  for (std::size_t s = 0; s < 2; ++s) {
    expectSameCurve(a.seeds[s].curve, b.seeds[s].curve);
    EXPECT_EQ(a.seeds[s].steps, b.seeds[s].steps);
    // The observer saw every sample of this seed, in order, with the result's values.
    expectSameCurve(rec->samples[s], b.seeds[s].curve);
    EXPECT_GT(rec->frames[s], 0) << "seed " << s;
  }
}

TEST(TiltObserver, SeedBySeedReportsTheSeedIndexOfTheWholeRequest) {
  NullProgress quiet;
  const CancelToken cancel;
  TiltRequest req = shortTilt(1);
  auto rec = std::make_shared<RecordingTilt>();
  req.observer = rec;
  const TiltResult r = runTiltBySeed(req, quiet, cancel);
  ASSERT_EQ(r.seeds.size(), 2u);
  for (std::size_t s = 0; s < 2; ++s) expectSameCurve(rec->samples[s], r.seeds[s].curve);
}

namespace {
class RecordingRoll final : public RollObserver {
 public:
  void sample(double t, double phi, const RollSample& s) override {
    EXPECT_TRUE(sameBits(t, s.t));
    EXPECT_TRUE(sameBits(phi, s.phi));
    samples.push_back(s);
  }
  void frame(double phi, const RollFrame& f) override {
    EXPECT_TRUE(sameBits(phi, f.phi));
    EXPECT_EQ(f.x.size(), f.ke.size());
    frames.push_back(f.x.size());
  }
  std::vector<RollSample> samples;
  std::vector<std::size_t> frames;
};

void expectSameSeries(const RollSeries& a, const RollSeries& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    EXPECT_TRUE(sameBits(a.samples[k].t, b.samples[k].t)) << k;
    EXPECT_TRUE(sameBits(a.samples[k].phi, b.samples[k].phi)) << k;
    EXPECT_TRUE(sameBits(a.samples[k].rate, b.samples[k].rate)) << k;
    EXPECT_TRUE(sameBits(a.samples[k].cargoMoment, b.samples[k].cargoMoment)) << k;
    EXPECT_TRUE(sameBits(a.samples[k].cargoCom.x(), b.samples[k].cargoCom.x())) << k;
    EXPECT_TRUE(sameBits(a.samples[k].residual, b.samples[k].residual)) << k;
  }
  EXPECT_EQ(a.steps, b.steps);
}

void rollWithAndWithout(const std::vector<std::string>& sets, bool granular) {
  NullProgress quiet;
  const CancelToken cancel;
  const std::string path = source("examples/paper-barge/roll.json");
  const RollResult a = runRoll(loadRollCase(path, sets), quiet, cancel);
  RollRequest watched = loadRollCase(path, sets);
  auto rec = std::make_shared<RecordingRoll>();
  watched.run.observer = rec;
  watched.run.frameInterval = 0.0;
  const RollResult b = runRoll(watched, quiet, cancel);
  expectSameSeries(a.series, b.series);
  EXPECT_TRUE(sameBits(a.response.meanAmplitude, b.response.meanAmplitude));
  EXPECT_EQ(a.series.capsized, b.series.capsized);
  ASSERT_EQ(rec->samples.size(), b.series.samples.size());
  for (std::size_t k = 0; k < rec->samples.size(); ++k) {
    EXPECT_TRUE(sameBits(rec->samples[k].phi, b.series.samples[k].phi)) << k;
    EXPECT_TRUE(sameBits(rec->samples[k].t, b.series.samples[k].t)) << k;
  }
  ASSERT_FALSE(rec->frames.empty());
  if (granular) EXPECT_EQ(rec->frames.back(), b.particles);
  else EXPECT_EQ(rec->frames.back(), 0u);
}

}  // namespace

TEST(RollObserver, FrozenSameSeriesWithAndWithoutAndEverySampleSeen) {
  rollWithAndWithout({"/roll/duration_s=3"}, false);
}

TEST(RollObserver, GranularSameSeriesWithAndWithoutAndEverySampleSeen) {
  rollWithAndWithout({"/cargo/mode=granular", "/roll/duration_s=0.05",
                      "/particles/size/d_min_m=0.011", "/particles/size/d_max_m=0.013"},
                     true);
}
