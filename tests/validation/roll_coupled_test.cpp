// The hull coupled to a DEM cargo (assess/roll.hpp, granular mode): the frozen limit and the
// energy balance. A small hold (0.12 m x 0.08 m, about 150 soft 5 mm grains, E = 1 MPa,
// so dt ~ 2e-5 s) in the seed's box barge (wall-sided restoring callback, as roll_test.cpp),
// the slice scaled to half the displacement (S = cargo mass / slice mass). Runtime about
// 30-60 s on one core.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bulkshift/assess/roll.hpp"
#include "small_hold.hpp"
#include "validation_util.hpp"

using namespace bulkshift;
using namespace bulkshift::assess;
using core::kDegToRad;
using core::kPi;
using core::Vec2;

namespace {

constexpr double kG = 9.81;
constexpr double kB = 0.34, kT = 0.11, kKG = 0.11, kL = 2.0;
const double kDelta = 1000.0 * kL * kB * kT;
const double kBM = kB * kB / (12.0 * kT);
const double kGM = kT / 2.0 + kBM - kKG;

double wallSidedGz(double phi) {
  const double t = std::tan(phi);
  return std::sin(phi) * (kGM + 0.5 * kBM * t * t);
}

/// The barge: total restoring Delta g GZ (wall-sided), with the cargo's weight moment
/// (rigid equivalent of the packing) taken out of the hull part.
HullRoll barge(const RigidCargo& c, double zeta) {
  HullRoll h;
  h.addedInertia = 0.38;
  h.inertia = 1.422 - h.addedInertia - c.inertia;
  h.restoring = [c](double p) { return kDelta * kG * wallSidedGz(p) + c.weightMoment(p, kG); };
  const double k = kDelta * kG * kGM;
  h.b1 = dampingFromRatio(zeta, k, 1.422);
  return h;
}

}  // namespace

