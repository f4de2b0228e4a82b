// Hull hydrostatics (assess/hull.hpp) against closed forms: box KB/BM, the wall-sided GZ
// formula, the box on its side, the box past bilge emergence (a triangle), the bilge-radius
// area, rigid-motion invariance, a non-convex section against an independent fan
// triangulation, and the vessel file's error messages. docs/hydrostatics.md quotes the
// figures. Every tolerance is stated where it is used, with the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bulkshift/assess/hull.hpp"
#include "bulkshift/core/diagnostics.hpp"

using namespace bulkshift;
using assess::Vec2;
using assess::RollAxis;

namespace {

constexpr double kPi = core::kPi;
constexpr double kDeg = core::kDegToRad;

assess::Vessel makeVessel(assess::HullSection hull, double draft, double length = 1.0, double rho = 1000.0) {
  assess::Vessel v;
  v.name = "test";
  v.hull = std::move(hull);
  v.length = length;
  v.waterDensity = rho;
  v.gravity = 9.81;
  v.draft = draft;
  const double disp = assess::immersedSection(v.hull, draft, 0.0, 0.0).area * v.massPerArea();
  v.hullMass = 0.5 * disp;
  v.hullCentreOfGravity = Vec2(0.0, 0.5 * v.hull.depth);
  v.hullRadiusOfGyration = 0.3 * v.hull.beam;
  return v;
}

/// The seed's barge (roll.md 2.3): B 0.34, D 0.30, T 0.11 m, L 2 m, fresh water.
assess::Vessel seedBarge() { return makeVessel(assess::boxSection(0.34, 0.30), 0.11, 2.0, 1000.0); }

double rel(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-300); }

std::string sourceDir() {
  const char* s = std::getenv("BULKSHIFT_SOURCE_DIR");
  return s ? s : ".";
}

}  // namespace

// Box upright: KB = T/2, BM = B^2/(12 T), displacement rho L B T. The shoelace sum of a
// 4-vertex rectangle and the waterline chord sums are a handful of roundings, so 1e-12
// relative is ~1000x the expected error and still catches any formula slip.
TEST(Hydrostatics, BoxUprightExact) {
  for (const auto& [B, D, T] : {std::tuple{0.34, 0.30, 0.11}, std::tuple{32.0, 18.5, 10.5}, std::tuple{1.0, 3.0, 2.9}}) {
    const assess::Vessel v = makeVessel(assess::boxSection(B, D), T, 2.0, 1025.0);
    const assess::Hydrostatics h = assess::uprightHydrostatics(v, T);
    EXPECT_LT(rel(h.kb, T / 2), 1e-12);
    EXPECT_LT(rel(h.bm, B * B / (12 * T)), 1e-12);
    EXPECT_LT(rel(h.km, T / 2 + B * B / (12 * T)), 1e-12);
    EXPECT_LT(rel(h.displacement, 1025.0 * 2.0 * B * T), 1e-12);
    EXPECT_LT(rel(h.waterplaneBreadth, B), 1e-12);
    EXPECT_LT(rel(h.waterplaneInertia, 2.0 * B * B * B / 12), 1e-12);
    EXPECT_NEAR(h.tcb, 0.0, 1e-15 * B);
    // The root find inverts it: offset to 1e-13 of the extent (hydrostatics.cpp).
    EXPECT_LT(rel(assess::draftForDisplacement(v, h.displacement), T), 1e-12);
  }
}

