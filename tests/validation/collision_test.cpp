// Binary head-on collisions through the real force pass and integrator (core::collideParticles
// and core::collideWall) against analytic and independently integrated results
// (dem.md sections 3.1, 3.5 and 5.4 item 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bulkshift/core/collision.hpp"
#include "bulkshift/core/contact_laws.hpp"
#include "bulkshift/core/model.hpp"
#include "validation_util.hpp"

using namespace bulkshift::core;
namespace bv = bulkshift::validation;

namespace {

constexpr double kSpeeds[] = {0.01, 0.1, 1.0, 3.0};
constexpr double kRestitutions[] = {0.5, 0.7, 0.87, 0.95};

// The collision world as runCollide (assess/src/services.cpp) builds it: the particle
// material also serves as the wall material, so the wall pair mixes two equal materials.
WorldSpec collisionSpec(NormalLaw law, const MaterialSpec& mat, double diameter, double speed) {
  WorldSpec w = defaultWorldSpec();
  w.materials = {mat, mat};
  w.materials[1].name = "wall";
  w.container.wallMaterial = 1;
  w.contact.normal = law;
  w.contact.rolling = RollingLaw::None;
  w.particles.size.dMin = w.particles.size.dMax = diameter;
  w.solver.impactSpeed = speed;  // the automatic dt is set by the contact time at this speed
  return w;
}

double beta(double e) { return std::log(e) / std::sqrt(std::log(e) * std::log(e) + kPi * kPi); }

}  // namespace

// (a) The constant-restitution laws give the target e at every speed, particle-particle and
// particle-wall, with the automatic time step (t_c/50 for Hertz, t_c/200 for Linear).
//
// Tolerance 0.5 % (relative): the calibration c(e) itself is good to ~1e-5 (checked in (d)),
// so what is left is the time discretisation, which is NOT second order here although
// velocity Verlet is: the Hertz dashpot eta ~ xi^(1/4) makes dF/dt singular at first touch,
// and the linear law's force jumps there (F = gamma v at xi = 0). A dt-refinement study
// (dt, dt/2, ..., dt/16 at e = 0.5) gave errors of 3.5e-3, 1.5e-3, 6.3e-4, 1.3e-4, 1.4e-4
// (Hertz, v = 3): about O((dt/t_c)^(5/4)) with a coefficient that depends on where in a
// step first touch falls, so (1/50)^(5/4) = 7.5e-3 times an O(1) factor at the automatic
// t_c/50; the linear law is first order, O(1/200) = 5e-3 at its t_c/200. 0.5 % is the size
// of that leading term, not a tuned value: a wrong c(e), a wrong m* or R* for walls, or a
// dashpot evaluated at the half-step velocity (an O(dt) shift of several %) would exceed it.
// The measured worst case is printed (3.5e-3, Hertz e = 0.5 v = 3 particle-particle).
TEST(Collision, ConstantRestitutionLawsGiveTargetE) {
  const double d = 3.0e-3;
  double worst = 0.0;
  for (NormalLaw law : {NormalLaw::Hertz, NormalLaw::Linear}) {
    for (double e : kRestitutions) {
      for (double v : kSpeeds) {
        MaterialSpec mat = defaultMaterial();
        mat.restitution = e;
        auto m = compile(collisionSpec(law, mat, d, v));
        const CollisionResult pp = collideParticles(*m, d, v);
        const CollisionResult pw = collideWall(*m, d, v);
        const double errPP = (pp.restitution - e) / e, errPW = (pw.restitution - e) / e;
        worst = std::max({worst, std::abs(errPP), std::abs(errPW)});
        std::printf("%-6s e=%.2f v=%5.2f dt=%.3e t_c/dt=%6.1f  pp e=%.6f (%+.2e)  wall e=%.6f (%+.2e)\n",
                    std::string(lawName(law)).c_str(), e, v, m->dt, pp.contactTime / m->dt, pp.restitution, errPP,
                    pw.restitution, errPW);
        EXPECT_NEAR(pp.restitution, e, 0.005 * e) << lawName(law) << " particle-particle e=" << e << " v=" << v;
        EXPECT_NEAR(pw.restitution, e, 0.005 * e) << lawName(law) << " particle-wall e=" << e << " v=" << v;
      }
    }
  }
  std::printf("worst relative e error: %.3e\n", worst);
  RecordProperty("worst_relative_e_error", std::to_string(worst));
}

