// A rotating container carries a particle resting on its floor (the tilting table at the
// contact level): the wall velocity at the contact point (StepInputs.pose.angularVelocity
// about the pivot) must drive the tangential spring and the rolling spring (relative rotation
// omega - omega_container), so that a particle held by friction and rolling resistance
// moves with the floor.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bulkshift/core/model.hpp"
#include "bulkshift/core/step.hpp"
#include "validation_util.hpp"

using namespace bulkshift::core;
namespace bv = bulkshift::validation;

namespace {

struct RideResult {
  double travelled, slip, expectedTravel, spin, omega, residual, workWalls, wallWorkExpected, coupleWork;
};

// Floor from x = -0.2 to 0.2 m, pivot at the origin; a 10 mm disc rests on it at x = 0.1 m
// (E = 1e7 Pa, e = 0.5, mu = 0.5). After 0.2 s at rest the container turns counter-clockwise
// at 0.05 rad/s for 5 degrees (1.75 s). muR > 0: EPSD rolling resistance; lock: rotation
// locked (I = 1e12 m r^2).
RideResult ride(double muR, bool lock) {
  const double d = 0.01, r = 0.5 * d, omega = 0.05, angleEnd = 5.0 * kDegToRad, x0 = 0.1;
  WorldSpec w = bv::singleDiscWorld(0.5, muR, -0.2, 0.2);
  w.container.pivot = {0.0, 0.0};
  w.contact.rolling = muR > 0.0 ? RollingLaw::Epsd : RollingLaw::None;
  w.particles.inertia = Inertia::Disc;
  w.particles.size.dMin = w.particles.size.dMax = d;
  w.solver.impactSpeed = 0.1;
  auto m = compile(w);
  const MassProps mp = m->massOf(r, 0);
  const MaterialSpec& mat = w.materials[0];
  const double eStar = bv::effectiveModulus(mat.youngsModulus, mat.poissonRatio, mat.youngsModulus, mat.poissonRatio);
  const double xi = bv::hertzStaticOverlap(eStar, r, mp.mass * 9.81);
  State s;
  s.addParticle(r, mp.mass, lock ? 1e12 * mp.inertia : mp.inertia, 0, x0, r - xi);
  auto ws = makeWorkspace(*m);
  StepInputs in;
  in.gravity = w.gravity;
  while (s.time < 0.2) step(*m, s, *ws, in);
  resetEnergyLedger(*m, s, *ws);
  const Vec2 pv = w.container.pivot;
  const Vec2 world0{s.x[0], s.y[0]};
  const Vec2 local0 = s.container.toLocal(world0, pv);
  const double tStart = s.time;
  const double pe0 = -mp.mass * w.gravity.dot(world0);
  while (in.pose.angle < angleEnd) {
    in.pose.angle = omega * (s.time + m->dt - tStart);
    in.pose.angularVelocity = omega;
    step(*m, s, *ws, in);
  }
  const Vec2 world1{s.x[0], s.y[0]};
  const Vec2 local1 = s.container.toLocal(world1, pv);
  const Energies e = energies(*m, s, *ws);
  RideResult res;
  res.travelled = (world1 - world0).norm();
  res.expectedTravel = 2.0 * x0 * std::sin(0.5 * in.pose.angle);  // chord of the arc
  res.slip = std::abs(local1.x() - local0.x());
  res.spin = s.omega[0];
  res.omega = omega;
  res.residual = e.residual;
  res.workWalls = s.energy.workWalls;
  res.wallWorkExpected = (-mp.mass * w.gravity.dot(world1) - pe0) + e.kinetic;
  // Work of the floor's rolling couple on the disc turning with it: the couple holding the
  // disc is M_r = -(r - xi/2) m g sin(phi), so its work over the tilt is
  // -(r - xi/2) m g (1 - cos phi).
  res.coupleWork = muR > 0.0 ? -(r - 0.5 * xi) * mp.mass * 9.81 * (1.0 - std::cos(in.pose.angle)) : 0.0;
  std::printf("ride mu_r=%.1f%s: travelled %.4e m (chord %.4e), slip %.3e m (%.2e), spin %.4f rad/s; wall work "
              "%.5e J (m g dh + KE %.5e), ledger residual %+.3e J (%+.2e of wall work; couple work %+.3e J)\n",
              muR, lock ? " locked" : "", res.travelled, res.expectedTravel, res.slip, res.slip / res.travelled,
              res.spin, res.workWalls, res.wallWorkExpected, res.residual, res.residual / res.workWalls, res.coupleWork);
  return res;
}

}  // namespace