// Wall-sided formula GZ = sin(phi) (GM + BM tan^2(phi) / 2). For a box it is exact (not an
// approximation) until the first of bilge emergence / deck-edge immersion, so we demand far
// better than the issue's 0.1 %: 1e-9 relative (the free-floating root find stops at 1e-13
// of the extent in the waterline offset, i.e. ~1e-14 m here, against GZ >= 6e-4 m at 1 deg).
// Fixed axis and free floating agree there because the immersed and emerged wedges of a
// wall-sided section heeled about O are congruent triangles: the displaced area stays A0,
// the free-floating rise is zero and the two formulations are the same computation. The
// agreement is therefore checked to the same 1e-9, with the rise below 1e-12 of D and the
// axis reaction below 1e-12 of the weight.
TEST(Hydrostatics, BoxWallSidedFormula) {
  const assess::Vessel v = seedBarge();
  const double B = 0.34, D = 0.30, T = 0.11, KG = 0.110;
  const double disp = 1000.0 * 2.0 * B * T;
  const double BM = B * B / (12 * T), GM = T / 2 + BM - KG;
  const double phiB = std::atan(T / (B / 2)), phiD = std::atan((D - T) / (B / 2));
  const double limit = std::min(phiB, phiD);
  assess::GzOptions o;
  o.maxHeel = 90 * kDeg;
  o.step = 0.5 * kDeg;
  const assess::GzCurve c = assess::gzCurve(v, disp, KG, o);
  EXPECT_LT(rel(c.gm, GM), 1e-12);
  int checked = 0;
  for (const auto& p : c.points) {
    if (p.heel <= 0.0 || p.heel >= limit) continue;
    const double wall = std::sin(p.heel) * (GM + 0.5 * BM * std::tan(p.heel) * std::tan(p.heel));
    EXPECT_LT(rel(p.gzFree, wall), 1e-9) << p.heel / kDeg;
    EXPECT_LT(rel(p.gzFixed, p.gzFree), 1e-9) << p.heel / kDeg;
    EXPECT_LT(std::fabs(p.riseFree), 1e-12 * D) << p.heel / kDeg;
    EXPECT_LT(std::fabs(p.axisReactionFraction), 1e-12) << p.heel / kDeg;
    ++checked;
  }
  EXPECT_EQ(checked, 65);  // 0.5 .. 32.5 deg
  // Bilge emergence: free floating the waterline still passes through O at phi_b, so the
  // angle is atan(T / (B/2)) = 32.905 deg; the bisection stops at 1e-10 rad.
  ASSERT_TRUE(c.freeFloating.bilgeEmergence);
  EXPECT_NEAR(*c.freeFloating.bilgeEmergence, phiB, 1e-9);
  // Fixed axis: the waterline always passes through O, so the deck edge immerses exactly
  // at atan((D - T) / (B/2)) = 48.18 deg. Free floating it is later (the hull rises once the
  // bilge is out); that value has no closed form and is only required to lie beyond.
  ASSERT_TRUE(c.fixedAxis.deckEdgeImmersion);
  EXPECT_NEAR(*c.fixedAxis.deckEdgeImmersion, phiD, 1e-9);
  ASSERT_TRUE(c.freeFloating.deckEdgeImmersion);
  EXPECT_GT(*c.freeFloating.deckEdgeImmersion, phiD);
  // Area under the wall-sided curve: integral of sin(phi)(GM + BM/2 tan^2) from 0 to 30 deg
  // = GM (1 - cos) + BM/2 (1/cos + cos - 2). 5-point Gauss-Legendre on 1-degree panels of a
  // smooth function is accurate to ~1e-15; 1e-10 relative leaves room for the GZ values.
  const double th = 30 * kDeg;
  const double area30 = GM * (1 - std::cos(th)) + 0.5 * BM * (1 / std::cos(th) + std::cos(th) - 2);
  EXPECT_LT(rel(c.freeFloating.area0to30, area30), 1e-10);
  EXPECT_LT(rel(c.fixedAxis.area0to30, area30), 1e-10);
}

// Negative GM: the wall-sided formula gives the angle of loll tan(phi) = sqrt(-2 GM / BM)
// (roll.md 2.1); it is exact while wall-sided, so the bisection tolerance (1e-10 rad) is
// the only error; 1e-8 rad leaves margin for the GZ values near the zero.
TEST(Hydrostatics, BoxAngleOfLoll) {
  const assess::Vessel v = seedBarge();
  const double B = 0.34, T = 0.11, BM = B * B / (12 * T);
  const double KG = 0.150, GM = T / 2 + BM - KG;  // -0.0074 m
  ASSERT_LT(GM, 0.0);
  const assess::GzCurve c = assess::gzCurve(v, 1000.0 * 2.0 * B * T, KG);
  ASSERT_TRUE(c.freeFloating.loll);
  EXPECT_NEAR(*c.freeFloating.loll, std::atan(std::sqrt(-2 * GM / BM)), 1e-8);
}

