// Energy checks (dem.md 5.4 item 8): an elastic frictionless gas conserves kinetic + elastic
// energy; with damping, friction, rolling resistance and gravity the energy ledger closes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "bulkshift/core/model.hpp"
#include "bulkshift/core/rng.hpp"
#include "bulkshift/core/step.hpp"
#include "validation_util.hpp"

using namespace bulkshift::core;

namespace {

constexpr double kBox = 0.06;  // m, square closed box
constexpr int kSide = 12;      // 12 x 12 = 144 particles on a lattice of pitch 5 mm

WorldSpec gasSpec(double e, double mu, double muR, Vec2 gravity) {
  WorldSpec w = defaultWorldSpec();
  MaterialSpec mat = defaultMaterial();  // E = 1e7 Pa, nu = 0.3, rho = 1310
  mat.restitution = e;
  mat.frictionStatic = mat.frictionDynamic = mu;
  mat.rollingFriction = muR;
  w.materials = {mat, mat};
  w.container = makeBox(kBox, kBox, /*openTop=*/false);
  w.container.wallMaterial = 1;
  w.contact.normal = NormalLaw::Hertz;
  w.contact.tangential = TangentialLaw::Mindlin;
  w.contact.rolling = muR > 0.0 ? RollingLaw::Epsd : RollingLaw::None;
  w.particles.size.dMin = 2.7e-3;
  w.particles.size.dMax = 3.3e-3;
  w.particles.inertia = Inertia::Sphere;
  w.gravity = gravity;
  w.solver.impactSpeed = 2.0;  // the largest relative speeds of the gas below
  return w;
}

// Particles on a square lattice inside the box with random velocities (rms 0.5 m/s per
// component) and spins.
State makeGas(const Model& m, std::uint64_t seed) {
  State s;
  Rng rng(seed);
  const double pitch = kBox / kSide;
  for (int iy = 0; iy < kSide; ++iy)
    for (int ix = 0; ix < kSide; ++ix) {
      const double d = m.spec.particles.size.draw(rng);
      const MassProps mp = m.massOf(0.5 * d, 0);
      const std::size_t k = s.addParticle(0.5 * d, mp.mass, mp.inertia, 0, (ix + 0.5) * pitch, (iy + 0.5) * pitch);
      s.vx[k] = 0.5 * rng.normal();
      s.vy[k] = 0.5 * rng.normal();
      s.omega[k] = 100.0 * rng.normal();
    }
  s.gravity = m.spec.gravity;
  return s;
}

}  // namespace

// Elastic (e = 1), frictionless, no rolling resistance, no gravity: E = kinetic + elastic must
// be conserved. Tolerance 0.1 % over 1e5 steps (about 0.4 s, ~50 collisions per particle):
// velocity Verlet is symplectic, so for this conservative system the energy error does not
// drift but oscillates, O((omega dt)^2) during each contact, with omega dt = pi/50 at the
// automatic dt (t_c/50): (pi/50)^2 = 4e-3 of the energy of the particles in contact, of
// which only a few % are in contact at any time, i.e. ~1e-4 of the total. Each collision
// also leaves an O((dt/t_c)^2) ~ 4e-4 relative error in its pair's energy (test
// collision_test UndampedHertzContactTime: |e - 1| <= 3e-5), random in sign; 144 particles x
// 50 collisions give a random walk of ~sqrt(3600) x 3e-5 x (pair energy / total) ~ 1e-5.
// 0.1 % is thus an order of magnitude above the expected error and an order below what a
// non-symplectic or first-order integrator (or a dissipative bug) gives.
TEST(Energy, ElasticFrictionlessGasConservesEnergy) {
  auto m = compile(gasSpec(1.0, 0.0, 0.0, {0.0, 0.0}));
  State s = makeGas(*m, 7);
  auto ws = makeWorkspace(*m);
  StepInputs in;
  in.gravity = {0.0, 0.0};
  prepare(*m, s, *ws, in);
  resetEnergyLedger(*m, s, *ws);
  const Energies e0 = energies(*m, s, *ws);
  const double E0 = e0.kinetic + e0.elastic;
  ASSERT_GT(E0, 0.0);
  const int steps = 100000;
  double maxDev = 0.0;
  std::uint64_t contactSteps = 0, wallSteps = 0;
  StepEvents ev;
  for (int k = 1; k <= steps; ++k) {
    step(*m, s, *ws, in, nullptr, &ev);
    contactSteps += ev.contacts;
    wallSteps += ev.wallContacts;
    if (k % 100 == 0) {
      const Energies e = energies(*m, s, *ws);
      maxDev = std::max(maxDev, std::abs(e.kinetic + e.elastic - E0) / E0);
    }
  }
  const Energies e1 = energies(*m, s, *ws);
  const double drift = (e1.kinetic + e1.elastic - E0) / E0;
  // Collisions per particle: contact-steps / (steps per contact, t_c/dt ~ 50 at 2 m/s and
  // longer at the gas's typical speeds, so this is an upper estimate) x 2 / N.
  const double steps1 = m->timeStep.contactTime / m->dt;
  const double collisionsPerParticle =
      (2.0 * static_cast<double>(contactSteps) + static_cast<double>(wallSteps)) / steps1 / static_cast<double>(s.size());
  std::printf("gas: N=%zu dt=%.3e s, %d steps (%.3f s), ~%.0f collisions/particle, energy drift %+.3e, "
              "max deviation %.3e, dissipated %.3e J\n",
              s.size(), m->dt, steps, s.time, collisionsPerParticle, drift, maxDev, e1.dissipated);
  EXPECT_GT(collisionsPerParticle, 10.0) << "the gas must actually collide for the test to mean anything";
  EXPECT_LT(std::abs(drift), 1e-3);
  EXPECT_LT(maxDev, 1e-3);
  EXPECT_EQ(e1.dissipated, 0.0) << "nothing may dissipate with e = 1, mu = 0";
}

