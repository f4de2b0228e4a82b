// Rolling on an incline (dem.md section 2 and 5.4 item 4): a free disc or sphere on a flat
// floor under gravity tilted by theta (the incline in its own frame).
//  - Friction high enough (mu = 1: no slip needs tan(theta) <= 3 mu for a disc, 3.5 mu for a
//    sphere): a = 2/3 g sin(theta) (Inertia::Disc), 5/7 g sin(theta) (Inertia::Sphere).
//  - EPSD rolling resistance (cap mu_r R* F_n, R* = r for a wall): a disc stays at rest for
//    tan(theta) < mu_r (torque balance m g sin(theta) r = mu_r r m g cos(theta)) and rolls
//    above it, with a = g (sin(theta) - mu_r cos(theta)) / (1 + I/(m r^2)).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bulkshift/core/model.hpp"
#include "bulkshift/core/step.hpp"
#include "validation_util.hpp"

using namespace bulkshift::core;
namespace bv = bulkshift::validation;

namespace {

constexpr double kD = 0.01;  // m
constexpr double kR = 0.5 * kD;
constexpr double kG = 9.81;

struct Slope : bv::SingleRun {
  double theta = 0.0;
};

// E = 1e7 Pa (static overlap xi/r = 1.4e-3), e = 0.5, mu = 1, automatic dt at 0.1 m/s.
Slope makeSlope(double tanTheta, Inertia inertia, double muR) {
  WorldSpec w = bv::singleDiscWorld(1.0, muR, -0.5, 2.0);
  w.contact.normal = NormalLaw::Hertz;
  w.contact.tangential = TangentialLaw::Mindlin;
  w.contact.rolling = muR > 0.0 ? RollingLaw::Epsd : RollingLaw::None;
  w.particles.inertia = inertia;
  w.particles.size.dMin = w.particles.size.dMax = kD;
  Slope s;
  s.theta = std::atan(tanTheta);
  w.gravity = {kG * std::sin(s.theta), -kG * std::cos(s.theta)};
  w.solver.impactSpeed = 0.1;
  s.model = compile(w);
  const MassProps mp = s.model->massOf(kR, 0);
  const MaterialSpec& mat = w.materials[0];
  const double eStar = bv::effectiveModulus(mat.youngsModulus, mat.poissonRatio, mat.youngsModulus, mat.poissonRatio);
  const double xi = bv::hertzStaticOverlap(eStar, kR, mp.mass * kG * std::cos(s.theta));
  s.state.addParticle(kR, mp.mass, mp.inertia, 0, 0.0, kR - xi);
  s.state.gravity = w.gravity;
  s.ws = makeWorkspace(*s.model);
  s.in.gravity = w.gravity;
  return s;
}

double measureAcceleration(Slope& s) {
  s.run(0.1);
  const double t1 = s.state.time, v1 = s.state.vx[0];
  s.run(0.3);
  return (s.state.vx[0] - v1) / (s.state.time - t1);
}

}  // namespace

// Rolling without slip, tan(theta) = 0.3, mu = 1. Tolerance 1 %: Verlet integrates the
// constant-force rolling motion exactly; what differs from the rigid-body result is that
// the contact arm is R - xi/2 (the centre of the overlap), which changes I/(m arm^2) by
// xi/R = 1.4e-3 and a by ~0.1 %; the tangential spring's start-up oscillation is damped by
// 0.1 s. A sliding contact (mu_d cap reached) or a wrong inertia (disc vs sphere differ by
// 7 %) fails by far. Also checks no slip: |v + omega R| < 1 % of v.
TEST(Rolling, RollsWithoutSlipDiscAndSphere) {
  for (Inertia inertia : {Inertia::Disc, Inertia::Sphere}) {
    Slope s = makeSlope(0.3, inertia, 0.0);
    const double a = measureAcceleration(s);
    const double k = inertia == Inertia::Disc ? 2.0 / 3.0 : 5.0 / 7.0;
    const double aTheory = k * kG * std::sin(s.theta);
    const double slip = s.state.vx[0] + s.state.omega[0] * kR;
    std::printf("%s: a = %.5f m/s^2, theory %.5f (%+.2e); slip speed %.2e of v\n",
                inertia == Inertia::Disc ? "disc  " : "sphere", a, aTheory, a / aTheory - 1,
                slip / s.state.vx[0]);
    EXPECT_NEAR(a, aTheory, 0.01 * aTheory) << (inertia == Inertia::Disc ? "disc" : "sphere");
    EXPECT_LT(std::abs(slip), 0.01 * std::abs(s.state.vx[0])) << "must roll without slipping";
  }
}

// EPSD, mu_r = 0.3. Below the threshold (tan(theta) = 0.2) the disc stays put: after a 0.5 s
// start-up (the tangential and rolling springs load: r M/k_r ~ 5 um), it moves by less than
// 1e-3 d over 5 s. As in incline_test: a spring-held equilibrium is static up to round-off,
// while a creeping (CDT or viscous) rolling law would move by orders of magnitude more.
// Above it (tan(theta) = 0.4) the disc rolls with a = g (sin - mu_r cos)/(1 + I/(m r^2)):
// with the cap at full mobilisation the rolling torque is exactly mu_r R* F_n. Tolerance 1 %:
// the arm conventions (cap arm R* = r, friction arm r - xi/2) shift a by (xi/2r) mu_r
// cos/(sin - mu_r cos) ~ 0.25 %; the rest is exact as above.
TEST(Rolling, EpsdHoldsBelowAndRollsAboveThreshold) {
  const double muR = 0.3;
  {
    Slope s = makeSlope(0.2, Inertia::Disc, muR);
    s.run(0.5);
    const double x0 = s.state.x[0];
    s.run(5.0);
    const double dx = s.state.x[0] - x0;
    std::printf("epsd mu_r=0.3 tan=0.2: start-up %.3e m, then %.3e m in 5 s (%.2e d), omega %.2e rad/s\n", x0, dx,
                dx / kD, s.state.omega[0]);
    EXPECT_LT(std::abs(dx), 1e-3 * kD) << "EPSD must hold the disc below tan(theta) = mu_r";
    EXPECT_LT(std::abs(x0), 1e-3 * kD);
  }
  {
    Slope s = makeSlope(0.4, Inertia::Disc, muR);
    const double a = measureAcceleration(s);
    const double aTheory = kG * (std::sin(s.theta) - muR * std::cos(s.theta)) / 1.5;
    std::printf("epsd mu_r=0.3 tan=0.4: a = %.5f m/s^2, theory %.5f (%+.2e)\n", a, aTheory, a / aTheory - 1);
    EXPECT_NEAR(a, aTheory, 0.01 * aTheory);
  }
}