// Box on its side (90 deg), closed forms (roll.md 2.1): free floating GZ = D/2 - KG (the
// immersed part is a rectangle D wide, centred on the hull's mid-depth); fixed axis, the
// waterline through O cuts the box in half: M = rho g L (B D/2) (D/2 - T) - Delta g (KG - T),
// GZ-equivalent (D/(2T))(D/2 - T) - (KG - T) for a box of displacement rho L B T. Both are
// a few roundings plus the root find (1e-13 of the extent): 1e-10 relative.
TEST(Hydrostatics, BoxAt90Degrees) {
  const double B = 0.34, D = 0.30, T = 0.11;
  const assess::Vessel v = seedBarge();
  const double disp = 1000.0 * 2.0 * B * T;
  for (double KG : {0.08, 0.11, 0.2}) {
    const Vec2 g(0.0, KG);
    EXPECT_LT(rel(assess::gzAt(v, 90 * kDeg, RollAxis::FreeFloating, disp, g), D / 2 - KG), 1e-10) << KG;
    const double fixedGz = D / (2 * T) * (D / 2 - T) - (KG - T);
    EXPECT_LT(rel(assess::gzAt(v, 90 * kDeg, RollAxis::FixedAxis, disp, g), fixedGz), 1e-10) << KG;
    // The axis carries buoyancy - weight = rho g L (B D/2 - B T).
    EXPECT_LT(rel(assess::axisReaction(v, 90 * kDeg, disp), 1000.0 * 9.81 * 2.0 * (B * D / 2 - B * T)), 1e-12);
  }
}

// Large angles of the seed barge against roll.md 2.3's table (independent scripts, [C]),
// given to 4-5 significant digits: tolerance half a unit of the last digit (5e-6 m).
TEST(Hydrostatics, SeedBargeLargeAngleTable) {
  const assess::Vessel v = seedBarge();
  const double disp = 74.8;
  const Vec2 g(0.0, 0.110);
  const std::vector<std::tuple<double, double, double>> table = {
      {35, .03067, .03069}, {40, .03696, .03739}, {45, .04243, .04447}, {50, .04757, .05285},
      {60, .05338, .06261}, {70, .05247, .06428}, {90, .0400, .0546}};
  for (const auto& [deg, free, fixed] : table) {
    EXPECT_NEAR(assess::gzAt(v, deg * kDeg, RollAxis::FreeFloating, disp, g), free, 5e-6) << deg;
    // .0546 at 90 deg is the 3-digit double rounding (via 0.05455) of the closed form
    // 0.054545 checked exactly in BoxAt90Degrees; allow 1e-4 there.
    const double tolFixed = deg == 90 ? 1e-4 : 5e-6;
    EXPECT_NEAR(assess::gzAt(v, deg * kDeg, RollAxis::FixedAxis, disp, g), fixed, tolFixed) << deg;
  }
  // GZmax = 0.0537 m at 63 deg ([C], 3 digits and whole degrees: +-0.00005 m, +-0.5 deg).
  // No angle of vanishing stability up to 180 deg: GZ(90) = D/2 - KG > 0, and inverted the
  // box (its G 0.19 m from the deck, KM 0.1426 m) is unstable, so GZ stays positive up to the
  // inverted equilibrium at 180 deg (roll.md 2.1); the zero at 180 deg itself is not a crossing.
  const assess::GzCurve c = assess::gzCurve(v, disp, 0.110);
  EXPECT_NEAR(c.freeFloating.maxGz, 0.0537, 5e-5);
  EXPECT_NEAR(c.freeFloating.maxGzAngle / kDeg, 63.0, 0.5);
  EXPECT_FALSE(c.freeFloating.vanishingStability) << *c.freeFloating.vanishingStability / kDeg;
  for (const auto& p : c.points) {
    if (p.heel > 0.0 && p.heel < kPi - 1e-9) {
      EXPECT_GT(p.gzFree, 0.0) << p.heel / kDeg;
    }
  }
}