// (a') The same at the coarser step that the long granular runs use
// (/solver/contact_time_fraction = 25: dt = t_c/25, examples/paper-barge/roll.json and the
// IMSBC box; docs/validation.md, "Time step and stiffness"). Hertz only. Each impact here
// takes its own step, t_c(v)/25 (the model is compiled at v): the error at a step of t_c/25.
//
// Tolerance 1.2 % (relative), by the rule of (a): there the tolerance, 0.5 %, is 2/3 of the
// leading term (1/50)^(5/4) = 7.5e-3; the same 2/3 of (1/25)^(5/4) = 1.8e-2 is 1.2 %. The
// worst case measured is 1.09 % (e = 0.5, v = 1 m/s, particle-particle), 3.1x the 3.5e-3 of
// t_c/50 (the scaling predicts 2^(5/4) = 2.4x; the O(1) factor depends on where in a step
// first touch falls). At the cargo's e = 0.8 the error is smaller (printed per case).
// Where the Rayleigh limit (0.2 of the Rayleigh time) is the smaller, dt is below t_c/25.
TEST(Collision, HertzRestitutionAtTwiceTheDefaultStep) {
  const double d = 3.0e-3;
  double worst = 0.0;
  for (double e : kRestitutions) {
    for (double v : kSpeeds) {
      MaterialSpec mat = defaultMaterial();
      mat.restitution = e;
      WorldSpec w = collisionSpec(NormalLaw::Hertz, mat, d, v);
      w.solver.contactTimeFraction = 25.0;
      auto m = compile(w);
      const CollisionResult pp = collideParticles(*m, d, v);
      const CollisionResult pw = collideWall(*m, d, v);
      const double errPP = (pp.restitution - e) / e, errPW = (pw.restitution - e) / e;
      worst = std::max({worst, std::abs(errPP), std::abs(errPW)});
      EXPECT_GE(pp.contactTime / m->dt, 24.0) << "the step is at most t_c/25 (Rayleigh may cap it), e=" << e << " v=" << v;
      std::printf("hertz  e=%.2f v=%5.2f t_c/dt=%5.1f  pp %+.2e  wall %+.2e\n", e, v, pp.contactTime / m->dt, errPP, errPW);
      EXPECT_NEAR(pp.restitution, e, 0.012 * e) << "particle-particle e=" << e << " v=" << v;
      EXPECT_NEAR(pw.restitution, e, 0.012 * e) << "particle-wall e=" << e << " v=" << v;
    }
  }
  std::printf("t_c/25: worst relative e error: %.3e\n", worst);
  RecordProperty("worst_relative_e_error_tc25", std::to_string(worst));
}

