// Linear-roll validation of the roll integrator (assess/roll.hpp) against analytic results,
// on the seed's box barge (roll.md section 7: B = 0.34, T = 0.11, KG = 0.11 m, L = 2 m,
// Delta = 74.8 kg, It = 1.422 kg m^2) with a wall-sided restoring callback written here
// (GZ = sin phi (GM + BM/2 tan^2 phi), exact for a box at constant displacement before bilge
// emergence at 32.9 deg), so this test does not depend on the hull hydrostatics.
//
// The hull callback is the hull-only part: the total Delta g GZ minus the frozen cargo's
// weight moment, which the integrator adds back; the cargo's inertia is likewise added by the
// integrator. A wrong inertia sum or a cargo-moment sign error moves the period by > 10 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "bulkshift/assess/roll.hpp"

using namespace bulkshift;
using namespace bulkshift::assess;
using core::kDegToRad;
using core::kPi;

namespace {

constexpr double kG = 9.81;
constexpr double kB = 0.34, kT = 0.11, kKG = 0.11, kL = 2.0, kRho = 1000.0;
const double kDelta = kRho * kL * kB * kT;                  // 74.8 kg
const double kBM = kB * kB / (12.0 * kT);                    // 0.0876 m
const double kGM = kT / 2.0 + kBM - kKG;                     // 0.0326 m
const double kK = kDelta * kG * kGM;                         // 23.9 N m/rad

double wallSidedGz(double phi) {
  const double t = std::tan(phi);
  return std::sin(phi) * (kGM + 0.5 * kBM * t * t);
}

/// A frozen cargo block of half the displacement, full beam, 0.122 m high from the keel
/// (roll.md 7.3): CoM 0.061 m above the keel, i.e. 0.049 m below O.
RigidCargo cargoBlock() {
  RigidCargo c;
  c.mass = 0.5 * kDelta;
  const double h = 0.122;
  c.com = {0.0, 0.5 * h - kT};
  c.inertia = c.mass * ((kB * kB + h * h) / 12.0 + c.com.squaredNorm());
  return c;
}

struct Barge {
  HullRoll hull;
  RigidCargo cargo = cargoBlock();
  double It = 1.422;
  Barge() {
    hull.addedInertia = 0.38;
    hull.inertia = It - hull.addedInertia - cargo.inertia;
    const RigidCargo c = cargo;
    hull.restoring = [c](double p) { return kDelta * kG * wallSidedGz(p) + c.weightMoment(p, kG); };
  }
};

/// Times of the upward zero crossings of phi (linear interpolation between samples).
std::vector<double> upCrossings(const RollSeries& s, double level = 0.0) {
  std::vector<double> t;
  for (std::size_t k = 1; k < s.samples.size(); ++k) {
    const auto& a = s.samples[k - 1];
    const auto& b = s.samples[k];
    if (a.phi < level && b.phi >= level) t.push_back(a.t + (level - a.phi) / (b.phi - a.phi) * (b.t - a.t));
  }
  return t;
}

/// Local maxima of phi (parabolic refinement through three samples).
std::vector<double> maxima(const RollSeries& s) {
  std::vector<double> m;
  for (std::size_t k = 1; k + 1 < s.samples.size(); ++k) {
    const double a = s.samples[k - 1].phi, b = s.samples[k].phi, c = s.samples[k + 1].phi;
    if (b > a && b >= c && b > 0) {
      const double den = a - 2 * b + c;
      const double d = den < 0 ? 0.5 * (a - c) / den : 0.0;
      m.push_back(b - 0.25 * (a - c) * d);
    }
  }
  return m;
}

}  // namespace

