// Sliding block on an incline (dem.md 5.4 item 3 and section 4): a single disc with its
// rotation locked (huge moment of inertia) on a flat floor, under gravity tilted by theta
// (g = 9.81 (sin theta, -cos theta)), which is the incline seen in its own frame.
//  - Mindlin spring + Coulomb cap: no creep below tan(theta) = mu; above it the disc slides
//    with a = g (sin theta - mu cos theta).
//  - The seed's viscous law (ViscousCoulomb) has no static friction: below the threshold it
//    creeps at the steady speed u* = W / gamma_s, W = m g sin(theta) (dem.md section 4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bulkshift/core/contact_laws.hpp"
#include "bulkshift/core/model.hpp"
#include "bulkshift/core/step.hpp"
#include "validation_util.hpp"

using namespace bulkshift::core;
namespace bv = bulkshift::validation;

namespace {

constexpr double kD = 0.01;  // m, disc diameter
constexpr double kR = 0.5 * kD;
constexpr double kG = 9.81;

struct Incline : bv::SingleRun {
  double mass = 0.0;
};

// Soft-ish material (E = 1e7 Pa: static overlap 0.15 % of d), e = 0.5 to damp the start-up
// transient; the automatic dt at impact speed 0.1 m/s (the disc never impacts anything).
Incline makeIncline(double tanTheta, double mu, TangentialLaw law, double gammaS = 0.0) {
  WorldSpec w = bv::singleDiscWorld(mu, 0.0, -0.5, 2.0);
  if (gammaS > 0.0) w.materials[0].gammaS = w.materials[1].gammaS = gammaS;
  w.contact.normal = NormalLaw::Hertz;
  w.contact.tangential = law;
  w.contact.rolling = RollingLaw::None;
  w.particles.inertia = Inertia::Disc;
  w.particles.size.dMin = w.particles.size.dMax = kD;
  const double theta = std::atan(tanTheta);
  w.gravity = {kG * std::sin(theta), -kG * std::cos(theta)};
  w.solver.impactSpeed = 0.1;
  Incline inc;
  inc.model = compile(w);
  const MassProps mp = inc.model->massOf(kR, 0);
  inc.mass = mp.mass;
  // Start at the static normal overlap, at rest, rotation locked: I = 1e12 m r^2.
  const MaterialSpec& mat = w.materials[0];
  const double eStar = bv::effectiveModulus(mat.youngsModulus, mat.poissonRatio, mat.youngsModulus, mat.poissonRatio);
  const double xi = bv::hertzStaticOverlap(eStar, kR, mp.mass * kG * std::cos(theta));
  inc.state.addParticle(kR, mp.mass, 1e12 * mp.mass * kR * kR, 0, 0.0, kR - xi);
  inc.state.gravity = w.gravity;
  inc.ws = makeWorkspace(*inc.model);
  inc.in.gravity = w.gravity;
  return inc;
}

}  // namespace

// Below the threshold (mu = 0.5, tan(theta) = 0.4) the Mindlin spring holds: after a 0.5 s
// start-up (the disc starts at rest with an unloaded spring; the first overshoot of the
// loading oscillation exceeds mu F_n and slips a little, then the spring holds W/k_t =
// 2.2 um; measured start-up displacement 3.4 um), the disc moves by less than 1e-3 d = 10 um
// over 10 s (measured: 2e-10 m).
// Why 1e-3 d: a sticking spring is a static equilibrium, so the displacement should be zero
// up to round-off; a creeping law moves by u* x 10 s, which even for the stiffest stable
// dashpot (gamma_s dt/m ~ 1, u* ~ g dt sin(theta) ~ 1e-4 m/s here) is ~1e-3 m = 0.1 d, 100x
// above the bound. The bound also sits well below the spring's own static deflection change
// that any slip event would produce.
TEST(Incline, MindlinHoldsBelowFrictionAngle) {
  Incline inc = makeIncline(0.4, 0.5, TangentialLaw::Mindlin);
  inc.run(0.5);
  const double x0 = inc.state.x[0];
  inc.run(10.0);
  const double dx = inc.state.x[0] - x0;
  std::printf("mindlin tan=0.4 mu=0.5: start-up displacement %.3e m, creep over 10 s %.3e m (%.2e d), dt %.2e s, "
              "|omega| %.1e\n",
              x0, dx, dx / kD, inc.model->dt, std::abs(inc.state.omega[0]));
  EXPECT_LT(std::abs(dx), 1e-3 * kD);
  EXPECT_LT(std::abs(x0), 1e-3 * kD) << "the start-up (W/k_t plus one small slip) should be a few um";
}