// (a'') The coarser step compared for the granular roll, t_c/15 (docs/roll.md, "Time step of
// the granular roll"), at the restitution of the roll's material (default.json, e = 0.8),
// Hertz, particle-particle and particle-wall. As in the roll, the step is fixed by the contact
// time at the reference impact speed, /solver/impact_speed_m_s = 1 m/s, and passed to every
// collision (m->dt), so a slower impact, whose contact lasts longer (t_c ~ v^-1/5), is
// resolved in more steps: t_c(v)/dt is printed per speed.
//
// (Until 2026-12-24 this test let each collision choose its own step, t_c(v)/15, so every
// speed was resolved in 15 steps and the figures were not those of the roll's step.)
//
// Tolerance 1 % (relative) up to 0.5 m/s: the bound the docs set for a step
// (docs/validation.md, "Time step and stiffness"); 1.5 % at the 1 m/s reference itself, whose
// contact lasts 15.4 steps (about 1.1 % off, printed). The error grows about as dt^(5/4) to
// dt^2 and its O(1) factor depends on where in a step first touch falls, so it is not
// monotone in v. An O(dt) defect such as a dashpot at the half-step velocity would add
// several % everywhere.
TEST(Collision, HertzRestitutionAtAFifteenthOfTc) {
  const double d = 3.0e-3, e = 0.8;
  double worst = 0.0;
  for (double v : {0.01, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 1.0}) {
    MaterialSpec mat = defaultMaterial();
    mat.restitution = e;
    WorldSpec w = collisionSpec(NormalLaw::Hertz, mat, d, 1.0);  // dt from t_c at 1 m/s
    w.solver.contactTimeFraction = 15.0;
    auto m = compile(w);
    const CollisionResult pp = collideParticles(*m, d, v, m->dt);
    const CollisionResult pw = collideWall(*m, d, v, m->dt);
    const double errPP = (pp.restitution - e) / e, errPW = (pw.restitution - e) / e;
    EXPECT_GE(pp.contactTime / m->dt, 15.0) << "the step is t_c(1 m/s)/15 at most, v=" << v;
    std::printf("hertz  e=%.2f v=%5.2f t_c/dt=%5.1f  pp %+.2e  wall %+.2e\n", e, v, pp.contactTime / m->dt, errPP, errPW);
    const double tol = v <= 0.5 ? 0.01 : 0.015;
    if (v <= 0.5) worst = std::max({worst, std::abs(errPP), std::abs(errPW)});
    EXPECT_NEAR(pp.restitution, e, tol * e) << "particle-particle v=" << v;
    EXPECT_NEAR(pw.restitution, e, tol * e) << "particle-wall v=" << v;
  }
  std::printf("t_c(1 m/s)/15, e = 0.8, v <= 0.5 m/s: worst relative e error: %.3e\n", worst);
  RecordProperty("worst_relative_e_error_tc15", std::to_string(worst));
}

// (a''') The rule the granular roll's step follows (docs/roll.md, "The step set at the
// impacts the roll has"): dt = t_c(v_ref)/20, the safe limit (core::kSafeContactTimeFraction)
// at a reference speed v_ref that is at least the run's fastest impact; every slower impact
// lasts longer and is resolved in more steps. Shown for v_ref = 0.5 m/s (the barge case) and
// 1 m/s (the default): 13 impacts from 0.01 m/s to v_ref, log-spaced so that first touch
// falls at different places within a step, each with the step the model chose at v_ref
// (m->dt), cargo material (e = 0.8), particle-particle and particle-wall.
//
// Tolerance 1 % (relative): the bound the safe limit stands on (docs/validation.md, "Time
// step and stiffness"). The Hertz impact has no scale of its own besides t_c(v) (overlap ~
// v^4/5, duration ~ v^-1/5, the dashpot ~ xi^1/4 scales with them), so the error depends
// only on t_c(v)/dt and on where first touch falls; the two v_ref rows test that too.
TEST(Collision, HertzRestitutionAtTheSafeLimitForImpactsUpToTheReferenceSpeed) {
  const double d = 3.0e-3, e = 0.8;
  for (double vRef : {0.5, 1.0}) {
    MaterialSpec mat = defaultMaterial();
    mat.restitution = e;
    WorldSpec w = collisionSpec(NormalLaw::Hertz, mat, d, vRef);
    w.solver.contactTimeFraction = kSafeContactTimeFraction;
    auto m = compile(w);
    ASSERT_NEAR(m->timeStep.contactTime / m->dt, kSafeContactTimeFraction, 1e-9) << "the Rayleigh limit must not cap dt";
    double worst = 0.0, fewest = 1e300;
    for (int k = 0; k <= 12; ++k) {
      const double v = 0.01 * std::pow(vRef / 0.01, k / 12.0);
      const CollisionResult pp = collideParticles(*m, d, v, m->dt);
      const CollisionResult pw = collideWall(*m, d, v, m->dt);
      const double errPP = (pp.restitution - e) / e, errPW = (pw.restitution - e) / e;
      worst = std::max({worst, std::abs(errPP), std::abs(errPW)});
      fewest = std::min(fewest, pp.contactTime / m->dt);
      std::printf("v_ref=%.1f v=%6.4f t_c(v)/dt=%5.1f  pp %+.2e  wall %+.2e\n", vRef, v, pp.contactTime / m->dt, errPP,
                  errPW);
      EXPECT_NEAR(pp.restitution, e, 0.01 * e) << "particle-particle v_ref=" << vRef << " v=" << v;
      EXPECT_NEAR(pw.restitution, e, 0.01 * e) << "particle-wall v_ref=" << vRef << " v=" << v;
    }
    std::printf("t_c(%.1f m/s)/20, e = 0.8, v <= v_ref: worst relative e error %.3e, fewest steps a contact %.1f\n", vRef,
                worst, fewest);
    RecordProperty(vRef < 0.75 ? "worst_relative_e_error_safe_vref05" : "worst_relative_e_error_safe_vref1",
                   std::to_string(worst));
  }
}