TEST(RollLinear, FreeDecayPeriod) {
  const Barge b;
  RollRunSettings set;
  set.duration = 20.0;
  set.phi0 = 1.0 * kDegToRad;
  set.sampleInterval = 0.001;
  NullProgress np;
  const RollSeries s = simulateRoll(b.hull, Excitation{}, b.cargo, nullptr, set, np, CancelToken{}, kG);
  const auto t = upCrossings(s);
  ASSERT_GE(t.size(), 10u);
  const double period = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  const double expected = 2.0 * kPi * std::sqrt(b.It / kK);
  // 0.5 %: the figure. Known deviations are far below it: the wall-sided hardening
  // at 1 deg shifts the frequency by (3/8) c a^2 = 1.4e-4 (c = BM/(2 GM) - 1/6), the
  // velocity-Verlet phase error (w dt)^2/24 ~ 1e-7 at dt = T/2000.
  EXPECT_NEAR(period / expected, 1.0, 0.005) << "period " << period << " s, expected " << expected;
  std::printf("free decay: period %.6f s, analytic %.6f s, ratio - 1 = %.2e\n", period, expected, period / expected - 1);
  // No damping, no waves: the ledger must close to the integrator's accuracy.
  EXPECT_LT(s.energyResidualFraction, 1e-5);
}

// A sample interval longer than the run samples the run once at each end, the same run as a
// plain one (its end state): 1e30 s used to overflow the conversion to a step count (UB).
TEST(RollLinear, ASampleIntervalLongerThanTheRunKeepsItsEnds) {
  const Barge b;
  RollRunSettings set;
  set.duration = 2.0;
  set.phi0 = 1.0 * kDegToRad;
  set.sampleInterval = 0.001;
  NullProgress np;
  const RollSeries fine = simulateRoll(b.hull, Excitation{}, b.cargo, nullptr, set, np, CancelToken{}, kG);
  set.sampleInterval = 1e30;
  const RollSeries coarse = simulateRoll(b.hull, Excitation{}, b.cargo, nullptr, set, np, CancelToken{}, kG);
  ASSERT_GE(coarse.samples.size(), 1u);
  ASSERT_LE(coarse.samples.size(), 2u);
  EXPECT_EQ(coarse.samples.front().phi, fine.samples.front().phi);
  EXPECT_EQ(coarse.steps, fine.steps);
}

TEST(RollLinear, LogarithmicDecrementFromB1) {
  Barge b;
  const double zeta = 0.02;
  b.hull.b1 = dampingFromRatio(zeta, kK, b.It);
  RollRunSettings set;
  set.duration = 20.0;
  set.phi0 = 2.0 * kDegToRad;
  set.sampleInterval = 0.001;
  NullProgress np;
  const RollSeries s = simulateRoll(b.hull, Excitation{}, b.cargo, nullptr, set, np, CancelToken{}, kG);
  const auto m = maxima(s);
  ASSERT_GE(m.size(), 11u);
  const int n = 10;
  const double delta = std::log(m[0] / m[n]) / n;
  const double expected = 2.0 * kPi * zeta / std::sqrt(1.0 - zeta * zeta);
  // 2 %: the figure. The hardening GZ changes the energy per amplitude by
  // O(c a^2) ~ 1e-3 at 2 deg; the parabolic peak estimate errs by < 1e-5.
  EXPECT_NEAR(delta / expected, 1.0, 0.02) << "decrement " << delta << ", expected " << expected;
  std::printf("log decrement: %.6f, analytic %.6f, ratio - 1 = %.2e\n", delta, expected, delta / expected - 1);
  // Damping work is in the ledger: the residual stays small against the initial energy.
  EXPECT_LT(s.energyResidualFraction, 1e-4);
}

