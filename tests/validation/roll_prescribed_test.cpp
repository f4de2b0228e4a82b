// A prescribed roll of the hold (assess/roll.hpp, PrescribedRoll; docs/roll.md, "Prescribed
// roll"): the law and its derivatives, the moment an immovable cargo puts on a driven hull
// against the rigid body's, and the energy a driven, flowing cargo takes from the drive. The
// small hold of roll_coupled_test.cpp (0.12 m x 0.08 m, about 150 soft 5 mm grains, E = 1 MPa,
// dt ~ 2e-5 s). Runtime about 20 s on one core.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bulkshift/assess/roll.hpp"
#include "small_hold.hpp"

using namespace bulkshift;
using namespace bulkshift::assess;
using core::kDegToRad;
using core::kPi;
using core::Vec2;

namespace {

constexpr double kG = validation::kSmallHoldG;

/// The hull plays no part in a prescribed roll; simulateRoll still wants a restoring moment.
HullRoll anyHull() {
  HullRoll h;
  h.inertia = 1.0;
  h.restoring = [](double p) { return 100.0 * p; };
  return h;
}

/// The small hold filled with grains of friction mu and rolling resistance mu_r (cargo mass
/// 50 kg), driven from upright to `amplitudeDeg` at 3.5 rad/s with a ramp of one period.
struct Driven {
  GranularCargo cargo;
  RigidCargo rigid;
  RollRunSettings set;
  RollSeries series;
};
Driven drive(double friction, double rolling, double amplitudeDeg, double duration, double sampleInterval) {
  NullProgress np;
  CancelToken cancel;
  Driven d;
  d.cargo.fill(validation::smallHoldWorld(friction, rolling), validation::smallHoldFill(), 50.0, 2.0, np, cancel);
  d.rigid = d.cargo.rigidEquivalent();
  d.set.prescribed.omega = 3.5;
  d.set.prescribed.amplitude = amplitudeDeg * kDegToRad;
  d.set.prescribed.rampTime = 2.0 * kPi / 3.5;
  d.set.duration = duration;
  d.set.sampleInterval = sampleInterval;
  d.series = simulateRoll(anyHull(), Excitation{}, d.rigid, &d.cargo, d.set, np, cancel, kG);
  return d;
}

}  // namespace

// phi, phi' and phi'' of the law against central differences of phi itself, across the
// ramp, its end and the growth after it. With h = 1e-4 s the differences err by h^2/6 phi'''
// and h^2/12 phi'''' (phi''' ~ Phi w^3 ~ 60 rad/s^3 here: ~1e-7 rad/s and ~1e-5 rad/s^2, plus
// rounding eps phi / h^2 ~ 1e-8): 1e-5 rad/s and 1e-3 rad/s^2 bound them by 10x and more,
// on values of about 2 rad/s and 8 rad/s^2.
TEST(PrescribedRoll, RateAndAccelerationAreTheLawsDerivatives) {
  PrescribedRoll p;
  p.omega = 4.5;
  p.amplitude = 30.0 * kDegToRad;
  p.rampTime = 2.0 * 2.0 * kPi / p.omega;  // two periods
  p.growthPerPeriod = 1.0 * kDegToRad;
  const double h = 1e-4;
  double maxRateErr = 0.0, maxAccelErr = 0.0;
  for (double t = 0.0; t < 6.0; t += 0.0137) {
    double f, r, a, fm, fp, dum;
    p.at(t, f, r, a);
    p.at(t - h, fm, dum, dum);
    p.at(t + h, fp, dum, dum);
    if (t < h) continue;  // the law is defined from t = 0
    maxRateErr = std::max(maxRateErr, std::abs(r - (fp - fm) / (2 * h)));
    maxAccelErr = std::max(maxAccelErr, std::abs(a - (fp - 2 * f + fm) / (h * h)));
  }
  EXPECT_LT(maxRateErr, 1e-5);
  EXPECT_LT(maxAccelErr, 1e-3);
  // From rest, upright.
  double f0, r0, a0;
  p.at(0.0, f0, r0, a0);
  EXPECT_EQ(f0, 0.0);
  EXPECT_EQ(r0, 0.0);
  // The amplitude after the ramp: amplitude + growth per period (envelope, exactly).
  double e, e1, e2;
  p.envelope(p.rampTime + 3.0 * 2.0 * kPi / p.omega, e, e1, e2);
  EXPECT_NEAR(e, 33.0 * kDegToRad, 1e-12);
  // phi' is continuous where the ramp ends (left and right limits).
  double dl, dr, aa;
  p.at(p.rampTime - 1e-9, f0, dl, aa);
  p.at(p.rampTime + 1e-9, f0, dr, aa);
  EXPECT_NEAR(dl, dr, 1e-6);
}