// High KG: the vanishing angle of a shallow box (B = D = 1, T = 0.2, KG = 0.5) lies past
// bilge emergence and before deck-edge immersion, where the immersed part is a right
// triangle at the immersed bilge with legs a (bottom) and b = a tan(phi) (side),
// (GZ relative error 1e-9, or 1e-12 m absolute near the zero)
// a b / 2 = B T: B at (-B/2 + a/3, b/3). The test solves GZ = 0 of that closed form by its
// own bisection and requires the library's angle within 1e-8 rad (both bisections stop at
// 1e-10 rad; GZ is exact).
TEST(Hydrostatics, BoxVanishingAngleHighKg) {
  const double B = 1.0, D = 1.0, T = 0.2, KG = 0.5;
  const assess::Vessel v = makeVessel(assess::boxSection(B, D), T);
  const double disp = 1000.0 * B * T;
  auto closedGz = [&](double phi) {
    const double a = std::sqrt(2 * B * T / std::tan(phi)), b = a * std::tan(phi);
    EXPECT_LE(a, B);
    EXPECT_LE(b, D);
    const double cx = -B / 2 + a / 3, cy = b / 3;
    auto xe = [&](double x, double y) { return std::cos(phi) * x - std::sin(phi) * y; };
    return xe(0.0, KG) - xe(cx, cy);
  };
  double lo = 40 * kDeg, hi = 50 * kDeg;
  ASSERT_GT(closedGz(lo), 0.0);
  ASSERT_LT(closedGz(hi), 0.0);
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (lo + hi);
    (closedGz(m) > 0 ? lo : hi) = m;
  }
  const double avs = 0.5 * (lo + hi);
  // The library's GZ equals the closed form across the triangle range (1e-10 relative).
  for (double deg = 25; deg <= 60; deg += 5)
    EXPECT_NEAR(assess::gzAt(v, deg * kDeg, RollAxis::FreeFloating, disp, Vec2(0, KG)), closedGz(deg * kDeg),
                1e-9 * std::max(std::fabs(closedGz(deg * kDeg)), 1e-3))
        << deg;
  const assess::GzCurve c = assess::gzCurve(v, disp, KG);
  ASSERT_TRUE(c.freeFloating.vanishingStability);
  EXPECT_NEAR(*c.freeFloating.vanishingStability, avs, 1e-8);
  // And by symmetry: G at the centre of a square section, the immersed triangle at 45 deg is
  // symmetric about the vertical diagonal through G, so GZ(45 deg) = 0 exactly.
  EXPECT_NEAR(avs, 45 * kDeg, 1e-8);
}

// Midship section with bilge radius R: area B D - (4 - pi) R^2 / 2 (each bilge removes the
// R x R corner square less its quarter circle, R^2 (1 - pi/4)); immersed to T > R:
// B T - (4 - pi) R^2 / 2. The polygon inscribes each quarter arc with N chords, losing
// N R^2/2 (theta - sin theta) per bilge (theta = pi/(2N)). Checks: (1) the brief's 1e-6
// relative accuracy of the discretised area with the default N = 256; (2) the clip reproduces
// the polygon's exact area, i.e. analytic minus deficit, to 1e-12 (roundings of ~1000-term
// sums); (3) the deficit shrinks as N^-2.
TEST(Hydrostatics, BilgeRadiusArea) {
  const double B = 32.26, D = 18.5, R = 2.0, T = 10.5;
  for (int N : {16, 64, 256}) {
    const assess::Vessel v = makeVessel(assess::midshipSection(B, D, R, N), T, 175.0, 1025.0);
    const double th = 0.5 * kPi / N;
    const double deficit = 2.0 * N * 0.5 * R * R * (th - std::sin(th));
    const double whole = B * D - (4 - kPi) * R * R / 2, wet = B * T - (4 - kPi) * R * R / 2;
    const double polyArea = assess::immersedSection(v.hull, T, 0.0, D).area;  // water above the deck
    EXPECT_LT(rel(polyArea, whole - deficit), 1e-12) << N;
    const double wetArea = assess::immersedSection(v.hull, T, 0.0, 0.0).area;
    EXPECT_LT(rel(wetArea, wet - deficit), 1e-12) << N;
    if (N == 256) {
      EXPECT_LT(rel(polyArea, whole), 1e-6);
      EXPECT_LT(rel(wetArea, wet), 1e-6);
    }
    // Upright wall-sided waterplane: full beam.
    EXPECT_LT(rel(assess::uprightHydrostatics(v, T).waterplaneBreadth, B), 1e-12);
  }
}