// The engine's step events report the fastest approach of a touching contact: in a head-on
// impact that is the impact speed, since the first step in contact starts from no force (the
// predicted velocity is the approach velocity unchanged); the contact then only slows the
// approach. Tolerance 1e-9 relative: rounding of the two velocities' difference. A sign error
// would report the rebound (or 0), a pair's end velocities not differenced would report half.
TEST(Collision, StepEventsReportTheImpactSpeedAsTheFastestApproach) {
  const double d = 3.0e-3;
  MaterialSpec mat = defaultMaterial();
  for (double v : {0.01, 0.3, 2.0}) {
    auto m = compile(collisionSpec(NormalLaw::Hertz, mat, d, v));
    const CollisionResult pp = collideParticles(*m, d, v);
    const CollisionResult pw = collideWall(*m, d, v);
    EXPECT_NEAR(pp.maxApproachSpeed, v, 1e-9 * v) << "particle-particle v=" << v;
    EXPECT_NEAR(pw.maxApproachSpeed, v, 1e-9 * v) << "particle-wall v=" << v;
    // contactTimeAt: t_c at v from the model's t_c at its own impact speed, v^-1/5.
    auto m1 = compile(collisionSpec(NormalLaw::Hertz, mat, d, 1.0));
    EXPECT_NEAR(contactTimeAt(*m1, v), m->timeStep.contactTime, 1e-12 * m->timeStep.contactTime) << "v=" << v;
  }
}