// The disc rides up on an arc of 8.7 mm while the floor under it tilts to 5 deg (tan 5 =
// 0.087, below mu = 0.5 and mu_r = 0.3, so it must neither slide nor roll).
// Slip = displacement of the disc in the container frame along the floor, against the
// distance travelled in the world. Bound 1 %: a held disc moves relative to the floor only by
// the change of its spring deflections (tangential W/k_t and rolling r M_r/k_r, a few um at
// 5 deg for this E = 1e7 Pa contact) plus the start-up jolt of the sudden 5 mm/s floor speed
// (~ v sqrt(m/k_t) ~ 4 um), i.e. ~1e-3 of the 8.7 mm; a floor velocity missing from the
// relative velocity (the disc left behind: 100 %) or a relative spin that ignores the
// container's rotation (the disc rolls: tens of %) fails by far. The travelled distance must
// be the chord of the arc (1 %) and the disc must turn with the container (1 %, same reason).
// Also a coarse ledger check, 1 % of the work done by the walls (m g dh + KE ~ 8.8e-5 J):
// fails on a sign error or a missing wall-work term (100 %); see LedgerWithRotatingWall for
// the tight check.
TEST(Rotating, ParticleRidesWithTheFloor) {
  const RideResult r = ride(0.3, false);
  EXPECT_NEAR(r.travelled, r.expectedTravel, 0.01 * r.expectedTravel) << "the disc must travel with the floor";
  EXPECT_LT(r.slip, 0.01 * r.travelled);
  EXPECT_NEAR(r.spin, r.omega, 0.01 * r.omega) << "the disc must turn with the container";
  EXPECT_LT(std::abs(r.residual), 0.01 * r.workWalls);
  EXPECT_NEAR(r.workWalls, r.wallWorkExpected, 0.01 * r.wallWorkExpected);
}

// The ledger with a moving wall, tightly. Baseline: the same ride with the disc's rotation
// locked and no rolling resistance (the floor slides under the non-turning disc by r phi =
// 0.44 mm, but quasi-statically, with the Coulomb slip booked as dissipation) closes to
// ~1e-7 of the wall work: the quadrature error of this slow process. With EPSD, the floor's
// rolling couple does work on the disc that turns with it (-(r - xi/2) m g (1 - cos phi) =
// -1.9e-7 J, 2e-3 of the wall work); it must be in the wall work. Bound 1e-4 of the wall work:
// 1000x the baseline, 20x below the couple's work.
// Currently FAILS for EPSD: residual = -2.2e-3 of the wall work, equal to the couple's work
// (core/src/step.cpp, serial wall loop: wallWork += -f . v_wall(c) dt counts the contact
// force only; add the couple's power: wallWork += -(reaction couple) * omega_container * dt,
// i.e. += mr * s.container.angularVelocity * dt with mr the rolling torque the wall puts on
// the particle, kept per wall pair; the same per-pair mr fixes the moment, see bed_test).
TEST(Rotating, LedgerWithRotatingWall) {
  const RideResult base = ride(0.0, true);
  EXPECT_LT(std::abs(base.residual), 1e-4 * base.workWalls) << "baseline (no rolling couple)";
  const RideResult r = ride(0.3, false);
  EXPECT_LT(std::abs(r.residual), 1e-4 * r.workWalls) << "with the EPSD rolling couple (predicted missing term "
                                                       << r.coupleWork << " J)";
}
