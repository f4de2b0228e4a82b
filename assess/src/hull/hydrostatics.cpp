// Hydrostatics of a prismatic hull section: drafts, buoyancy moments about O, restoring
// moments of both formulations, the GZ curve with its critical angles and areas
// (docs/hydrostatics.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "bulkshift/assess/hull.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "hull_detail.hpp"
#include "../num_text.hpp"

namespace bulkshift::assess {

namespace {

constexpr double kDeg = core::kDegToRad;

[[noreturn]] void inputError(const std::string& path, const std::string& msg) {
  core::Diagnostics d;
  d.error(path, msg);
  throw core::InputError(std::move(d));
}

std::string num(double x) { return detail::printNum(x, "%.10g"); }

/// The line offset c (n . p <= c is wet, n = (sin phi, cos phi)) at which the immersed area
/// is `area`: safeguarded Newton (dA/dc = waterline length) inside a bisection bracket.
double offsetForArea(const HullSection& hull, double phi, double area, double draft) {
  double lo = 0.0, hi = 0.0;
  detail::offsetRange(hull.polygon, phi, lo, hi);
  const double span = hi - lo;
  const double total = std::fabs(detail::signedArea(hull.polygon));
  // Tolerances: the area to 1e-14 of the section (about the rounding of the shoelace sum),
  // the offset to 1e-13 of the section's extent.
  const double areaTol = 1e-14 * total, cTol = 1e-13 * span;
  double c = lo + span * std::clamp(area / total, 0.0, 1.0);
  for (int it = 0; it < 200; ++it) {
    const ImmersedSection s = detail::clipBelow(hull.polygon, phi, c, draft);
    const double f = s.area - area;
    if (std::fabs(f) <= areaTol) return c;
    if (f < 0.0) lo = c;
    else hi = c;
    if (hi - lo <= cTol) return 0.5 * (lo + hi);
    double next = std::numeric_limits<double>::quiet_NaN();
    if (s.waterlineLength > 0.0) next = c - f / s.waterlineLength;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    c = next;
  }
  return c;
}

void checkMass(const Vessel& v, double massKg) {
  const double total = std::fabs(detail::signedArea(v.hull.polygon)) * v.massPerArea();
  if (!std::isfinite(massKg) || !(massKg > 0.0))
    inputError(v.source, "displacement: expected a mass > 0 kg, got " + num(massKg));
  if (massKg >= total)
    inputError(v.source, "displacement: expected a mass below the hull's whole displacement (" + num(total) +
                             " kg, immersed to the deck), got " + num(massKg) + " kg: the hull would sink");
}

double weightLeverEarth(const Vec2& g, double phi, double draft) {
  return std::cos(phi) * g.x() - std::sin(phi) * (g.y() - draft);
}

}  // namespace

double Vessel::hullInertiaAbout(const Vec2& p) const {
  return hullMass * (hullRadiusOfGyration * hullRadiusOfGyration + (hullCentreOfGravity - p).squaredNorm());
}

double draftForDisplacement(const Vessel& v, double massKg) {
  checkMass(v, massKg);
  return offsetForArea(v.hull, 0.0, massKg / v.massPerArea(), 0.0);
}

double freeFloatingRise(const Vessel& v, double draft, double phi, double massKg) {
  checkMass(v, massKg);
  return offsetForArea(v.hull, phi, massKg / v.massPerArea(), draft) - draft * std::cos(phi);
}

double fixedAxisBuoyancyForce(const Vessel& v, double draft, double phi) {
  return v.massPerArea() * v.gravity * immersedSection(v.hull, draft, phi, 0.0).area;
}

double fixedAxisBuoyancyMoment(const Vessel& v, double draft, double phi) {
  const ImmersedSection s = immersedSection(v.hull, draft, phi, 0.0);
  return v.massPerArea() * v.gravity * s.area * s.centroidEarth.x();
}

double restoringMoment(const Vessel& v, double phi, RollAxis axis, double displacementKg, const Vec2& g) {
  const double draft = draftForDisplacement(v, displacementKg);
  const double rise = axis == RollAxis::FixedAxis ? 0.0 : freeFloatingRise(v, draft, phi, displacementKg);
  const ImmersedSection s = immersedSection(v.hull, draft, phi, rise);
  const double buoyancy = v.massPerArea() * v.gravity * s.area * s.centroidEarth.x();
  const double weight = -displacementKg * v.gravity * weightLeverEarth(g, phi, draft);
  return -(buoyancy + weight);
}

double restoringMoment(const Vessel& v, double phi, RollAxis axis, double displacementKg, double kgTotal) {
  return restoringMoment(v, phi, axis, displacementKg, Vec2(0.0, kgTotal));
}

double hullRestoringMoment(const Vessel& v, double phi, RollAxis axis, double displacementKg) {
  const double draft = draftForDisplacement(v, displacementKg);
  const double rise = axis == RollAxis::FixedAxis ? 0.0 : freeFloatingRise(v, draft, phi, displacementKg);
  const ImmersedSection s = immersedSection(v.hull, draft, phi, rise);
  const double buoyancy = v.massPerArea() * v.gravity * s.area * s.centroidEarth.x();
  const double weight = -v.hullMass * v.gravity * weightLeverEarth(v.hullCentreOfGravity, phi, draft);
  return -(buoyancy + weight);
}

double axisReaction(const Vessel& v, double phi, double displacementKg) {
  const double draft = draftForDisplacement(v, displacementKg);
  return fixedAxisBuoyancyForce(v, draft, phi) - displacementKg * v.gravity;
}

double gzAt(const Vessel& v, double phi, RollAxis axis, double displacementKg, const Vec2& g) {
  return restoringMoment(v, phi, axis, displacementKg, g) / (displacementKg * v.gravity);
}

Hydrostatics uprightHydrostatics(const Vessel& v, double draft) {
  Hydrostatics h;
  h.draft = draft;
  const ImmersedSection s = immersedSection(v.hull, draft, 0.0, 0.0);
  h.area = s.area;
  h.volume = s.area * v.length;
  h.displacement = s.area * v.massPerArea();
  h.kb = s.centroidHull.y();
  h.tcb = s.centroidHull.x();
  h.waterplaneBreadth = s.waterlineLength;
  h.waterplaneInertia = s.waterplaneInertia * v.length;
  h.bm = s.area > 0.0 ? s.waterplaneInertia / s.area : 0.0;
  h.km = h.kb + h.bm;
  return h;
}

namespace {

/// One formulation's evaluator: GZ (m) and the waterline offset c at a heel.
struct Formulation {
  const Vessel* v;
  double draft, mass;
  Vec2 g;
  RollAxis axis;
  double offset(double phi) const {
    if (axis == RollAxis::FixedAxis) return draft * std::cos(phi);
    return offsetForArea(v->hull, phi, mass / v->massPerArea(), draft);
  }
  double gz(double phi) const {
    const double c = offset(phi);
    const ImmersedSection s = detail::clipBelow(v->hull.polygon, phi, c, draft);
    const double buoy = v->massPerArea() * s.area * s.centroidEarth.x();   // / g
    const double weight = -mass * weightLeverEarth(g, phi, draft);
    return -(buoy + weight) / mass;
  }
  /// Height of hull point p above the waterline (earth y minus the water level), m.
  double height(const Vec2& p, double phi) const {
    return std::sin(phi) * p.x() + std::cos(phi) * p.y() - offset(phi);
  }
};

/// Bisection of a sign change of f on [a, b] (f(a) and f(b) on opposite sides of 0 or f(b) == 0)
/// to 1e-10 rad.
double bisect(const std::function<double(double)>& f, double a, double b, double fa) {
  for (int it = 0; it < 100 && b - a > 1e-10; ++it) {
    const double m = 0.5 * (a + b);
    const double fm = f(m);
    if ((fm > 0.0) == (fa > 0.0) && fm != 0.0) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

/// The first heel in (0, maxHeel] at which one of `pts` changes from the side `startAbove`
/// (above water) to the other. Points already on the other side at 0 give 0.
std::optional<double> firstCrossing(const Formulation& F, const std::vector<Vec2>& pts, bool startAbove,
                                    const std::vector<double>& grid, std::size_t* which = nullptr) {
  std::optional<double> best;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Vec2 p = pts[k];
    // s > 0 while the point is on its starting side.
    auto s = [&](double phi) { return startAbove ? F.height(p, phi) : -F.height(p, phi); };
    double prev = s(grid[0]);
    std::optional<double> found;
    if (prev <= 0.0) found = 0.0;
    for (std::size_t i = 1; !found && i < grid.size(); ++i) {
      if (best && grid[i - 1] >= *best) break;
      const double cur = s(grid[i]);
      if (cur <= 0.0) found = bisect(s, grid[i - 1], grid[i], prev);
      prev = cur;
    }
    if (found && (!best || *found < *best)) {
      best = found;
      if (which) *which = k;
    }
  }
  return best;
}

/// Composite 5-point Gauss-Legendre of GZ over [a, b] (m rad), panels at most 1 deg wide and
/// split at the kinks in `breaks` (vertex crossings of the waterline).
double areaUnder(const Formulation& F, double a, double b, const std::vector<double>& breaks) {
  if (!(b > a)) return 0.0;
  static const double x5[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static const double w5[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                               0.2369268850561891};
  std::vector<double> cuts{a, b};
  for (double x : breaks)
    if (x > a && x < b) cuts.push_back(x);
  std::sort(cuts.begin(), cuts.end());
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double lo = cuts[k], hi = cuts[k + 1];
    const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) / kDeg - 1e-9)));
    const double h = (hi - lo) / n;
    for (int i = 0; i < n; ++i) {
      const double mid = lo + (i + 0.5) * h;
      for (int q = 0; q < 5; ++q) sum += 0.5 * h * w5[q] * F.gz(mid + 0.5 * h * x5[q]);
    }
  }
  return sum;
}