TEST(RollLinear, ForcedSteadyAmplitude) {
  Barge b;
  const double zeta = 0.05;
  b.hull.b1 = dampingFromRatio(zeta, kK, b.It);
  const double wn = std::sqrt(kK / b.It);
  for (const double ratio : {0.7, 1.0, 1.3}) {
    Excitation x;
    x.omega = ratio * wn;
    x.displacement = kDelta;
    x.gm = kGM;
    x.r = 1.0;
    x.gravity = kG;
    // Pick A so that the linear steady amplitude is 1 deg (keeps the hardening below 2e-4).
    const double k = x.omega * x.omega / kG;
    const double h = 1.0 / std::sqrt(std::pow(kK - b.It * x.omega * x.omega, 2) + std::pow(b.hull.b1 * x.omega, 2));
    x.amplitude = 1.0 * kDegToRad / (h * kDelta * kG * kGM * k);
    const double expected = x.momentAmplitude() * h;
    RollRunSettings set;
    // The transient decays as exp(-zeta wn t): below 1e-4 of its start after 9.2 / (zeta wn) = 45 s.
    set.duration = 60.0;
    set.sampleInterval = 0.002;
    NullProgress np;
    const RollSeries s = simulateRoll(b.hull, x, b.cargo, nullptr, set, np, CancelToken{}, kG);
    const RollResponse r = analyseResponse(s, x.omega);
    // 1 %: the figure. Expected deviations: hardening (3/8) c a^2 amplified by at most
    // 1/(2 zeta) at resonance (1.4e-3), sampling of the extrema (w ds)^2/8 ~ 1e-5.
    EXPECT_NEAR(r.meanAmplitude / expected, 1.0, 0.01) << "w/wn " << ratio;
    std::printf("forced w/wn %.1f: amplitude %.6f deg, analytic %.6f deg, ratio - 1 = %.2e, residual %.1e\n", ratio,
                r.meanAmplitude / kDegToRad, expected / kDegToRad, r.meanAmplitude / expected - 1, s.energyResidualFraction);
    ASSERT_FALSE(r.peaks.empty());
    // The dominant frequency is the wave's, to a tenth of the spectral resolution w/10.
    EXPECT_NEAR(r.peaks[0].omega / x.omega, 1.0, 0.01) << "w/wn " << ratio;
    EXPECT_NEAR(r.bias, 0.0, 1e-3 * r.meanAmplitude);
    EXPECT_FALSE(s.capsized);
    // Wave work against damping and storage: the ledger closes to < 1e-3 of the work put in.
    EXPECT_LT(s.energyResidualFraction, 1e-3) << "w/wn " << ratio;
  }
}

TEST(RollLinear, CapsizeStopsAtTheLimitAngle) {
  Barge b;
  RollRunSettings set;
  set.duration = 10.0;
  set.limitAngle = 20.0 * kDegToRad;
  set.rate0 = 3.0;  // rad/s: far more kinetic energy than V(20 deg)
  NullProgress np;
  const RollSeries s = simulateRoll(b.hull, Excitation{}, b.cargo, nullptr, set, np, CancelToken{}, kG);
  ASSERT_TRUE(s.capsized);
  EXPECT_GT(std::abs(s.capsizeAngle), set.limitAngle);
  EXPECT_LT(std::abs(s.capsizeAngle), set.limitAngle + 3.0 * s.timeStep);
  // phi ~ rate0 t for the first tenth of a second: 20 deg takes about 0.12 s.
  EXPECT_GT(s.capsizeTime, 0.1);
  EXPECT_LT(s.capsizeTime, 0.2);
  EXPECT_LT(s.minEnergyMargin, 0.0);
  EXPECT_GE(s.energyMarginNegativeTime, 0.0);
}

TEST(RollLinear, EnergyMarginMatchesTheAnalyticBarrier) {
  // Free roll from rest at 10 deg, limit 30 deg, no damping: e(0) = (V(30) - V(10)) / V(30),
  // with V from the wall-sided GZ in closed form: Delta g (GM (1 - cos) + BM/2 (1/cos + cos - 2)).
  Barge b;
  RollRunSettings set;
  set.duration = 0.01;
  set.phi0 = 10.0 * kDegToRad;
  set.limitAngle = 30.0 * kDegToRad;
  NullProgress np;
  const RollSeries s = simulateRoll(b.hull, Excitation{}, b.cargo, nullptr, set, np, CancelToken{}, kG);
  auto V = [](double p) {
    const double c = std::cos(p);
    return kDelta * kG * (kGM * (1 - c) + 0.5 * kBM * (1 / c + c - 2));
  };
  const double expected = (V(30 * kDegToRad) - V(10 * kDegToRad)) / V(30 * kDegToRad);
  EXPECT_NEAR(s.samples.front().energyMargin, expected, 1e-6);
}