// Rigid motion of the section: rotate the polygon by alpha about the origin and translate
// it by t; heeling the moved hull by phi - alpha about its own O' = (0, T') gives the same
// earth picture shifted by d = R(phi - alpha)(t - O') + R(phi) O. With the water raised by
// d_y, area and centroid must agree (centroid shifted by d) to roundoff: 1e-12 of the size.
// Free-floating GZ (a horizontal distance) must agree to 1e-10 m with G moved alike.
TEST(Hydrostatics, RigidMotionInvariance) {
  const assess::HullSection base = assess::midshipSection(20.0, 12.0, 1.5, 32);
  const double T = 6.0;
  const assess::Vessel v = makeVessel(base, T);
  const double alpha = 0.7, Tp = 3.3;
  const Vec2 t(4.5, -2.0);
  std::vector<Vec2> moved;
  for (const auto& p : base.polygon) moved.push_back(core::rotate(p, alpha) + t);
  const assess::Vessel w = makeVessel(assess::polygonSection(moved), Tp);
  const Vec2 O(0.0, T), Op(0.0, Tp);
  const double disp = assess::uprightHydrostatics(v, T).displacement;
  const Vec2 G(0.3, 5.0), Gp = core::rotate(G, alpha) + t;
  for (double phi : {0.0, 0.2, 0.6, 1.2, 2.0, 3.0}) {
    for (double h : {-2.0, 0.0, 1.5}) {
      const assess::ImmersedSection a = assess::immersedSection(v.hull, T, phi, h);
      const Vec2 d = core::rotate(t - Op, phi - alpha) + core::rotate(O, phi);
      const assess::ImmersedSection b = assess::immersedSection(w.hull, Tp, phi - alpha, h + d.y());
      EXPECT_NEAR(a.area, b.area, 1e-12 * 240.0) << phi << " " << h;
      ASSERT_GT(a.area, 0.0);
      EXPECT_NEAR(a.centroidEarth.x() + d.x(), b.centroidEarth.x(), 1e-12 * 20.0) << phi << " " << h;
      EXPECT_NEAR(a.centroidEarth.y() + d.y(), b.centroidEarth.y(), 1e-12 * 20.0) << phi << " " << h;
      EXPECT_NEAR(a.waterlineLength, b.waterlineLength, 1e-11 * 20.0) << phi << " " << h;
    }
    EXPECT_NEAR(assess::gzAt(v, phi, RollAxis::FreeFloating, disp, G),
                assess::gzAt(w, phi - alpha, RollAxis::FreeFloating, disp, Gp), 1e-10)
        << phi;
  }
}