// (b) The seed law with raw k_n and gamma_n (dem.md 3.1(c), cellulose acetate): e(v) from the
// engine against an independent adaptive Dormand-Prince integration of
//   m* xi'' = -max(0, k_n xi^1.5 + gamma_n xi^0.5 xi').
// Tolerance 0.5 %: the reference is converged to ~1e-9 (checked below by tightening its
// tolerance 100x), so the difference is the engine's discretisation error at dt = t_c/50,
// O((dt/t_c)^(3/2)) ~ 3e-3 times an O(1) factor (the xi^(1/2) dashpot is singular at first
// touch, milder than Hertz's xi^(1/4) of test (a)). The reference reproduces dem.md's
// numbers (e = 0.946, 0.916, 0.871, 0.843 at 0.01, 0.1, 1, 3 m/s; t_c = 2.74e-5 s at 1 m/s
// and 6.8e-5 s at 0.01 m/s).
TEST(Collision, SeedLawMatchesIndependentIntegration) {
  const double d = 3.18e-3, rho = 1300.0, kn = 5.36e7, gammaN = 55.0;
  MaterialSpec mat = defaultMaterial();
  mat.density = rho;
  mat.youngsModulus = 2.5e9;  // only enters the Rayleigh time here (k_n is raw)
  mat.poissonRatio = 0.35;
  mat.kn = kn;
  mat.gammaN = gammaN;
  const double r = 0.5 * d;
  const double mass = 4.0 / 3.0 * kPi * r * r * r * rho;  // sphere inertia (the default)
  std::vector<double> ePP, eW;
  for (double v : kSpeeds) {
    WorldSpec w = collisionSpec(NormalLaw::Seed, mat, d, v);
    w.particles.inertia = Inertia::Sphere;
    auto m = compile(w);
    const CollisionResult pp = collideParticles(*m, d, v);
    const CollisionResult pw = collideWall(*m, d, v);
    // Reference: particle-particle m* = m/2, particle-wall m* = m (k_n is the raw pair
    // value in both: the wall material has the same raw k_n, geometric mean = k_n).
    double refs[2];
    const double mStars[2] = {0.5 * mass, mass};
    for (int k = 0; k < 2; ++k) {
      const double ms = mStars[k];
      auto acc = [=](double x, double xd) { return -(kn * x * std::sqrt(x) + gammaN * std::sqrt(x) * xd) / ms; };
      auto g = [=](double x, double xd) { return kn * x + gammaN * xd; };  // F = sqrt(xi) (k_n xi + gamma_n xi')
      const double xs = std::pow(ms * v * v / kn, 0.4);                      // overlap scale
      const bv::OdeCollision a = bv::integrateCollision(acc, g, v, xs, v, 1e-9);
      const bv::OdeCollision b = bv::integrateCollision(acc, g, v, xs, v, 1e-11);
      ASSERT_NEAR(a.restitution, b.restitution, 1e-8) << "reference integration not converged";
      refs[k] = b.restitution;
      if (k == 0)
        std::printf("seed v=%5.2f ref e=%.6f t_c=%.3e s (DP45 steps %d)  engine pp e=%.6f (%+.2e) t_c=%.3e  ",
                    v, b.restitution, b.contactTime, b.steps, pp.restitution, pp.restitution / b.restitution - 1,
                    pp.contactTime);
      else
        std::printf("wall ref e=%.6f engine e=%.6f (%+.2e)\n", b.restitution, pw.restitution,
                    pw.restitution / b.restitution - 1);
    }
    EXPECT_NEAR(pp.restitution, refs[0], 0.005 * refs[0]) << "particle-particle v=" << v;
    EXPECT_NEAR(pw.restitution, refs[1], 0.005 * refs[1]) << "particle-wall v=" << v;
    ePP.push_back(pp.restitution);
    eW.push_back(pw.restitution);
  }
  // Kuwabara-Kono: 1 - e grows as v^(1/5), so e falls strictly with the impact speed.
  for (std::size_t k = 1; k < ePP.size(); ++k) {
    EXPECT_LT(ePP[k], ePP[k - 1]) << "e must fall with v (particle-particle)";
    EXPECT_LT(eW[k], eW[k - 1]) << "e must fall with v (wall)";
  }
}

// (c) Undamped Hertz: t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5) (and xi_max = (15 m* v^2 /
// (16 E* sqrt(R*)))^(2/5)), particle-particle (m* = m/2, R* = r/2) and wall (m* = m, R* = r).
// Tolerance 1 %: the constant 2.87 is the exact 2.9432 (15/16)^(2/5) = 2.868 to 0.07 %;
// the engine resolves the contact with ~50 steps and interpolates entry and exit in the
// free flight, so its contact-time error is O((dt/t_c)^2) ~ 4e-4. The overlap maximum is
// sampled at step ends only: its error is O((dt/t_c)^2 pi^2/2) ~ 2e-3, also inside 1 %.
// e = 1 is checked to 0.1 %: Verlet is symplectic and the Hertz force is C^1 at first
// touch, so the energy error of one collision is O((dt/t_c)^2) ~ 4e-4 at worst.
TEST(Collision, UndampedHertzContactTime) {
  const double d = 3.0e-3, r = 0.5 * d;
  MaterialSpec mat = defaultMaterial();
  mat.restitution = 1.0;
  const double eStar = bv::effectiveModulus(mat.youngsModulus, mat.poissonRatio, mat.youngsModulus, mat.poissonRatio);
  const double mass = 4.0 / 3.0 * kPi * r * r * r * mat.density;
  for (double v : kSpeeds) {
    auto m = compile(collisionSpec(NormalLaw::Hertz, mat, d, v));
    for (bool wall : {false, true}) {
      const double ms = wall ? mass : 0.5 * mass, rs = wall ? r : 0.5 * r;
      const double tc = 2.87 * std::pow(ms * ms / (rs * eStar * eStar * v), 0.2);
      const double xiMax = std::pow(15.0 * ms * v * v / (16.0 * eStar * std::sqrt(rs)), 0.4);
      const CollisionResult c = wall ? collideWall(*m, d, v) : collideParticles(*m, d, v);
      std::printf("hertz e=1 %s v=%5.2f t_c=%.5e (theory %.5e, %+.2e) xi_max=%.4e (%+.2e) e=%.6f\n",
                  wall ? "wall" : "pp  ", v, c.contactTime, tc, c.contactTime / tc - 1, c.maxOverlap,
                  c.maxOverlap / xiMax - 1, c.restitution);
      EXPECT_NEAR(c.contactTime, tc, 0.01 * tc) << (wall ? "wall" : "particle-particle") << " v=" << v;
      EXPECT_NEAR(c.maxOverlap, xiMax, 0.01 * xiMax) << (wall ? "wall" : "particle-particle") << " v=" << v;
      EXPECT_NEAR(c.restitution, 1.0, 1e-3) << (wall ? "wall" : "particle-particle") << " v=" << v;
    }
  }
}

