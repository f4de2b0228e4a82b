// Pour and settle: a seeded loose lattice above the floor, settled under gravity with a
// documented settling drag, struck off at the fill level, settled again without drag.
#include "bulkshift/core/packing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bulkshift/core/diagnostics.hpp"
#include "workspace.hpp"

namespace bulkshift::core {

namespace {
std::vector<Vec2> interiorOf(const Model& m) {
  if (m.spec.container.interior.size() >= 3) return m.spec.container.interior;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : m.segments)
    for (const Vec2& p : {s.a, s.b}) {
      x0 = std::min(x0, p.x()); x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y()); y1 = std::max(y1, p.y());
    }
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// Area of the part of polygon `poly` below y = h (Sutherland-Hodgman against a half plane).
double areaBelow(const std::vector<Vec2>& poly, double h) {
  std::vector<Vec2> out;
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = poly[k];
    const Vec2& b = poly[(k + 1) % n];
    const bool ina = a.y() <= h, inb = b.y() <= h;
    if (ina) out.push_back(a);
    if (ina != inb) {
      const double t = (h - a.y()) / (b.y() - a.y());
      out.push_back(a + t * (b - a));
    }
  }
  return out.size() >= 3 ? std::abs(polygonArea(out)) : 0.0;
}

double segDistance(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 e = b - a;
  const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * e)).norm();
}

double meanKe(const State& s) { return s.size() ? kineticEnergy(s) / static_cast<double>(s.size()) : 0.0; }
}  // namespace

std::vector<double> surfaceProfile(const Model& m, const State& s, int bins) {
  const auto poly = interiorOf(m);
  double x0 = 1e300, x1 = -1e300;
  for (const auto& p : poly) { x0 = std::min(x0, p.x()); x1 = std::max(x1, p.x()); }
  std::vector<double> top(bins, std::numeric_limits<double>::quiet_NaN());
  const Vec2& pv = m.spec.container.pivot;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Vec2 q = s.container.toLocal({s.x[k], s.y[k]}, pv);
    const int b = static_cast<int>(std::floor((q.x() - x0) / (x1 - x0) * bins));
    if (b < 0 || b >= bins) continue;
    const double t = q.y() + s.radius[k];
    if (std::isnan(top[b]) || t > top[b]) top[b] = t;
  }
  return top;
}

bool settle(const Model& m, State& s, Workspace& ws, const StepInputs& in, double keThreshold, double maxTime,
            const ProgressFn& progress, double minTime) {
  const double mMean = s.size() ? totalMass(s) / static_cast<double>(s.size()) : 0.0;
  const double scale = mMean * in.gravity.norm() * m.dMean;
  const double t0 = s.time;
  const int every = 200;
  for (std::uint64_t k = 0;; ++k) {
    step(m, s, ws, in);
    if (k % every == 0) {
      if (s.time - t0 >= minTime && meanKe(s) < keThreshold * scale) return true;
      if (s.time - t0 > maxTime) return false;
      if (progress && !progress(std::min(1.0, (s.time - t0) / maxTime), "settle")) return false;
    }
  }
}