/// Golden-section refinement of a maximum of GZ on [a, b].
double refineMax(const Formulation& F, double a, double b) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - r * (b - a), x2 = a + r * (b - a);
  double f1 = F.gz(x1), f2 = F.gz(x2);
  for (int it = 0; it < 80 && b - a > 1e-9; ++it) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + r * (b - a);
      f2 = F.gz(x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - r * (b - a);
      f1 = F.gz(x1);
    }
  }
  return 0.5 * (a + b);
}

CriticalAngles critical(const Vessel& v, const Formulation& F, const std::vector<double>& grid,
                        const std::vector<double>& gz, double maxHeel) {
  CriticalAngles c;
  c.bilgeEmergence = firstCrossing(F, v.hull.bilgePoints, false, grid);
  c.deckEdgeImmersion = firstCrossing(F, v.hull.deckEdgePoints, true, grid);
  std::vector<Vec2> df;
  for (const auto& d : v.downflooding) df.push_back(d.point);
  std::size_t which = 0;
  c.downflooding = firstCrossing(F, df, true, grid, &which);
  if (c.downflooding) c.downfloodingPoint = v.downflooding[which].name;

  // Largest GZ on the grid, refined between its neighbours.
  std::size_t imax = 0;
  for (std::size_t i = 1; i < gz.size(); ++i)
    if (gz[i] > gz[imax]) imax = i;
  const double a = grid[imax == 0 ? 0 : imax - 1], b = grid[std::min(imax + 1, grid.size() - 1)];
  c.maxGzAngle = b > a ? refineMax(F, a, b) : grid[imax];
  c.maxGz = F.gz(c.maxGzAngle);
  if (c.maxGz < gz[imax]) {
    c.maxGzAngle = grid[imax];
    c.maxGz = gz[imax];
  }

  // Zeros of GZ after 0: a - to + crossing first is the angle of loll; the vanishing angle
  // is the first + to - crossing after it.
  // A zero within rounding of the end of the range (a symmetric hull at exactly 180 deg) is
  // not a crossing: GZ must pass below -eps (1e-12 of the section's size).
  const double eps = 1e-12 * std::max(v.hull.beam, v.hull.depth);
  auto gzf = [&](double phi) { return F.gz(phi); };
  bool seenPositive = false;
  for (std::size_t i = 1; i < grid.size(); ++i) {
    const double g0 = gz[i - 1], g1 = gz[i];
    if (!seenPositive) {
      if (g1 > eps) {
        seenPositive = true;
        if (i > 1 && g0 <= 0.0) c.loll = bisect(gzf, grid[i - 1], grid[i], g0);
      }
      continue;
    }
    if (g1 < -eps) {
      c.vanishingStability = bisect(gzf, grid[i - 1], grid[i], g0);
      break;
    }
  }
  if (!seenPositive) c.vanishingStability = 0.0;  // no range of positive stability at all

  std::vector<double> breaks;
  for (const auto& x : {c.bilgeEmergence, c.deckEdgeImmersion, c.downflooding})
    if (x) breaks.push_back(*x);
  c.area0to30 = areaUnder(F, 0.0, std::min(30.0 * kDeg, maxHeel), breaks);
  c.area0to40 = areaUnder(F, 0.0, std::min(40.0 * kDeg, maxHeel), breaks);
  c.area30to40 = c.area0to40 - c.area0to30;
  if (c.downflooding) {
    c.area0toFlooding = areaUnder(F, 0.0, *c.downflooding, breaks);
    c.area0to40OrFlooding = *c.downflooding < 40.0 * kDeg ? *c.area0toFlooding : c.area0to40;
  }
  return c;
}

}  // namespace