// Above the threshold (tan(theta) = 0.7 > mu = 0.5) the disc slides with
// a = g (sin theta - mu cos theta) = 1.60 m/s^2. Measured from the velocity change between
// 0.1 s and 0.4 s. Tolerance 1 %: while sliding the Mindlin law applies exactly mu_d F_n
// (the spring is truncated and the dashpot dropped), F_n = m g cos(theta) once the normal
// start-up oscillation (period ~1 ms, e = 0.5) has decayed, and Verlet integrates a constant
// force exactly; the expected error is round-off. 1 % still catches a wrong cap (mu_s
// instead of mu_d, or the dashpot kept in the cap, about 10 % here).
TEST(Incline, MindlinSlidesAboveFrictionAngle) {
  const double tanTheta = 0.7, mu = 0.5;
  Incline inc = makeIncline(tanTheta, mu, TangentialLaw::Mindlin);
  inc.run(0.1);
  const double t1 = inc.state.time, v1 = inc.state.vx[0];
  inc.run(0.3);
  const double a = (inc.state.vx[0] - v1) / (inc.state.time - t1);
  const double theta = std::atan(tanTheta);
  const double aTheory = kG * (std::sin(theta) - mu * std::cos(theta));
  std::printf("mindlin tan=0.7 mu=0.5: a = %.5f m/s^2, theory %.5f (%+.2e)\n", a, aTheory, a / aTheory - 1);
  EXPECT_NEAR(a, aTheory, 0.01 * aTheory);
  EXPECT_LT(std::abs(inc.state.y[0] - kR), 0.01 * kD) << "the disc must stay on the floor";
}

// The seed's viscous law below the threshold: F_t = -min(gamma_s |u|, mu F_n) sign(u) is zero
// at zero slip, so the disc creeps at u* = W / gamma_s (dem.md section 4). With gamma_s =
// 2 N s/m (gamma_s dt/m = 0.07, well inside the explicit stability limit) u* = 1.9 mm/s:
// 1.9 d in 10 s. Measured as the mean speed over 10 s after 0.5 s. Tolerance 1 %: at steady
// creep the velocity is constant, so the dashpot (evaluated at the predicted velocity) is
// exact and m a = W - gamma_s u = 0 gives u* exactly; the relaxation time m/gamma_s = 0.5 ms
// is negligible against the 10 s window. Also with the default gamma_s (= the normal dashpot
// eta_n = c(e) sqrt(m k_sec) at the static overlap), documenting the creep a user gets.
TEST(Incline, ViscousCoulombCreepsBelowFrictionAngle) {
  const double tanTheta = 0.4, mu = 0.5, theta = std::atan(tanTheta);
  for (double gammaS : {2.0, 0.0}) {
    Incline inc = makeIncline(tanTheta, mu, TangentialLaw::ViscousCoulomb, gammaS);
    const double w = inc.mass * kG * std::sin(theta);
    double gs = gammaS;
    if (gs == 0.0) {
      const double eStar = bv::effectiveModulus(1e7, 0.3, 1e7, 0.3);
      const double xi = bv::hertzStaticOverlap(eStar, kR, inc.mass * kG * std::cos(theta));
      const double kSec = 4.0 / 3.0 * eStar * std::sqrt(kR * xi);
      gs = dampingForRestitution(NormalLaw::Hertz, 0.5) * std::sqrt(inc.mass * kSec);
    }
    const double uStar = w / gs;
    inc.run(0.5);
    const double x0 = inc.state.x[0], t0 = inc.state.time;
    inc.run(10.0);
    const double u = (inc.state.x[0] - x0) / (inc.state.time - t0);
    std::printf("viscous tan=0.4 gamma_s=%.4g N s/m%s: creep %.4e m/s, u* = W/gamma_s = %.4e m/s (%+.2e); "
                "%.2f d in 10 s; gamma_s dt/m = %.3f\n",
                gs, gammaS == 0.0 ? " (default = eta_n)" : "", u, uStar, u / uStar - 1, u * 10.0 / kD,
                gs * inc.model->dt / inc.mass);
    EXPECT_GT(u * 10.0, 1e-3 * kD) << "the viscous law must creep (it has no static friction)";
    EXPECT_NEAR(u, uStar, 0.01 * uStar);
  }
}