PackingResult pourAndSettle(const Model& m, const PackingSpec& spec, State& s, Workspace& ws, const ContainerPose& pose,
                            const ProgressFn& progress) {
  Diagnostics d;
  if ((spec.fillHeight > 0.0) == (spec.fillMass > 0.0)) d.error("/fill", "expected exactly one of height or mass > 0");
  if (d.hasErrors()) throw InputError(d);
  const auto poly = interiorOf(m);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& p : poly) {
    x0 = std::min(x0, p.x()); x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()); y1 = std::max(y1, p.y());
  }
  const auto& ps = m.spec.particles;
  const int mat = ps.material;
  const double rho = m.densityOf(mat);
  const double meanArea = kPi / 4.0 * ps.size.meanPower(2);
  const MassProps meanMass = massProps(ps.inertia, 0.5 * m.dMean, rho, m.discThickness);
  // Mean particle mass from <d^3> (sphere) or <d^2> (disc).
  const double massMean = ps.inertia == Inertia::Sphere ? kPi / 6.0 * ps.size.meanPower(3) * rho
                                                        : rho * m.discThickness * meanArea;
  (void)meanMass;
  std::size_t target;
  const double fillLevel = y0 + spec.fillHeight;
  if (spec.fillHeight > 0.0) {
    if (spec.fillHeight > (y1 - y0) + 1e-12) {
      d.error("/fill/height", "expected a height within the container (" + std::to_string(y1 - y0) + " m), got " +
                                  std::to_string(spec.fillHeight));
      throw InputError(d);
    }
    // 2D random packings of mildly polydisperse discs settle near 0.82; pour 12 % more and
    // strike off the surplus.
    target = static_cast<std::size_t>(std::ceil(areaBelow(poly, fillLevel) * 0.82 * 1.12 / meanArea));
  } else {
    target = static_cast<std::size_t>(std::llround(spec.fillMass / massMean));
  }
  if (target == 0) {
    d.error("/fill", "the fill holds no particle");
    throw InputError(d);
  }
  if (target > 50'000'000) {
    d.error("/fill", "the fill needs " + std::to_string(target) + " particles, more than the 5e7 this build allows");
    throw InputError(d);
  }
  Rng rng(spec.seed);
  const double dmax = m.dMax;
  const double pitch = dmax * (1.0 + spec.pourGap);
  const double rowH = pitch * std::sqrt(3.0) / 2.0;
  const Vec2& pv = m.spec.container.pivot;
  std::vector<std::pair<double, double>> xRangeTop;
  // Horizontal extent of the interior at height y (the widest span; above the top, the top's).
  auto span = [&](double y, double& a, double& b) {
    const double yy = std::min(y, y1 - 1e-9);
    a = 1e300;
    b = -1e300;
    const std::size_t n = poly.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2& p = poly[k];
      const Vec2& q = poly[(k + 1) % n];
      if ((p.y() <= yy) != (q.y() <= yy)) {
        const double x = p.x() + (yy - p.y()) / (q.y() - p.y()) * (q.x() - p.x());
        a = std::min(a, x);
        b = std::max(b, x);
      }
    }
  };
  std::size_t placed = 0;
  double y = y0 + 0.5 * dmax + 1e-3 * dmax;
  double yTop = y;
  for (int row = 0; placed < target; ++row, y += rowH) {
    if (row > 1000000) break;
    double a, b;
    span(y, a, b);
    if (!(b > a)) continue;
    const double offset = (row % 2) ? 0.5 * pitch : 0.0;
    for (double x = a + 0.5 * dmax + offset; x <= b - 0.5 * dmax && placed < target; x += pitch) {
      const Vec2 q{x + (rng.uniform() - 0.5) * 0.5 * (pitch - dmax), y};
      bool clear = true;
      if (q.y() < y1) {
        if (!pointInPolygon(poly, q)) continue;
        for (const auto& sg : m.segments)
          if (segDistance(sg.a, sg.b, q) < 0.5 * dmax * 1.0001) { clear = false; break; }
      } else {
        for (const auto& sg : m.segments)
          if (segDistance(sg.a, sg.b, q) < 0.5 * dmax * 1.0001) { clear = false; break; }
      }
      if (!clear) continue;
      const double dd = ps.size.draw(rng);
      const MassProps mp = massProps(ps.inertia, 0.5 * dd, rho, m.discThickness);
      const Vec2 w = pose.toWorld(q, pv);
      s.addParticle(0.5 * dd, mp.mass, mp.inertia, mat, w.x(), w.y());
      yTop = q.y();
      ++placed;
    }
  }
  s.rng = rng.raw();
  s.container = pose;
  s.gravity = m.spec.gravity;
  invalidate(ws);
  PackingResult res;
  StepInputs in;
  in.pose = pose;
  in.gravity = m.spec.gravity;
  in.dragTime = spec.dragTime;
  const double t0 = s.time;
  // Particles poured above the rim can spill over an open top's edge and fall outside the
  // container for ever, so the bed would never count as settled: remove those that are
  // more than a diameter beside or below the interior's bounding box (container frame).
  auto removeFallen = [&] {
    std::vector<char> rm(s.size(), 0);
    std::size_t count = 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
      const Vec2 q = s.container.toLocal({s.x[k], s.y[k]}, pv);
      if (q.x() < x0 - dmax || q.x() > x1 + dmax || q.y() < y0 - dmax) {
        rm[k] = 1;
        ++count;
      }
    }
    if (count) {
      s.removeParticles(rm);
      invalidate(ws);
      res.fellOut += count;
    }
  };
  auto report = [&](double f, const char* stage) {
    removeFallen();
    return !progress || progress(f, stage);
  };
  auto cancelled = [&] {
    Diagnostics c;
    c.error("", "cancelled");
    return RunError("cancelled");
  };
  // 1) poured and settled with the drag on, 2) struck off, 3) settled free.
  // The lattice starts at rest: let the highest particle fall to the floor (free fall
  // time from its height, with the drag's slowdown) before testing for rest.
  const double fall = std::sqrt(2.0 * (yTop - y0) / std::max(in.gravity.norm(), 1e-9));
  const double minTime = 2.0 * fall + (spec.dragTime > 0.0 ? 2.0 * spec.dragTime : 0.0);
  if (!settle(m, s, ws, in, spec.keThreshold, spec.maxTime,
              [&](double f, const char*) { return report(0.6 * f, "pour"); }, minTime)) {
    if (s.time - t0 > spec.maxTime) throw RunError("the pour did not settle within " + std::to_string(spec.maxTime) + " s of simulated time");
    throw cancelled();
  }
  if (spec.fillHeight > 0.0 && spec.strikeOff) {
    std::vector<char> rm(s.size(), 0);
    for (std::size_t k = 0; k < s.size(); ++k) {
      const Vec2 q = s.container.toLocal({s.x[k], s.y[k]}, pv);
      if (q.y() > fillLevel) { rm[k] = 1; res.removedByStrikeOff += 1; }
    }
    s.removeParticles(rm);
    invalidate(ws);
  }
  in.dragTime = 0.0;
  const double tFree = s.time;
  while (s.time - tFree < spec.freeTime) step(m, s, ws, in);
  if (!settle(m, s, ws, in, spec.keThreshold, spec.maxTime,
              [&](double f, const char*) { return report(0.6 + 0.4 * f, "settle"); })) {
    if (s.time - t0 > spec.maxTime) throw RunError("the packing did not settle within " + std::to_string(spec.maxTime) + " s");
    throw cancelled();
  }
  report(1.0, "settled");
  // Summary in the container frame.
  res.particles = s.size();
  res.mass = totalMass(s);
  const Vec2 com = centreOfMass(s);
  res.centreOfMass = s.container.toLocal(com, pv);
  const int bins = std::max(4, static_cast<int>((x1 - x0) / m.dMean / 2));
  const auto prof = surfaceProfile(m, s, bins);
  double hs = 0.0;
  int nb = 0;
  for (double h : prof)
    if (!std::isnan(h)) { hs += h; ++nb; }
  res.bedHeight = nb ? hs / nb - y0 : 0.0;
  // Packing fraction: particle area with centres below 80 % of the bed height over the
  // interior area there (the top layer is rough, so it is left out).
  const double hcut = y0 + 0.8 * res.bedHeight;
  double solid = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Vec2 q = s.container.toLocal({s.x[k], s.y[k]}, pv);
    if (q.y() < hcut) solid += kPi * s.radius[k] * s.radius[k];
  }
  const double area = areaBelow(poly, hcut);
  res.packingFraction = area > 0 ? solid / area : 0.0;
  res.settleTime = s.time - t0;
  res.steps = s.stepIndex;
  return res;
}

}  // namespace bulkshift::core