GzCurve gzCurve(const Vessel& v, double displacementKg, double kgTotal, const GzOptions& o) {
  if (!(std::isfinite(o.maxHeel) && o.maxHeel > 0.0 && o.maxHeel <= core::kPi + 1e-12))
    inputError(v.source, "max heel: expected an angle in (0, 180] deg, got " + num(o.maxHeel / kDeg) + " deg");
  if (!(std::isfinite(o.step) && o.step > 0.0 && o.step <= o.maxHeel))
    inputError(v.source, "heel step: expected an angle in (0, max heel] deg, got " + num(o.step / kDeg) + " deg");
  if (!std::isfinite(kgTotal)) inputError(v.source, "kg: expected a finite number, got " + num(kgTotal));
  GzCurve c;
  c.displacement = displacementKg;
  c.kg = kgTotal;
  const double draft = draftForDisplacement(v, displacementKg);
  c.upright = uprightHydrostatics(v, draft);
  c.gm = c.upright.km - kgTotal;
  const Vec2 g(o.tcg, kgTotal);
  const Formulation ff{&v, draft, displacementKg, g, RollAxis::FreeFloating};
  const Formulation fx{&v, draft, displacementKg, g, RollAxis::FixedAxis};

  std::vector<double> grid;
  const int n = static_cast<int>(std::ceil(o.maxHeel / o.step - 1e-9));
  for (int i = 0; i <= n; ++i) grid.push_back(std::min(i * o.step, o.maxHeel));
  std::vector<double> gzFree, gzFixed;
  for (double phi : grid) {
    GzPoint p;
    p.heel = phi;
    const double cFree = ff.offset(phi);
    p.riseFree = cFree - draft * std::cos(phi);
    p.gzFree = ff.gz(phi);
    p.gzFixed = fx.gz(phi);
    p.momentFixed = p.gzFixed * displacementKg * v.gravity;
    const double aFixed = immersedSection(v.hull, draft, phi, 0.0).area;
    p.axisReactionFraction = aFixed * v.massPerArea() / displacementKg - 1.0;
    gzFree.push_back(p.gzFree);
    gzFixed.push_back(p.gzFixed);
    c.points.push_back(p);
  }
  c.freeFloating = critical(v, ff, grid, gzFree, o.maxHeel);
  c.fixedAxis = critical(v, fx, grid, gzFixed, o.maxHeel);
  return c;
}