// (d) The calibration: dampingForRestitution and restitutionForDamping are inverse to each
// other, and agree with the independent DP45 reference of the clipped dimensionless
// collision (Hertz, Seed; the linear law: next test). Tolerances: the round trip uses
// the same function both ways and bisects c to 1e-12 relative, so it holds to 1e-9; core's
// e(c) is a fixed-step RK4 (h = 2e-4 against a contact time of ~3 units) whose error is
// dominated by the kink of the clipped force, O(h^2) ~ 4e-8, so 1e-6 against the reference
// leaves a factor 25. A first-order error (e.g. a force jump at first touch that the first
// RK4 stage misses: O(h c) ~ 1e-5) is what this tolerance is there to catch.
TEST(Collision, DampingRestitutionRoundTrip) {
  for (NormalLaw law : {NormalLaw::Hertz, NormalLaw::Linear, NormalLaw::Seed}) {
    for (double e : {0.3, 0.5, 0.7, 0.87, 0.95, 0.99}) {
      const double c = dampingForRestitution(law, e);
      EXPECT_GT(c, 0.0);
      EXPECT_NEAR(restitutionForDamping(law, c), e, 1e-9) << lawName(law) << " e=" << e;
      if (law == NormalLaw::Linear) continue;  // see LinearCalibrationMatchesClosedForm
      const double ref = bv::dimensionlessRestitutionRef(law, c, true);
      ASSERT_NEAR(ref, bv::dimensionlessRestitutionRef(law, c, true, 1e-9), 1e-9) << "reference not converged";
      EXPECT_NEAR(ref, e, 1e-6) << lawName(law) << " e=" << e << " c=" << c << ": core's calibration vs DP45";
    }
    EXPECT_EQ(dampingForRestitution(law, 1.0), 0.0);
    EXPECT_NEAR(restitutionForDamping(law, 0.0), 1.0, 1e-9);
  }
  // Monotone: more damping, less restitution.
  EXPECT_GT(restitutionForDamping(NormalLaw::Hertz, 0.1), restitutionForDamping(NormalLaw::Hertz, 0.2));
  EXPECT_THROW(dampingForRestitution(NormalLaw::Hertz, 0.0), InputError);
  EXPECT_THROW(dampingForRestitution(NormalLaw::Hertz, 1.5), InputError);
}