TEST(RollSpectrum, TwoToneFrequenciesAndAmplitudes) {
  const double dt = 0.01;
  std::vector<double> x;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * dt;
    x.push_back(0.3 + 0.5 * std::cos(4.4 * t + 0.3) + 0.1 * std::sin(1.7 * t));
  }
  const auto p = spectrumPeaks(x, dt, 3, 0.1);
  ASSERT_GE(p.size(), 2u);
  // Resolution 2 pi / 30 s = 0.21 rad/s; interpolated peaks to a few % of a bin.
  EXPECT_NEAR(p[0].omega, 4.4, 0.02);
  EXPECT_NEAR(p[1].omega, 1.7, 0.02);
  // Hann amplitude with log-parabolic interpolation: scalloping below 1 %.
  EXPECT_NEAR(p[0].amplitude, 0.5, 0.01);
  EXPECT_NEAR(p[1].amplitude, 0.1, 0.003);
}

TEST(RollMargins, ResidualStabilityHeelOnWallSidedBox) {
  // A transverse shift d_x of the cargo: Delta GZ(phi) = -m d_x cos(phi), i.e.
  // tan(phi) (GM + BM/2 tan^2 phi) = -(m/Delta) d_x, solved here by Newton in tan(phi).
  const RigidCargo c = cargoBlock();
  const RestoringMoment total = [](double p) { return kDelta * kG * wallSidedGz(p); };
  const double dx = -0.02;
  const ResidualStability r = residualStability(total, kDelta, c.mass, {dx, 0.0}, 32.0 * kDegToRad, 50.0, kG);
  double u = 0.1;
  const double rhs = -(c.mass / kDelta) * dx;
  for (int k = 0; k < 50; ++k) u -= (u * (kGM + 0.5 * kBM * u * u) - rhs) / (kGM + 1.5 * kBM * u * u);
  ASSERT_TRUE(r.found);
  EXPECT_GT(r.heel, 0.0);  // cargo to -x heels to +phi (the +x side rises)
  EXPECT_NEAR(r.heel, std::atan(u), 1e-6);
  // Residual area to 32 deg (the limit; GZ - lambda still rising) in closed form.
  auto V = [](double p) {
    const double cc = std::cos(p);
    return kGM * (1 - cc) + 0.5 * kBM * (1 / cc + cc - 2);
  };
  const double lamInt = rhs * (std::sin(32 * kDegToRad) - std::sin(r.heel));
  const double area = V(32 * kDegToRad) - V(r.heel) - lamInt;
  EXPECT_NEAR(r.residualArea, area, 1e-6 * area);
  EXPECT_NEAR(r.areaTo, 32 * kDegToRad, 1e-9);
  EXPECT_DOUBLE_EQ(r.requiredArea, 0.075 / 50.0);
}

TEST(RollMargins, CriticalAmplitudeBisectsToTolerance) {
  CriticalAmplitudeSpec spec;
  spec.aMin = 0.005;
  spec.aMax = 0.1;
  spec.scanPoints = 6;
  spec.tolerance = 1e-4;
  spec.phases = {0.0, 1.0};
  // A phase-dependent threshold: the minimum over the phases must come out.
  auto caps = [](double a, double ph) { return a > (ph == 0.0 ? 0.0417 : 0.0333); };
  NullProgress np;
  const CriticalAmplitude c = criticalAmplitude(4.4, caps, spec, np, CancelToken{});
  ASSERT_TRUE(c.found);
  EXPECT_GT(c.amplitude, 0.0333);
  EXPECT_LT(c.amplitude, 0.0333 + spec.tolerance);
  EXPECT_LT(c.lowerBound, 0.0333 + 1e-12);
  const CriticalAmplitude none = criticalAmplitude(4.4, [](double, double) { return false; }, spec, np, CancelToken{});
  EXPECT_FALSE(none.found);
}