// A granular cargo that cannot move must give the frozen phi(t). Honest "cannot move":
// the same DEM, the same packing, but with friction mu = 5 and rolling resistance mu_r = 1,
// rolled well below any failure angle (about 6 deg), so the grains only deform elastically
// (contacts of ~1e-4 d) and the cargo moment is the rigid one plus the bed's elastic
// response, whose frequencies (~1e3 rad/s) are far above the roll's. The frozen run uses the
// packing's rigid equivalent (same mass, CoM, inertia about O, spins included).
TEST(RollCoupled, ImmovableGranularCargoGivesTheFrozenRoll) {
  NullProgress np;
  CancelToken cancel;
  GranularCargo g;
  g.fill(validation::smallHoldWorld(5.0, 1.0), validation::smallHoldFill(), 0.5 * kDelta, kL, np, cancel);
  const RigidCargo rigid = g.rigidEquivalent();
  ASSERT_NEAR(rigid.mass, 0.5 * kDelta, 1e-9 * kDelta);
  const HullRoll hull = barge(rigid, 0.02);
  Excitation x;
  x.omega = 3.5;
  x.amplitude = 0.01;
  x.displacement = kDelta;
  x.gm = kGM;
  x.gravity = kG;
  RollRunSettings set;
  set.duration = 6.0;
  set.phi0 = 3.0 * kDegToRad;
  set.sampleInterval = 0.01;
  const RollSeries gran = simulateRoll(hull, x, rigid, &g, set, np, cancel, kG);
  set.timeStep = gran.timeStep;  // the same step, so only the cargo model differs
  const RollSeries froz = simulateRoll(hull, x, rigid, nullptr, set, np, cancel, kG);
  ASSERT_EQ(gran.samples.size(), froz.samples.size());
  double maxDiff = 0.0, maxPhi = 0.0;
  for (std::size_t k = 0; k < gran.samples.size(); ++k) {
    maxDiff = std::max(maxDiff, std::abs(gran.samples[k].phi - froz.samples[k].phi));
    maxPhi = std::max(maxPhi, std::abs(froz.samples[k].phi));
  }
  std::printf("frozen limit: max |phi_granular - phi_frozen| = %.3e rad = %.3f %% of max |phi| %.2f deg; moving %.3f\n",
              maxDiff, 100 * maxDiff / maxPhi, maxPhi / kDegToRad, gran.samples.back().movingFraction);
  // 2 %: the figure, of the largest roll angle.
  EXPECT_LT(maxDiff, 0.02 * maxPhi);
  // And the cargo indeed did not move: CoM shift below a hundredth of a grain diameter.
  EXPECT_LT((gran.samples.back().cargoCom - gran.samples.front().cargoCom).norm(), 5e-5);
  EXPECT_LT(gran.energyResidualFraction, 0.01);

  // The largest overlap the run reports (RollSeries::maxOverlapRatio), against the static
  // Hertz overlap 4/3 E* sqrt(R*) xi^1.5 = W (validation_util.hpp). Below: the floor carries
  // the bed's weight, so its most loaded contact carries at least the mean, well over one
  // grain's weight (the bed is about 6 grains deep), and the overlap of the lightest grain
  // under its own weight on the floor is a lower bound. Above: no contact of a bed rolling
  // 3-6 deg carries the whole cargo's weight (about 150 grains); if one did, the bed would be
  // held up by a single contact. The ratio is the overlap over the smaller diameter; the
  // bound above takes the softest case, two of the smallest grains (R* = r_min / 2). The walls
  // and the grains are the same material here.
  // A copy: the world is a temporary.
  const core::MaterialSpec mat = validation::smallHoldWorld(5.0, 1.0).materials.at(0);
  const double eStar = validation::effectiveModulus(mat.youngsModulus, mat.poissonRatio, mat.youngsModulus, mat.poissonRatio);
  double mMin = 1e300, mTotal = 0.0, rMin = 1e300;
  for (std::size_t k = 0; k < g.state.size(); ++k) {
    mMin = std::min(mMin, 1.0 / g.state.invMass[k]);
    mTotal += 1.0 / g.state.invMass[k];
    rMin = std::min(rMin, g.state.radius[k]);
  }
  const double lower = validation::hertzStaticOverlap(eStar, rMin, mMin * kG) / (2.0 * rMin);
  const double upper = validation::hertzStaticOverlap(eStar, 0.5 * rMin, mTotal * kG) / (2.0 * rMin);
  std::printf("largest overlap %.3e of a diameter at t = %.3f s; bounds %.3e (lightest grain's weight) - %.3e (the "
              "whole bed's weight)\n",
              gran.maxOverlapRatio, gran.maxOverlapTime, lower, upper);
  EXPECT_GT(gran.maxOverlapRatio, lower);
  EXPECT_LT(gran.maxOverlapRatio, upper);
  EXPECT_GE(gran.maxOverlapTime, 0.0);
  EXPECT_LE(gran.maxOverlapTime, set.duration + 1e-9);
  EXPECT_EQ(froz.maxOverlapRatio, 0.0) << "a frozen cargo has no contacts";
}

// No damping, no waves: hull kinetic + hull potential (the integral of M_R) + cargo kinetic,
// potential and elastic energy + the DEM's dissipation ledger stays constant. The cargo
// here is mobile (mu = 0.3, no rolling resistance, rolled from 25 deg, above its heap angle),
// so energy really flows from the hull into the grains and is dissipated.
TEST(RollCoupled, EnergyIsConservedWithoutDampingAndWaves) {
  NullProgress np;
  CancelToken cancel;
  GranularCargo g;
  g.fill(validation::smallHoldWorld(0.3, 0.0), validation::smallHoldFill(), 0.5 * kDelta, kL, np, cancel);
  const RigidCargo rigid = g.rigidEquivalent();
  const HullRoll hull = barge(rigid, 0.0);
  RollRunSettings set;
  set.duration = 20.0;
  set.phi0 = 25.0 * kDegToRad;
  set.sampleInterval = 0.01;
  const RollSeries s = simulateRoll(hull, Excitation{}, rigid, &g, set, np, cancel, kG);
  const auto& last = s.samples.back();
  std::printf("energy: input %.4f J, contact dissipation %.4f J, max |residual| %.3e J = %.4f %% of input; CoM shift %.4f m\n",
              s.energyInput, last.contactDissipation, s.maxAbsResidual, 100 * s.energyResidualFraction,
              (last.cargoCom - s.samples.front().cargoCom).norm());
  // The test means something only if the grains took a real share of the energy.
  EXPECT_GT(last.contactDissipation, 0.01 * s.energyInput);
  // 0.5 %: the figure over 20 s.
  EXPECT_LT(s.energyResidualFraction, 0.005);
}