namespace {
nlohmann::json deg(const std::optional<double>& x) {
  if (!x) return nullptr;
  return *x / kDeg;
}
nlohmann::json opt(const std::optional<double>& x) {
  if (!x) return nullptr;
  return *x;
}
nlohmann::json criticalJson(const CriticalAngles& c) {
  nlohmann::json j;
  j["bilge_emergence_deg"] = deg(c.bilgeEmergence);
  j["deck_edge_immersion_deg"] = deg(c.deckEdgeImmersion);
  j["downflooding_deg"] = deg(c.downflooding);
  j["downflooding_point"] = c.downflooding ? nlohmann::json(c.downfloodingPoint) : nlohmann::json(nullptr);
  j["loll_deg"] = deg(c.loll);
  j["max_gz_m"] = c.maxGz;
  j["max_gz_angle_deg"] = c.maxGzAngle / kDeg;
  j["vanishing_stability_deg"] = deg(c.vanishingStability);
  j["area_0_30_m_rad"] = c.area0to30;
  j["area_0_40_m_rad"] = c.area0to40;
  j["area_30_40_m_rad"] = c.area30to40;
  j["area_0_flooding_m_rad"] = opt(c.area0toFlooding);
  j["area_0_40_or_flooding_m_rad"] = opt(c.area0to40OrFlooding);
  return j;
}
}  // namespace