// A tolerance finer than the doubles between the bracket's ends (1e-20 m at 0.03 m, where
// they are 3.5e-18 m apart) once looped for ever, a full run each turn: the bisection now
// stops where lo and hi are adjacent doubles. It cannot take more than the 64-odd halvings
// of a double's bits; the callback throws past 200 runs so that a regression fails instead
// of hanging.
TEST(RollMargins, CriticalAmplitudeStopsAtTheResolutionOfADouble) {
  CriticalAmplitudeSpec spec;
  spec.aMin = 0.005;
  spec.aMax = 0.1;
  spec.scanPoints = 6;
  spec.tolerance = 1e-20;
  int runs = 0;
  auto caps = [&runs](double a, double) {
    if (++runs > 200) throw std::runtime_error("the bisection does not end");
    return a > 0.0333;
  };
  NullProgress np;
  const CriticalAmplitude c = criticalAmplitude(4.4, caps, spec, np, CancelToken{});
  ASSERT_TRUE(c.found);
  EXPECT_EQ(c.amplitude, std::nextafter(c.lowerBound, 1.0)) << "adjacent doubles";
  EXPECT_GT(c.amplitude, 0.0333);
  EXPECT_LE(c.lowerBound, 0.0333);
  EXPECT_LT(runs, 80);
}

// ---- cargo flow per half-cycle (roll_analysis.cpp: halfCycles, cargoFlow) -------------------
// A synthetic series with known answers: phi = a_k sin(w t) over half-cycle k (a_k growing
// from 20 to 40 deg and falling back), sampled every 0.01 s as a run is; the cargo CoM across
// the hold is (i) an elastic give, c sin(phi), which a heel loads and the upright unloads, and
// (ii) permanent steps of known size placed at the crest of chosen half-cycles.
namespace {

struct SyntheticFlow {
  RollSeries series;
  std::vector<double> amplitudes;  // rad, per half-cycle
  std::vector<double> steps;       // m, the permanent step in each half-cycle (0: none)
};

SyntheticFlow syntheticFlow(double elastic) {
  SyntheticFlow f;
  const double w = 4.5, half = kPi / w, dt = 0.01;
  const int n = 16;
  for (int k = 0; k < n; ++k) {
    const double up = k < n / 2 ? k : n - 1 - k;  // 0..7..0
    f.amplitudes.push_back((20.0 + 20.0 * up / 7.0) * kDegToRad);
    f.steps.push_back(k == 6 ? 1.0e-3 : k == 7 ? -2.5e-3 : k == 9 ? 0.2e-3 : k == 10 ? -0.4e-3 : 0.0);
  }
  double permanent = 0.0;
  int nextStep = 0;
  // Starts a quarter period before the first crossing (phi < 0, rising): the part before the
  // first crossing is not a half-cycle.
  for (double t = -0.5 * half; t < n * half; t += dt) {
    const int k = t < 0.0 ? -1 : static_cast<int>(t / half);
    const double a = k < 0 ? f.amplitudes[0] : f.amplitudes[static_cast<std::size_t>(std::min(k, n - 1))];
    const double phi = a * std::sin(w * t);
    // The step of half-cycle k is taken at its crest (t = (k + 1/2) half).
    while (nextStep < n && t >= (nextStep + 0.5) * half) permanent += f.steps[static_cast<std::size_t>(nextStep++)];
    RollSample q;
    q.t = t + 0.5 * half;  // series time from 0
    q.phi = phi;
    q.cargoCom = {permanent - elastic * std::sin(phi), -0.05};
    q.movingFraction = 0.0;
    f.series.samples.push_back(q);
  }
  return f;
}

}  // namespace