// With damping (e = 0.7), friction (mu = 0.5, Mindlin spring), rolling resistance (EPSD,
// mu_r = 0.2) and gravity, the ledger residual (kinetic + elastic + dissipated) - (initial +
// work of gravity) must stay small against the energy dissipated.
// Bound: |residual| < 2 % of the dissipated energy (checked at the end and at every sample
// once 10 % of the final dissipation has happened; earlier samples are ratios of small
// numbers). Reasoning: each ledger term is a one-point rule per step, and the sticking
// tangential response with k_t = 8 G* a (zero stiffness at first touch) is only first-order
// accurate, so the ledger error per contact is O(dt/t_c) = 1/50 = 2 % of the work exchanged
// in it at worst, less after averaging over contacts; the normal dashpot alone closes to
// 8e-4. A missing channel is a 5-50 % error here.
// Currently FAILS (residual +9.4 % of dissipated): see LedgerClosesForOneObliqueImpact for the
// cause (core bug in the slip-branch dissipation and the stiffness-change energy).
TEST(Energy, LedgerClosesWithDampingAndGravity) {
  auto m = compile(gasSpec(0.7, 0.5, 0.2, {0.0, -9.81}));
  State s = makeGas(*m, 11);
  auto ws = makeWorkspace(*m);
  StepInputs in;
  in.gravity = {0.0, -9.81};
  prepare(*m, s, *ws, in);
  resetEnergyLedger(*m, s, *ws);
  const int steps = 60000, every = 500;
  std::vector<Energies> samples;
  for (int k = 1; k <= steps; ++k) {
    step(*m, s, *ws, in);
    if (k % every == 0) samples.push_back(energies(*m, s, *ws));
  }
  const Energies e = energies(*m, s, *ws);
  double worst = 0.0;
  for (const Energies& x : samples)
    if (x.dissipated > 0.1 * e.dissipated) worst = std::max(worst, std::abs(x.residual) / x.dissipated);
  std::printf("ledger: %.3f s, KE %.3e J elastic %.3e J dissipated %.3e J work in %.3e J residual %+.3e J "
              "(%+.2e of dissipated; worst sample %.2e)\n",
              s.time, e.kinetic, e.elastic, e.dissipated, e.workIn, e.residual, e.residual / e.dissipated, worst);
  EXPECT_GT(e.dissipated, 0.5 * (e.workIn + s.energy.initialMechanical)) << "most energy should have been dissipated";
  EXPECT_LT(std::abs(e.residual), 0.02 * e.dissipated);
  EXPECT_LT(worst, 0.02);
}

