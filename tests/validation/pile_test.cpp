// A static heap keeps its slope (dem.md section 4 and 5.4 items 4 and 6): with a tangential
// history spring and EPSD rolling resistance, a pile of polydisperse round particles on a
// rough flat base must be truly static, not creeping towards flat.
// The heap is made by a column collapse: pour into a narrow box (left wall, floor, a "gate"
// wall at x = 0.12 m), then compile a second Model from the same spec without the gate and
// continue with the same State (a Model is immutable, a State is not tied to one; a fresh
// Workspace and forcesValid = false make the first step rebuild the lists and forces
// against the new walls; history on the removed gate segment is dropped at that rebuild
// because the gate is the last polyline, so the other segments keep their indices).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bulkshift/core/contact_laws.hpp"
#include "bulkshift/core/model.hpp"
#include "bulkshift/core/packing.hpp"
#include "bulkshift/core/step.hpp"
#include "validation_util.hpp"

using namespace bulkshift::core;
namespace bv = bulkshift::validation;

namespace {

constexpr double kGate = 0.12;   // m, column width
constexpr double kFloor = 0.8;   // m, floor length
constexpr double kHeight = 0.4;  // m, wall height

WorldSpec pileSpec(bool withGate, TangentialLaw law) {
  WorldSpec w = defaultWorldSpec();
  MaterialSpec mat = defaultMaterial();  // E = 1e7 Pa: overlap < 1 % of d under the heap
  mat.restitution = 0.5;
  mat.frictionStatic = mat.frictionDynamic = 0.5;
  mat.rollingFriction = 0.3;
  w.materials = {mat, mat};  // the floor is as rough as the grains
  w.container.walls = {Polyline{{{0.0, kHeight}, {0.0, 0.0}, {kFloor, 0.0}}, false, "left wall and floor"}};
  if (withGate) {
    w.container.walls.push_back(Polyline{{{kGate, 0.0}, {kGate, kHeight}}, false, "gate"});
    w.container.interior = {{0.0, 0.0}, {kGate, 0.0}, {kGate, kHeight}, {0.0, kHeight}};
  } else {
    w.container.interior = {{0.0, 0.0}, {kFloor, 0.0}, {kFloor, kHeight}, {0.0, kHeight}};
  }
  w.container.wallMaterial = 1;
  w.contact.normal = NormalLaw::Hertz;
  w.contact.tangential = law;
  w.contact.rolling = RollingLaw::Epsd;
  w.particles.size.dMin = 8e-3;  // +-20 % polydisperse: no crystallisation (dem.md section 4)
  w.particles.size.dMax = 12e-3;
  w.particles.inertia = Inertia::Sphere;
  return w;
}

struct Slope {
  double angleDeg = 0.0;
  double x0 = 0.0, x1 = 0.0;  // the fitted range
  std::vector<int> bins;      // the bins used
};

// Free-surface profile (core::surfaceProfile, bins of ~1.5 d over the floor) and a least-
// squares line through the bins on the flank: heights between 20 % and 80 % of the highest
// bin, which leaves out the flat top against the wall and the toe. The bins chosen at t0 are
// reused later, so both fits see the same part of the heap.
Slope fitSlope(const Model& m, const State& s, const std::vector<int>* use = nullptr) {
  const int nBins = static_cast<int>(kFloor / (1.5 * m.dMean));
  const std::vector<double> top = surfaceProfile(m, s, nBins);
  double hmax = 0.0;
  for (double h : top)
    if (!std::isnan(h)) hmax = std::max(hmax, h);
  Slope out;
  if (use) {
    out.bins = *use;
  } else {
    for (int b = 0; b < nBins; ++b)
      if (!std::isnan(top[b]) && top[b] > 0.2 * hmax && top[b] < 0.8 * hmax) out.bins.push_back(b);
  }
  std::vector<double> xs, hs;
  for (int b : out.bins) {
    if (std::isnan(top[b])) continue;
    xs.push_back((b + 0.5) * kFloor / nBins);
    hs.push_back(top[b]);
  }
  if (xs.size() >= 2) {
    out.angleDeg = -std::atan(bv::fitSlope(xs, hs)) * kRadToDeg;
    out.x0 = xs.front();
    out.x1 = xs.back();
  }
  return out;
}

struct PileResult {
  double slope0 = 0, slope1 = 0, maxMove = 0, dMean = 0;
  bool ok = false;
};

PileResult runPile(TangentialLaw law, double settleMax, double hold) {
  PileResult r;
  auto mGate = compile(pileSpec(true, law));
  State s;
  {
    auto ws = makeWorkspace(*mGate);
    PackingSpec p;
    p.fillHeight = 0.2;  // aspect ratio H/L = 1.7
    p.seed = 2;
    p.keThreshold = 1e-5;
    pourAndSettle(*mGate, p, s, *ws);
  }
  std::printf("column: %zu particles, %.2f s simulated, dt %.2e s\n", s.size(), s.time, mGate->dt);
  // Remove the gate: a new Model without it, the same State.
  auto m = compile(pileSpec(false, law));
  EXPECT_EQ(m->dt, mGate->dt) << "same spec, same automatic time step";
  s.forcesValid = false;
  auto ws = makeWorkspace(*m);
  StepInputs in;
  in.gravity = m->spec.gravity;
  const double tOpen = s.time;
  const bool settled = settle(*m, s, *ws, in, 1e-7, settleMax);
  if (law == TangentialLaw::Mindlin) {
    EXPECT_TRUE(settled) << "the collapsed column did not settle within " << settleMax << " s";
  }
  const Slope a = fitSlope(*m, s);
  double xmax = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) xmax = std::max(xmax, s.x[k] + s.radius[k]);
  std::printf("heap after %.2f s: runout %.3f m, slope %.2f deg over x = %.3f..%.3f m (%zu bins)\n", s.time - tOpen,
              xmax, a.angleDeg, a.x0, a.x1, a.bins.size());
  EXPECT_GE(a.bins.size(), 5u) << "too few bins on the flank to fit a slope";
  EXPECT_GT(a.angleDeg, 5.0) << "the collapse should leave a heap, not a flat layer";
  if (a.bins.size() < 5 || !(a.angleDeg > 5.0)) return r;
  const std::vector<double> x0 = s.x, y0 = s.y;
  const std::vector<std::uint32_t> id0 = s.id;
  const double t0 = s.time;
  while (s.time - t0 < hold) step(*m, s, *ws, in);
  const Slope b = fitSlope(*m, s, &a.bins);
  // Largest displacement, matched by persistent id (the arrays are re-sorted).
  std::vector<std::size_t> where(s.nextId, 0);
  for (std::size_t k = 0; k < s.size(); ++k) where[s.id[k]] = k;
  double maxMove = 0.0;
  for (std::size_t k = 0; k < id0.size(); ++k) {
    const std::size_t j = where[id0[k]];
    maxMove = std::max(maxMove, std::hypot(s.x[j] - x0[k], s.y[j] - y0[k]));
  }
  std::printf("%s: after %.0f s more: slope %.2f deg (change %+.3f deg), largest particle displacement %.3e m "
              "(%.2e d), KE %.2e J\n",
              std::string(lawName(law)).c_str(), hold, b.angleDeg, b.angleDeg - a.angleDeg, maxMove, maxMove / m->dMean,
              kineticEnergy(s));
  r.slope0 = a.angleDeg;
  r.slope1 = b.angleDeg;
  r.maxMove = maxMove;
  r.dMean = m->dMean;
  r.ok = true;
  return r;
}

}  // namespace