// A cargo that cannot move (mu = 5, mu_r = 1, rolled to 6 deg, as the frozen limit of
// roll_coupled_test.cpp) puts on the driven hull the rigid body's moment about O: its weight
// at the heeled CoM minus I_c phi'' (the hull feels the cargo resist the acceleration). The
// bed's elastic response rides on it at ~1e3 rad/s; over the run after the ramp its
// RMS must stay within 1 % of the rigid moment's largest value (measured: 0.1 %; the bed's
// give of ~1e-5 m against lever arms of ~5e-2 m is 0.02 %, the elastic ringing the rest). The hold must follow the
// law exactly: the hull equation is not solved.
TEST(PrescribedRoll, AnImmovableCargoPutsTheRigidMomentOnTheHull) {
  const Driven d = drive(5.0, 1.0, 6.0, 4.0, 0.002);
  const RollSeries& s = d.series;
  const RigidCargo& rigid = d.rigid;
  const RollRunSettings& set = d.set;
  ASSERT_GT(s.samples.size(), 1000u);
  double sum2 = 0.0, largest = 0.0, inertial2 = 0.0;
  int n = 0;
  for (const auto& q : s.samples) {
    double f, r, a;
    set.prescribed.at(q.t, f, r, a);
    ASSERT_EQ(q.phi, f) << "t = " << q.t;
    ASSERT_EQ(q.rate, r) << "t = " << q.t;
    if (q.t < set.prescribed.rampTime) continue;
    const double m = rigid.weightMoment(q.phi, kG) - rigid.inertia * q.accel;
    sum2 += (q.cargoMoment - m) * (q.cargoMoment - m);
    inertial2 += (rigid.inertia * q.accel) * (rigid.inertia * q.accel);
    largest = std::max(largest, std::abs(m));
    ++n;
  }
  const double rms = std::sqrt(sum2 / n), inertial = std::sqrt(inertial2 / n);
  std::printf("immovable, driven: RMS |M_cargo - M_rigid| = %.4g N m = %.3f %% of the largest %.4g N m (the I_c phi'' "
              "term alone: RMS %.3f %%); CoM moved %.2e m\n",
              rms, 100 * rms / largest, largest, 100 * inertial / largest,
              (s.samples.back().cargoCom - s.samples.front().cargoCom).norm());
  EXPECT_LT(rms, 0.01 * largest);
  // The check must see the inertial term: leaving it out (or its sign wrong) must fail.
  EXPECT_GT(inertial, 3.0 * 0.01 * largest);
  EXPECT_LT((s.samples.back().cargoCom - s.samples.front().cargoCom).norm(), 5e-5);
  EXPECT_FALSE(s.capsized);
}

// A mobile cargo (mu = 0.3, no rolling resistance) driven to 25 deg flows (its CoM moves
// across the hold from one upright instant to the next by more than a tenth of a grain), and
// what the drive puts in is what the cargo keeps and dissipates: the residual of
// drive work = cargo energy change + contact dissipation stays within 0.5 % of the drive's
// gross work (the coupled run's bound, docs/roll.md), while the grains dissipate more than
// 1 % of it (so the balance is tested on a flowing bed, not a rigid one).
TEST(PrescribedRoll, TheDriveWorkIsWhatTheFlowingCargoKeepsAndDissipates) {
  const Driven d = drive(0.3, 0.0, 25.0, 6.0, 0.01);
  const RollSeries& s = d.series;
  const auto& last = s.samples.back();
  const CargoFlow flow = cargoFlow(halfCycles(s), 0.1 * d.cargo.model->dMean);
  std::printf("driven to 25 deg: drive work %.4f J (gross %.4f J), contact dissipation %.4f J, max |residual| %.3e J = "
              "%.4f %%; %d of %d half-cycles flowed, the largest %.2f mm\n",
              last.waveWork, s.energyInput, last.contactDissipation, s.maxAbsResidual, 100 * s.energyResidualFraction,
              flow.flowing, flow.halfCycles, 1e3 * flow.largestShift);
  EXPECT_GT(flow.flowing, 0);
  EXPECT_GT(last.contactDissipation, 0.01 * s.energyInput);
  EXPECT_LT(s.energyResidualFraction, 0.005);
  EXPECT_EQ(last.hullEnergy, 0.0);
  EXPECT_EQ(last.dampingDissipation, 0.0);
}