TEST(RollFlow, HalfCyclesAreTheExcursionsBetweenUprightInstants) {
  const SyntheticFlow f = syntheticFlow(0.0);
  const auto h = halfCycles(f.series);
  // 16 half-cycles of pi/w; the series ends just before the 17th crossing.
  ASSERT_EQ(h.size(), 15u);
  const double half = kPi / 4.5;
  // The instant of a crossing, interpolated linearly between the samples around it: the sine's
  // curvature vanishes at its zeros, leaving its cubic term, (w dt)^3 / 6 / w = 3.4e-6 s at
  // most; and the synthetic amplitude changes there, so the two samples lie on sines of
  // amplitudes a and a' and the instant is off by up to dt |a' - a| / (a + a') more (6.7e-4 s
  // at most here).
  auto crossingError = [&](std::size_t k) {
    const double a = f.amplitudes[k], b = f.amplitudes[std::min(k + 1, f.amplitudes.size() - 1)];
    return 3.5e-6 + 0.01 * std::abs(b - a) / (a + b);
  };
  for (std::size_t k = 0; k < h.size(); ++k) {
    const double kk = static_cast<double>(k);
    EXPECT_NEAR(h[k].start, (kk + 0.5) * half, k ? crossingError(k - 1) : 3.5e-6) << k;
    EXPECT_NEAR(h[k].end, (kk + 1.5) * half, crossingError(k)) << k;
    // The peak is the sample nearest the crest: within (w dt / 2)^2 / 2 = 2.5e-4 of the amplitude.
    EXPECT_NEAR(std::abs(h[k].peak), f.amplitudes[k], 2.6e-4 * f.amplitudes[k]) << k;
    EXPECT_EQ(h[k].peak > 0.0, k % 2 == 0) << k;
    // The permanent steps come out exactly (the CoM is constant but for them).
    EXPECT_DOUBLE_EQ(h[k].shift, f.steps[k]) << k;
  }
  // With a threshold of 0.3 mm (0.1 d of 3 mm grains): half-cycles 6 (1 mm at 37 deg), 7
  // (-2.5 mm at 40 deg) and 10 (-0.4 mm at 31 deg) flow; 9 (0.2 mm) does not.
  const CargoFlow c = cargoFlow(h, 0.3e-3);
  EXPECT_EQ(c.halfCycles, 15);
  EXPECT_EQ(c.flowing, 3);
  ASSERT_TRUE(c.onsetRoll.has_value());
  EXPECT_NEAR(*c.onsetRoll, f.amplitudes[10], 2.6e-4 * f.amplitudes[10]);
  ASSERT_TRUE(c.heldToRoll.has_value());  // half-cycle 8, at 40 deg again, held
  EXPECT_NEAR(*c.heldToRoll, f.amplitudes[8], 2.6e-4 * f.amplitudes[8]);
  EXPECT_DOUBLE_EQ(c.largestShift, -2.5e-3);
  EXPECT_LT(c.largestShiftPeak, 0.0);  // half-cycle 7 is to the negative side
  // Above every step, nothing flows.
  const CargoFlow none = cargoFlow(h, 3e-3);
  EXPECT_EQ(none.flowing, 0);
  EXPECT_FALSE(none.onsetRoll.has_value());
}