nlohmann::json gzCurveToJson(const Vessel& v, const GzCurve& c) {
  nlohmann::json j;
  j["vessel"] = v.name;
  j["source"] = v.source;
  j["length_m"] = v.length;
  j["water_density_kg_per_m3"] = v.waterDensity;
  j["gravity_m_per_s2"] = v.gravity;
  j["hull_kind"] = v.hull.kind;
  j["beam_m"] = v.hull.beam;
  j["depth_m"] = v.hull.depth;
  j["draft_m"] = c.upright.draft;
  j["displacement_kg"] = c.displacement;
  j["displaced_area_m2"] = c.upright.area;
  j["displaced_volume_m3"] = c.upright.volume;
  j["kb_m"] = c.upright.kb;
  j["tcb_m"] = c.upright.tcb;
  j["bm_m"] = c.upright.bm;
  j["km_m"] = c.upright.km;
  j["kg_m"] = c.kg;
  j["gm_m"] = c.gm;
  j["waterplane_breadth_m"] = c.upright.waterplaneBreadth;
  j["waterplane_inertia_m4"] = c.upright.waterplaneInertia;
  j["hull_mass_kg"] = v.hullMass;
  j["hull_kg_m"] = v.hullCentreOfGravity.y();
  j["hull_radius_of_gyration_m"] = v.hullRadiusOfGyration;
  // Critical angles and areas, free floating (the statical stability curve) at the top
  // level; the fixed-axis ones in "fixed_axis".
  const nlohmann::json crit = criticalJson(c.freeFloating);
  for (auto it = crit.begin(); it != crit.end(); ++it) j[it.key()] = *it;
  j["fixed_axis"] = criticalJson(c.fixedAxis);
  nlohmann::json gz = nlohmann::json::array(), gzFixed = nlohmann::json::array();
  for (const auto& p : c.points) {
    gz.push_back({{"heel_deg", p.heel / kDeg}, {"gz_m", p.gzFree}, {"waterline_rise_m", p.riseFree}});
    gzFixed.push_back({{"heel_deg", p.heel / kDeg},
                       {"gz_m", p.gzFixed},
                       {"righting_moment_n_m", p.momentFixed},
                       {"axis_reaction_fraction", p.axisReactionFraction}});
  }
  j["gz"] = std::move(gz);
  j["gz_fixed_axis"] = std::move(gzFixed);
  return j;
}

}  // namespace bulkshift::assess