// The smallest cases that show where the ledger leaks: one sphere hitting a floor at 45 deg
// (0.5 m/s each way, e = 1 so only the tangential or rolling channel dissipates), no gravity.
//  (a) sticking friction (mu = 5) with a constant k_t (raw kt = 2000 N/m): the spring loads
//      while stuck and is released through the slip branch as F_n -> 0 at the end of the
//      contact, where the cap mu F_n shrinks under the stretched spring;
//  (b) rolling resistance only (mu = 0, mu_r = 0.3, spin 200 rad/s): the same for the EPSD
//      torque spring, whose cap mu_r R* F_n also shrinks at the end of the contact.
// After the contact, elastic = 0, so the residual is KE_after + dissipated - KE_before.
// Bound 2 % of the energy lost: first order, O(dt/t_c) (see above).
// Currently FAILS: (a) residual -30 % of the energy lost (lost but not booked), (b) +15 %
// (sliding friction with a constant k_t passes at 1.7 %). Cause (core/src/contact_kernel.hpp):
// in the slip branches the dissipation is booked as |F_new| x slip (Mindlin:
// std::abs(ft) * std::abs(xiTrial - xiNew); EPSD: mMax * std::abs(mTrial - m) / kr), i.e.
// with the capped force after the step. When the cap shrinks under a loaded spring, the
// spring energy released, 0.5 k (xi_old^2 - xi_new^2), is mostly not booked. The energy-
// consistent (trapezoidal) form is 0.5 (F_old + F_new) x slip:
//   diss += 0.5 * kt * (xiOld + xiNew) * (xiTrial - xiNew);       (xiOld = h.xiT on entry)
//   diss += 0.5 * (mOld + m) * (mTrial - m) / kr;                 (mOld = h.mR on entry)
// Verified on a patched copy: (a) -30 % -> +1.1 %, (b) +15 % -> -0.9 %, sliding 1.7 % ->
// 0.02 %, and the gas of LedgerClosesWithDampingAndGravity 9.4 % -> 0.7 % together with the
// stiffness-change term (k_t = 8 G* a and k_r ~ S_n vary with the overlap, so 0.5 k_t xi_t^2
// and 0.5 M_r^2/k_r change at fixed history with nothing booked; book
// diss += 0.5 (kt_old - kt) xiOld^2 and diss += 0.5 mOld^2 (1/kr_old - 1/kr), with the
// stiffnesses at the previous overlap).
TEST(Energy, LedgerClosesForOneObliqueImpact) {
  struct Case {
    double mu, muR, kt, spin;
    const char* name;
  };
  for (const Case c : {Case{5.0, 0.0, 2000.0, 0.0, "sticking friction, constant kt"},
                       Case{0.3, 0.0, 2000.0, 0.0, "sliding friction, constant kt"},
                       Case{0.0, 0.3, 0.0, 200.0, "rolling resistance only"}}) {
    WorldSpec w = defaultWorldSpec();
    MaterialSpec mat = defaultMaterial();
    mat.restitution = 1.0;
    mat.frictionStatic = mat.frictionDynamic = c.mu;
    mat.rollingFriction = c.muR;
    if (c.kt > 0.0) mat.kt = c.kt;
    w.materials = {mat, mat};
    w.container = bulkshift::validation::floorContainer(-1.0, 1.0);
    w.container.wallMaterial = 1;
    w.contact.rolling = c.muR > 0.0 ? RollingLaw::Epsd : RollingLaw::None;
    w.particles.size.dMin = w.particles.size.dMax = 3e-3;
    w.gravity = {0.0, 0.0};
    auto m = compile(w);
    State s;
    const MassProps mp = m->massOf(1.5e-3, 0);
    s.addParticle(1.5e-3, mp.mass, mp.inertia, 0, 0.0, 1.6e-3);
    s.vx[0] = 0.5;
    s.vy[0] = -0.5;
    s.omega[0] = c.spin;
    auto ws = makeWorkspace(*m);
    StepInputs in;
    in.gravity = {0.0, 0.0};
    prepare(*m, s, *ws, in);
    resetEnergyLedger(*m, s, *ws);
    const double ke0 = kineticEnergy(s);
    while (s.time < 20.0 * m->timeStep.contactTime) step(*m, s, *ws, in);
    ASSERT_GT(s.y[0], 1.5e-3) << "the sphere should have left the floor";
    const Energies e = energies(*m, s, *ws);
    const double lost = ke0 - e.kinetic;
    std::printf("%-32s energy lost %.4e J, dissipated %.4e J, residual %+.3e J (%+.2e of lost)\n", c.name, lost,
                e.dissipated, e.residual, e.residual / lost);
    EXPECT_GT(lost, 0.0);
    EXPECT_LT(std::abs(e.residual), 0.02 * lost) << c.name;
  }
}