TEST(RollFlow, AnElasticGiveIsNotFlow) {
  // A reversible CoM motion of 2 mm at 40 deg (c = 3.1 mm), seven times the threshold, taken
  // at the upright instants: the sample nearest a crossing is within w dt / 2 = 0.0225 rad x
  // a_k of phi = 0, so at most c x 0.0225 x 0.70 x 2 = 0.1 mm of it shows in a half-cycle.
  const SyntheticFlow f = syntheticFlow(3.1e-3);
  const auto h = halfCycles(f.series);
  ASSERT_EQ(h.size(), 15u);
  for (std::size_t k = 0; k < h.size(); ++k) EXPECT_NEAR(h[k].shift, f.steps[k], 0.1e-3) << k;
  const CargoFlow c = cargoFlow(h, 0.3e-3);
  EXPECT_EQ(c.flowing, 3);
  // Taken at the crests instead, the same give would read as 4 mm of flow each half-cycle.
}

// The cargo's net shift (RollResponse::comShift) is its CoM averaged over the last whole wave
// period, not the CoM at the last instant. Synthetic series: phi = 20 deg sin(w t), w = 4.4
// rad/s, sampled every 0.01 s as a run is, for 20 s; the cargo CoM across the hold takes a
// permanent step D = -1.2 mm at 5 s and swings by c = 1 mm about it at the roll frequency, at
// a phase of its own (the barge's bed swings by about 2 mm peak to peak at 20 deg:
// docs/roll.md, "The cargo's net shift").
TEST(RollResponse, NetShiftIsTheCoMOverTheLastPeriodNotAnInstant) {
  const double w = 4.4, dt = 0.01, a = 20.0 * kDegToRad, c = 1.0e-3, D = -1.2e-3, y0 = -0.05;
  auto series = [&](double tEnd) {
    RollSeries s;
    for (int k = 0; k * dt <= tEnd + 1e-9; ++k) {
      const double t = k * dt;
      RollSample q;
      q.t = t;
      q.phi = a * std::sin(w * t);
      q.cargoCom = {(t >= 5.0 ? D : 0.0) + c * std::sin(w * t + 0.7) - c * std::sin(0.7), y0};
      s.samples.push_back(q);
    }
    s.maxAbsRoll = a;
    return s;
  };
  const RollSeries s = series(20.0);
  const RollResponse r = analyseResponse(s, w, SteadyStateRule{});
  const double period = 2.0 * kPi / w;
  // The interval is the samples within the last period: it starts at the first sample at or
  // after tEnd - P.
  EXPECT_GE(r.comShiftFrom, 20.0 - period - 1e-9);
  EXPECT_LT(r.comShiftFrom, 20.0 - period + dt);
  // The mean of the swing over an interval within dt of its period is within c dt / P
  // (7.0e-6 m) of zero, and the trapezoid rule adds c (w dt)^2 / 12 (1.6e-7 m): 1e-5 m.
  EXPECT_NEAR(r.comShift.x(), D - c * std::sin(0.7), 1e-5);
  EXPECT_NEAR(r.comShift.y(), 0.0, 1e-15);
  // The swing's peak to peak is 2c; sampling misses a crest by at most w dt in phase,
  // c (w dt)^2 / 2 = 1e-6 m at each end: 2.5e-6 m.
  EXPECT_NEAR(r.comSwing.x(), 2.0 * c, 2.5e-6);
  EXPECT_NEAR(r.comSwing.y(), 0.0, 1e-15);
  // The instant at the end would be off the net shift by c sin(w 20 + 0.7) (0.67 mm here):
  // the measure the test guards against.
  const double instant = s.samples.back().cargoCom.x() - s.samples.front().cargoCom.x();
  EXPECT_GT(std::abs(instant - (D - c * std::sin(0.7))), 0.5 * c);
  // A run shorter than a period has no period to average over: the end minus the start, and
  // the interval is the end alone.
  const RollSeries shortRun = series(1.0);
  const RollResponse rs = analyseResponse(shortRun, w, SteadyStateRule{});
  EXPECT_DOUBLE_EQ(rs.comShiftFrom, shortRun.samples.back().t);
  EXPECT_DOUBLE_EQ(rs.comShift.x(), shortRun.samples.back().cargoCom.x() - shortRun.samples.front().cargoCom.x());
}
