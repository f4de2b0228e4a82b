// Wall loads of a settled bed (the cargo-to-hull force and moment, dem.md 3.7): the forces
// the particles exert on the container sum to the weight, and their moment about the pivot
// equals the weight's moment, (com - pivot) x (0, -M g).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bulkshift/core/model.hpp"
#include "bulkshift/core/packing.hpp"
#include "bulkshift/core/step.hpp"
#include "validation_util.hpp"

using namespace bulkshift::core;
namespace bv = bulkshift::validation;

namespace {

constexpr double kG = 9.81;

WorldSpec bedSpec(double muR) {
  WorldSpec w = defaultWorldSpec();
  MaterialSpec mat = defaultMaterial();  // E = 1e7 Pa
  mat.restitution = 0.5;
  mat.frictionStatic = mat.frictionDynamic = 0.5;
  mat.rollingFriction = muR;
  w.materials = {mat, mat};
  w.container = makeBox(0.2, 0.2, /*openTop=*/true);
  w.container.wallMaterial = 1;
  w.container.pivot = {0.0, 0.0};  // bottom-left inner corner
  w.contact.rolling = muR > 0.0 ? RollingLaw::Epsd : RollingLaw::None;
  w.particles.size.dMin = 8e-3;
  w.particles.size.dMax = 12e-3;
  w.particles.inertia = Inertia::Sphere;
  w.gravity = {0.0, -kG};
  return w;
}

struct BedLoads {
  Vec2 force{0, 0};
  double moment = 0.0;
  double mass = 0.0;
  Vec2 com{0, 0};
  double dynamicBound = 0.0;  // |Delta P| / (T M g): the part of the mean load that is not weight
  std::size_t n = 0;
};

// Pours a bed 0.1 m deep (about 200 particles of 8-12 mm), settles it to a mean kinetic
// energy of 1e-8 m g d per particle, then averages the wall loads over 0.05 s.
BedLoads settledBedLoads(double muR) {
  auto m = compile(bedSpec(muR));
  State s;
  auto ws = makeWorkspace(*m);
  PackingSpec p;
  p.fillHeight = 0.1;
  p.seed = 3;
  p.keThreshold = 1e-8;
  pourAndSettle(*m, p, s, *ws);
  StepInputs in;
  in.gravity = m->spec.gravity;
  BedLoads r;
  r.n = s.size();
  r.mass = totalMass(s);
  r.com = centreOfMass(s);
  auto momentum = [&] {
    Vec2 pm{0, 0};
    for (std::size_t k = 0; k < s.size(); ++k) pm += Vec2(s.vx[k], s.vy[k]) / s.invMass[k];
    return pm;
  };
  const Vec2 p0 = momentum();
  const double t0 = s.time;
  int count = 0;
  while (s.time - t0 < 0.05) {
    step(*m, s, *ws, in);
    const WallLoads& L = wallLoads(*ws);
    r.force += L.totalForce;
    r.moment += L.totalMoment;
    ++count;
  }
  r.force /= count;
  r.moment /= count;
  r.dynamicBound = (momentum() - p0).norm() / (s.time - t0) / (r.mass * kG);
  std::printf("bed mu_r=%.1f: N=%zu, M=%.4e kg, com=(%.5f, %.5f) m, mean KE/particle %.2e J, dynamic part %.1e\n",
              muR, r.n, r.mass, r.com.x(), r.com.y(), kineticEnergy(s) / static_cast<double>(s.size()),
              r.dynamicBound);
  return r;
}

void checkBed(const BedLoads& b, const char* what) {
  const double w = b.mass * kG;
  // Force on the container = the weight (0, -M g); moment of the weight about the pivot
  // (0, 0): (com - pivot) x (0, -M g) = -com_x M g.
  const double expectedMoment = cross(b.com - Vec2(0.0, 0.0), Vec2(0.0, -w));
  std::printf("%s: F = (%+.5e, %+.5e) N vs (0, %+.5e) (%+.2e, %+.2e of W); M = %+.5e N m vs %+.5e (%+.2e)\n", what,
              b.force.x(), b.force.y(), -w, b.force.x() / w, b.force.y() / w + 1.0, b.moment, expectedMoment,
              b.moment / expectedMoment - 1.0);
  EXPECT_NEAR(b.force.x(), 0.0, 1e-3 * w) << what;
  EXPECT_NEAR(b.force.y(), -w, 1e-3 * w) << what;
  EXPECT_NEAR(b.moment, expectedMoment, 5e-3 * std::abs(expectedMoment)) << what;
}

}  // namespace

// A settled bed (200 particles) without rolling resistance. Tolerances: force 0.1 % of the
// weight, moment 0.5 %. The mean wall force over the window differs from the weight only by
// the rate of change of the particles' momentum, Delta P / T, which after settling is
// measured and printed as "dynamic part" (6e-5 of the weight here, 3e-4 with rolling
// resistance), so 0.1 % is 3-15x that bound, while one lost or double-counted wall contact
// (of ~30 carrying the load) is a 1-5 % error. The moment is exact in statics too (internal
// pair forces and couples cancel); the dynamic part enters it times the lever, and 0.5 %
// fails a wrong sign convention (the moment on the particles instead of on the container:
// 200 %), a wrong pivot, or wall contact points at the particle centre instead of the
// contact (each contact off by ~r/lever). Measured: force 1.6e-5, moment 8e-6.
TEST(Bed, WallLoadsEqualWeightAndItsMoment) {
  checkBed(settledBedLoads(0.0), "bed without rolling resistance");
}