namespace {
/// Independent reference: the polygon as a fan of signed triangles from a reference point;
/// each (convex) triangle is clipped by the half-plane n . p <= c with a textbook convex
/// clip, and the signed areas and first moments are summed. Exact for any simple polygon.
struct AreaMoment {
  double area = 0, mx = 0, my = 0;
};
AreaMoment fanClip(const std::vector<Vec2>& poly, const Vec2& n, double c) {
  AreaMoment r;
  const Vec2 ref = poly[0];
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
    std::vector<Vec2> tri{ref, poly[i], poly[i + 1]};
    const double s = core::cross(tri[1] - tri[0], tri[2] - tri[0]) >= 0 ? 1.0 : -1.0;
    if (s < 0) std::swap(tri[1], tri[2]);
    std::vector<Vec2> out;
    for (int k = 0; k < 3; ++k) {
      const Vec2 A = tri[k], Bv = tri[(k + 1) % 3];
      const double da = n.dot(A) - c, db = n.dot(Bv) - c;
      if (da <= 0) out.push_back(A);
      if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(A + (da / (da - db)) * (Bv - A));
    }
    for (std::size_t k = 0; k < out.size(); ++k) {
      const Vec2 a = out[k], b = out[(k + 1) % out.size()];
      const double w = core::cross(a, b);
      r.area += s * 0.5 * w;
      r.mx += s * w * (a.x() + b.x()) / 6.0;
      r.my += s * w * (a.y() + b.y()) / 6.0;
    }
  }
  return r;
}
}  // namespace

// A non-convex section (twin hulls joined by a deck box above a tunnel, with a notch in the
// deck) cut by many heeled waterlines, some splitting the wet part in two: area and centroid
// against the fan triangulation to 1e-12 relative (both exact; a few dozen roundings).
// Upright with the water in the two legs the waterline is two chords: length and second
// moment about their centroid have closed forms (two rectangles of width w at +-s).
TEST(Hydrostatics, NonConvexAgainstTriangulation) {
  const std::vector<Vec2> pts = {{-5, 0},  {-3, 0},  {-3, 2},   {3, 2},  {3, 0},  {5, 0}, {5, 6},
                                 {1, 6},   {1, 4.5}, {-1, 4.5}, {-1, 6}, {-5, 6}};
  const assess::HullSection hull = assess::polygonSection(pts);
  int split = 0;
  for (double phi = -3.0; phi <= 3.0; phi += 0.25) {
    double lo = 0, hi = 0;
    const Vec2 n(std::sin(phi), std::cos(phi));
    lo = hi = n.dot(pts[0]);
    for (const auto& p : pts) {
      lo = std::min(lo, n.dot(p));
      hi = std::max(hi, n.dot(p));
    }
    for (int k = 1; k < 20; ++k) {
      const double c = lo + (hi - lo) * k / 20.0;
      const double T = 3.0;
      const assess::ImmersedSection s = assess::immersedSection(hull, T, phi, c - T * std::cos(phi));
      const AreaMoment ref = fanClip(pts, n, c);
      ASSERT_GT(ref.area, 0.0);
      EXPECT_LT(rel(s.area, ref.area), 1e-12) << phi << " " << k;
      EXPECT_NEAR(s.centroidHull.x(), ref.mx / ref.area, 1e-12 * 10) << phi << " " << k;
      EXPECT_NEAR(s.centroidHull.y(), ref.my / ref.area, 1e-12 * 10) << phi << " " << k;
      if (s.waterlineLength < 10.0 - 1e-9 && std::fabs(phi) < 0.3) ++split;
    }
  }
  EXPECT_GT(split, 0);
  // Upright, water at y = 1: two legs of width 2 centred at x = -4 and 4.
  const assess::ImmersedSection s = assess::immersedSection(hull, 1.0, 0.0, 0.0);
  EXPECT_NEAR(s.waterlineLength, 4.0, 1e-12);
  EXPECT_NEAR(s.waterlineCentre, 0.0, 1e-12);
  EXPECT_NEAR(s.waterplaneInertia, 2 * (8.0 / 12 + 2.0 * 16.0), 1e-10);  // 2 (w^3/12 + w s^2)
  EXPECT_NEAR(s.area, 4.0, 1e-12);
  // Water at y = 5: the deck notch splits the waterline into two chords of 4 at x = -3, 3.
  const assess::ImmersedSection u = assess::immersedSection(hull, 5.0, 0.0, 0.0);
  EXPECT_NEAR(u.waterlineLength, 8.0, 1e-12);
  EXPECT_NEAR(u.waterplaneInertia, 2 * (64.0 / 12 + 4.0 * 9.0), 1e-10);
}