// (d) The linear law's calibration against the closed form of the clipped linear collision
// (X = e^(-ct/2) sin(wt)/w until X + cX' = 0), and the DP45 reference against the same closed
// form. Tolerance 1e-6 as in DampingRestitutionRoundTrip (core's RK4 should be good to
// ~1e-8); the DP45 reference agrees with the closed form to 1e-9.
// Currently FAILS by 1e-6..1e-5 (core bug, contact_laws.cpp dimensionlessRestitution: the
// acceleration returns 0 for x <= 0, so the first RK4 stage at (X, X') = (0, 1) misses the
// linear law's jump force c X' at first touch; e comes out ~h c/6 too high).
TEST(Collision, LinearCalibrationMatchesClosedForm) {
  for (double e : {0.3, 0.5, 0.7, 0.87, 0.95, 0.99}) {
    const double c = dampingForRestitution(NormalLaw::Linear, e);
    const double exact = bv::linearClippedRestitutionExact(c);
    EXPECT_NEAR(bv::dimensionlessRestitutionRef(NormalLaw::Linear, c, true), exact, 1e-9) << "DP45 vs closed form";
    EXPECT_NEAR(exact, e, 1e-6) << "linear e=" << e << " c=" << c << ": core's calibration vs the closed form";
    std::printf("linear e=%.2f: c=%.8f gives exactly e=%.8f (%+.2e)\n", e, c, exact, exact - e);
  }
}

// (d, continued) The Hertz-Mindlin/Tsuji damping c = sqrt(5) |beta(e)| is the right constant
// for the UNCLIPPED collision (the force may pull at the end, the contact ends at xi = 0), but
// with the force clipped at zero (what the engine does) it gives a higher e: the clipping
// removes the attractive tail. The table printed is the size of the correction that
// dampingForRestitution applies. Tolerances: the unclipped reference is the same DP45 without
// the clipping (converged to 1e-9, checked by a 100x looser run), and the dem.md claim that sqrt(5)|beta| "gives back
// exactly" the target is checked at 1e-3 (the level at which dem.md quotes its comparisons);
// the clipping shift must be larger than 100x the reference error (1e-6) to count as real.
// Measured (clipped e from sqrt(5)|beta(e)|): 0.5 -> 0.5503 (+10 %), 0.7 -> 0.7182 (+2.6 %),
// 0.87 -> 0.8734 (+0.39 %), 0.95 -> 0.9505 (+0.05 %); the calibrated c is 18.5 %, 8.3 %,
// 3.0 % and 1.1 % above sqrt(5)|beta|.
TEST(Collision, ClippingCorrectionMatters) {
  for (double e : {0.5, 0.7, 0.87, 0.95}) {
    const double cTsuji = std::sqrt(5.0) * std::abs(beta(e));
    const double eClipped = restitutionForDamping(NormalLaw::Hertz, cTsuji);
    const double eClippedRef = bv::dimensionlessRestitutionRef(NormalLaw::Hertz, cTsuji, true);
    const double eUnclipped = bv::dimensionlessRestitutionRef(NormalLaw::Hertz, cTsuji, false);
    const double eUnclipped2 = bv::dimensionlessRestitutionRef(NormalLaw::Hertz, cTsuji, false, 1e-9);
    const double cCal = dampingForRestitution(NormalLaw::Hertz, e);
    std::printf("e=%.2f sqrt5|beta|=%.5f -> clipped e=%.6f (core) %.6f (DP45), unclipped e=%.6f; "
                "clipped-corrected c=%.5f (%+.2f %%)\n",
                e, cTsuji, eClipped, eClippedRef, eUnclipped, cCal, 100.0 * (cCal / cTsuji - 1));
    ASSERT_NEAR(eUnclipped, eUnclipped2, 1e-7) << "unclipped reference not converged";
    EXPECT_NEAR(eClipped, eClippedRef, 1e-6);
    EXPECT_NEAR(eUnclipped, e, 1e-3) << "sqrt(5)|beta(e)| should reproduce e without clipping";
    EXPECT_GT(eClipped - e, 1e-4) << "clipping should raise e measurably above the target";
    // For e <= 0.7 the shift is larger than the 0.5 % tolerance of test (a): without the
    // clipping correction (a) would fail there.
    if (e <= 0.7) {
      EXPECT_GT((eClipped - e) / e, 0.005) << "the clipping correction should matter at e=" << e;
    }
    EXPECT_GT(cCal, cTsuji) << "the clipped calibration needs more damping than sqrt(5)|beta|";
  }
}