// The same with EPSD rolling resistance (mu_r = 0.3) at the walls and between particles: the
// rolling couples that particles and walls exchange must enter the container's moment (the
// wall gets -M_r for every M_r it puts on a particle). Same tolerances and reasoning.
// Measured: force 1.6e-4, moment +1.5e-3: inside 0.5 %, but the moment error is the missing
// wall rolling couple (see WallMomentIncludesRollingCouple), not noise (8e-6 without EPSD).
TEST(Bed, WallLoadsWithRollingResistance) {
  checkBed(settledBedLoads(0.3), "bed with rolling resistance");
}

// Minimal case for the wall rolling couple: one disc at rest on a floor under gravity tilted
// by atan(0.2) (EPSD mu_r = 0.3 holds it, see rolling_test), pivot at (0, 0), disc at
// x = 0.05 m. In equilibrium the floor carries the weight m g (world vector) and the moment
// about the pivot is (x_disc - pivot) x m g, the weight acting at the disc's centre: the
// floor reacts to the tangential force at the contact point AND to the rolling couple
// M_r = (r - xi/2) m g sin(theta) that holds the disc. Tolerance 1e-3 m g r (the natural
// moment scale of one contact): statics is exact here, so the agreement should be to
// round-off; the couple itself is 0.2 m g r.
// Currently FAILS (measured difference 0.196 m g r = the couple): core/src/step.cpp,
// ForcePass::run, serial wall loop: L.moment[k] += cross(c - pivot, f) adds only the moment
// of the contact force; the reaction -mr to the rolling torque out.mr that wall() applies to
// the particle (it goes into ws.wtq together with -rip*ft) is missing. Fix: keep the rolling
// part per wall pair (e.g. ws.wmr[p] = out.mr in wall()) and use
// L.moment[k] += cross(c - pivot, f) - ws.wmr[p]; the wall work then also needs the
// couple's power, wallWork += ws.wmr[p] * s.container.angularVelocity * dt (see
// rotating_test LedgerWithRotatingWall).
TEST(Bed, WallMomentIncludesRollingCouple) {
  const double d = 0.01, r = 0.5 * d, tanTheta = 0.2, theta = std::atan(tanTheta);
  WorldSpec w = defaultWorldSpec();
  MaterialSpec mat = defaultMaterial();
  mat.restitution = 0.5;
  mat.frictionStatic = mat.frictionDynamic = 1.0;
  mat.rollingFriction = 0.3;
  w.materials = {mat, mat};
  w.container = bv::floorContainer(-0.5, 0.5);
  w.container.wallMaterial = 1;
  w.container.pivot = {0.0, 0.0};
  w.contact.rolling = RollingLaw::Epsd;
  w.particles.inertia = Inertia::Disc;
  w.particles.size.dMin = w.particles.size.dMax = d;
  const Vec2 g{kG * std::sin(theta), -kG * std::cos(theta)};
  w.gravity = g;
  w.solver.impactSpeed = 0.1;
  auto m = compile(w);
  const MassProps mp = m->massOf(r, 0);
  const double eStar = bv::effectiveModulus(mat.youngsModulus, mat.poissonRatio, mat.youngsModulus, mat.poissonRatio);
  State s;
  s.addParticle(r, mp.mass, mp.inertia, 0, 0.05, r - bv::hertzStaticOverlap(eStar, r, mp.mass * kG * std::cos(theta)));
  auto ws = makeWorkspace(*m);
  StepInputs in;
  in.gravity = g;
  while (s.time < 1.0) step(*m, s, *ws, in);
  const WallLoads& L = wallLoads(*ws);
  const Vec2 weight = mp.mass * g;
  const double expected = cross(Vec2(s.x[0], s.y[0]) - w.container.pivot, weight);
  std::printf("disc at rest: |v| %.1e m/s; F = (%+.5e, %+.5e) vs weight (%+.5e, %+.5e); M = %+.6e N m vs %+.6e "
              "(diff %+.3e = %.3f m g r)\n",
              std::hypot(s.vx[0], s.vy[0]), L.totalForce.x(), L.totalForce.y(), weight.x(), weight.y(), L.totalMoment,
              expected, L.totalMoment - expected, (L.totalMoment - expected) / (mp.mass * kG * r));
  ASSERT_LT(std::hypot(s.vx[0], s.vy[0]), 1e-6) << "the disc should be at rest";
  EXPECT_NEAR(L.totalForce.x(), weight.x(), 1e-6 * mp.mass * kG);
  EXPECT_NEAR(L.totalForce.y(), weight.y(), 1e-6 * mp.mass * kG);
  EXPECT_NEAR(L.totalMoment, expected, 1e-3 * mp.mass * kG * r);
}