// Polygon checks: clockwise is fixed up, a closing duplicate dropped, self-intersection and
// degenerate input rejected.
TEST(Hydrostatics, PolygonChecks) {
  std::vector<Vec2> cw = {{0, 0}, {0, 1}, {1, 1}, {1, 0}, {0, 0}};
  EXPECT_TRUE(assess::checkPolygon(cw).empty());
  EXPECT_EQ(cw.size(), 4u);
  EXPECT_GT(core::cross(cw[1] - cw[0], cw[2] - cw[1]), 0.0);  // now counter-clockwise
  std::vector<Vec2> bow = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  EXPECT_FALSE(assess::checkPolygon(bow).empty());
  std::vector<Vec2> two = {{0, 0}, {1, 1}};
  EXPECT_FALSE(assess::checkPolygon(two).empty());
  std::vector<Vec2> spike = {{0, 0}, {2, 0}, {1, 0}, {1, 1}};
  EXPECT_FALSE(assess::checkPolygon(spike).empty());
}

// Restoring moments: sign (positive opposes positive phi), consistency of the API pieces,
// and the hull-only variant differing by exactly the cargo weight moment.
TEST(Hydrostatics, RestoringMomentApi) {
  assess::Vessel v = seedBarge();
  v.hullMass = 37.4;
  v.hullCentreOfGravity = Vec2(0.0, 0.159);
  const double disp = 74.8, T = 0.11, phi = 20 * kDeg, g = 9.81;
  const double kgTotal = 0.110;
  const double mFree = assess::restoringMoment(v, phi, RollAxis::FreeFloating, disp, kgTotal);
  EXPECT_GT(mFree, 0.0);
  EXPECT_LT(assess::restoringMoment(v, -phi, RollAxis::FreeFloating, disp, kgTotal), 0.0);
  // Fixed axis = -(buoyancy moment about O) + weight moment, the weight at (0, KG).
  const double mFixed = assess::restoringMoment(v, phi, RollAxis::FixedAxis, disp, kgTotal);
  const double buoy = assess::fixedAxisBuoyancyMoment(v, T, phi);
  EXPECT_NEAR(mFixed, -buoy - disp * g * std::sin(phi) * (kgTotal - T), 1e-12);
  EXPECT_LT(buoy, 0.0);  // B moves to the immersed (-x) side: clockwise moment
  EXPECT_NEAR(assess::fixedAxisBuoyancyForce(v, T, phi), disp * g, 1e-10);
  // Hull-only: the cargo (37.4 kg at KG_c, here chosen so the total KG is 0.110) removed.
  const double kgCargo = (disp * kgTotal - 37.4 * 0.159) / 37.4;
  const double cargoWeightMoment = -37.4 * g * (-std::sin(phi) * (kgCargo - T));  // its CCW moment
  const double hull = assess::hullRestoringMoment(v, phi, RollAxis::FixedAxis, disp);
  EXPECT_NEAR(hull - cargoWeightMoment, mFixed, 1e-10);
  const double k = v.hullRadiusOfGyration;
  EXPECT_NEAR(v.hullInertiaAbout(Vec2(0, T)), 37.4 * (k * k + (0.159 - T) * (0.159 - T)), 1e-12);
}

// Displacements the hull cannot carry are errors, not NaNs.
TEST(Hydrostatics, ImpossibleDisplacement) {
  const assess::Vessel v = seedBarge();
  EXPECT_THROW(assess::draftForDisplacement(v, 1000.0 * 2.0 * 0.34 * 0.30 * 1.01), core::InputError);
  EXPECT_THROW(assess::draftForDisplacement(v, -1.0), core::InputError);
  EXPECT_THROW(assess::draftForDisplacement(v, std::nan("")), core::InputError);
}