// Bound: the slope changes by less than 0.5 deg over 10 s. Why 0.5 deg: both fits use the same
// bins, so surface roughness does not enter the change; tilting the fitted line (flank of
// L ~ 0.24 m) by 0.5 deg moves its ends by L/2 tan(0.5 deg) ~ 1 mm = 0.1 d, so the bound
// flags any real rearrangement of the surface grains, while a spring-held heap moves by
// microns. A creeping heap (the viscous law, dem.md section 4) flattens by degrees
// (ViscousLawHeapCreeps below). Also bounded at 0.1 d is the largest displacement of any
// particle, which for a static heap should be microns (elastic adjustments).
// Measured: 16.40 deg -> 16.40 deg (change < 1e-3 deg), largest displacement 2.9 um = 3e-4 d.
TEST(Pile, HeapKeepsItsSlope) {
  const PileResult r = runPile(TangentialLaw::Mindlin, 8.0, 10.0);
  ASSERT_TRUE(r.ok);
  EXPECT_LT(std::abs(r.slope1 - r.slope0), 0.5);
  EXPECT_LT(r.maxMove, 0.1 * r.dMean);
}

// Negative control: the same construction and measurement with the seed's viscous
// tangential law (no static friction; same EPSD rolling resistance), which cannot hold a
// heap (dem.md section 4): it never reaches the settling threshold (it is stopped after 2 s)
// and its slope keeps falling. It must change by more than the 0.5 deg bound within 3 s,
// showing that the bound above is not too loose to see creep (measured: 13.4 -> 8.8 deg in
// 3 s, grains moving 3 d; over 10 s after an 8 s collapse: 8.3 -> 4.5 deg, 7 d).
TEST(Pile, ViscousLawHeapCreeps) {
  const PileResult r = runPile(TangentialLaw::ViscousCoulomb, 2.0, 3.0);
  ASSERT_TRUE(r.ok);
  EXPECT_GT(std::abs(r.slope1 - r.slope0), 0.5) << "the viscous law should visibly flatten the heap";
  EXPECT_GT(r.maxMove, 0.1 * r.dMean);
}