// Vessel files: every problem reported at once, with file, pointer, expectation and value.
TEST(VesselFile, ErrorsNamePointerAndReason) {
  const nlohmann::json doc = nlohmann::json::parse(R"({
    "length_m": -2,
    "water_density_kg_per_m3": 1000,
    "hull": {"kind": "box", "beam_m": 0.34, "depth_m": "deep", "draft_m": 0.11},
    "hull_mass_kg": 37.4, "hull_kg_m": 0.16, "hull_radius_of_gyration_m": 0.11,
    "hull_colour": "red",
    "holds": [{"name": "h", "points_m": [[0,0],[1,1],[1,0],[0,1]], "length_m": 2}],
    "roll": {"linear_damping_n_m_s_per_rad": 0.05, "damping_ratio": 0.005}
  })");
  try {
    assess::parseVessel(doc, "v.json");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("v.json: /length_m: expected a number > 0, got -2"), std::string::npos) << s;
    EXPECT_NE(s.find("v.json: /hull/depth_m: expected a number > 0, got \"deep\""), std::string::npos) << s;
    EXPECT_NE(s.find("v.json: /hull_colour: unknown key"), std::string::npos) << s;
    EXPECT_NE(s.find("v.json: /holds/0/points_m: expected a simple polygon"), std::string::npos) << s;
    EXPECT_NE(s.find("touches edge"), std::string::npos) << s;
    EXPECT_NE(s.find("v.json: /roll/damping_ratio: expected nothing when"), std::string::npos) << s;
    EXPECT_EQ(e.diagnostics().items.size(), 5u) << s;
  }
  const nlohmann::json bad = nlohmann::json::parse(R"({
    "length_m": 2, "water_density_kg_per_m3": 1000,
    "hull": {"kind": "midship", "beam_m": 0.34, "depth_m": 0.3, "bilge_radius_m": 0.2, "draft_m": 0.5},
    "hull_mass_kg": 37.4, "hull_kg_m": 0.16, "hull_radius_of_gyration_m": 0.11
  })");
  try {
    assess::parseVessel(bad, "m.json");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.json: /hull/bilge_radius_m: expected a number in [0, 0.17)"),
              std::string::npos)
        << e.what();
  }
  const nlohmann::json heavy = nlohmann::json::parse(R"({
    "length_m": 2, "water_density_kg_per_m3": 1000,
    "hull": {"kind": "box", "beam_m": 0.34, "depth_m": 0.3, "draft_m": 0.31},
    "hull_mass_kg": 100, "hull_kg_m": 0.16, "hull_radius_of_gyration_m": 0.11
  })");
  try {
    assess::parseVessel(heavy, "h.json");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("h.json: /hull/draft_m: expected a number in (0, 0.3)"), std::string::npos)
        << e.what();
  }
}

// The shipped vessels load and give the figures docs/hydrostatics.md quotes. The seed
// barge against roll.md 7.2 (74.8 kg, KB 0.055, BM 0.0876, GM 0.0326 at KG 0.110 given to
// 3-4 digits: half a unit of the last digit).
TEST(VesselFile, ShippedExamples) {
  const assess::Vessel b = assess::loadVessel(sourceDir() + "/examples/paper-barge/vessel.json");
  const assess::Hydrostatics h = assess::uprightHydrostatics(b, b.draft);
  EXPECT_NEAR(h.displacement, 74.8, 1e-9);
  EXPECT_NEAR(h.kb, 0.0550, 5e-5);
  EXPECT_NEAR(h.bm, 0.0876, 5e-5);
  ASSERT_TRUE(b.kg);
  EXPECT_NEAR(h.km - *b.kg, 0.0326, 5e-5);
  ASSERT_TRUE(b.roll.addedInertia);
  EXPECT_NEAR(*b.roll.addedInertia, 0.38, 1e-12);
  EXPECT_FALSE(b.downflooding.empty());
  const assess::Vessel s = assess::loadVessel(sourceDir() + "/examples/vessels/handysize-midship.json");
  EXPECT_EQ(s.hull.kind, "midship");
  EXPECT_EQ(s.holds.size(), 1u);
  ASSERT_TRUE(s.kg);
  const assess::GzCurve c = assess::gzCurve(s, assess::uprightHydrostatics(s, s.draft).displacement, *s.kg);
  EXPECT_GT(c.gm, 0.15);  // IS Code minimum GM
  ASSERT_TRUE(c.freeFloating.downflooding);
}
