// Hull sections (box, midship with bilge radius, user polygon), polygon checks, and the
// clip of the section by a heeled waterline (docs/hydrostatics.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "bulkshift/assess/hull.hpp"
#include "hull_detail.hpp"

namespace bulkshift::assess {

namespace {

std::string fmtPoint(const Vec2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%g, %g)", p.x(), p.y());
  return buf;
}

/// Sign of the orientation of (a, b, c): +1 counter-clockwise, -1 clockwise, 0 collinear.
int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double v = core::cross(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}

/// c lies on the segment [a, b], given that a, b, c are collinear.
bool onSegment(const Vec2& a, const Vec2& b, const Vec2& c) {
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= c.y() &&
         c.y() <= std::max(a.y(), b.y());
}

/// The closed segments [a, b] and [c, d] share a point.
bool segmentsTouch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && onSegment(a, b, c)) return true;
  if (o2 == 0 && onSegment(a, b, d)) return true;
  if (o3 == 0 && onSegment(c, d, a)) return true;
  if (o4 == 0 && onSegment(c, d, b)) return true;
  return false;
}

/// Deck edges and bilges of a polygon: the end vertices (min and max x) of the vertices at
/// the top (max y) and at the bottom (min y).
void defaultEdgePoints(HullSection& h) {
  double ymin = std::numeric_limits<double>::infinity(), ymax = -ymin;
  for (const auto& p : h.polygon) {
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  const double tol = 1e-9 * std::max(1.0, ymax - ymin);
  auto ends = [&](double yref) {
    const Vec2* lo = nullptr;
    const Vec2* hi = nullptr;
    for (const auto& p : h.polygon) {
      if (std::fabs(p.y() - yref) > tol) continue;
      if (lo == nullptr || p.x() < lo->x()) lo = &p;
      if (hi == nullptr || p.x() > hi->x()) hi = &p;
    }
    std::vector<Vec2> out{*lo};
    if (hi != lo && (*hi - *lo).norm() > 0.0) out.push_back(*hi);
    return out;
  };
  h.deckEdgePoints = ends(ymax);
  h.bilgePoints = ends(ymin);
}

void setExtent(HullSection& h) {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymax = -xmin;
  for (const auto& p : h.polygon) {
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymax = std::max(ymax, p.y());
  }
  h.beam = xmax - xmin;
  h.depth = ymax;
}

}  // namespace

namespace detail {

double signedArea(const std::vector<Vec2>& poly) {
  double s = 0.0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) s += core::cross(poly[i], poly[(i + 1) % n]);
  return 0.5 * s;
}

void offsetRange(const std::vector<Vec2>& poly, double phi, double& lo, double& hi) {
  const Vec2 nrm(std::sin(phi), std::cos(phi));
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const auto& p : poly) {
    const double d = nrm.dot(p);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
}

// Sutherland-Hodgman against one half-plane. For a non-convex simple polygon the output
// chain may run back and forth along the clip line (a "bridge" between separate wet parts),
// but it is still exact for every integral we take: each excursion of the original boundary
// outside the half-plane is replaced by the straight segment between its exit and entry
// points, and the loop formed by the excursion and that segment lies entirely in the closed
// outer half-plane, so it changes the winding number of no point strictly inside. The
// chain's winding number is therefore the indicator of (polygon & half-plane), and Green's
// theorem gives its area and first moments exactly. The same argument on the line itself
// (the limit of a thin strip below it) makes the signed sum over the chain's on-line edges
// the measure of the waterline chords, traversed right to left (region on the left).
ImmersedSection clipBelow(const std::vector<Vec2>& poly, double phi, double c, double draft) {
  const double sn = std::sin(phi), cs = std::cos(phi);
  const Vec2 nrm(sn, cs);
  const std::size_t n = poly.size();
  struct P {
    Vec2 p;
    bool onLine;
  };
  std::vector<P> out;
  out.reserve(n + 8);
  Vec2 prev = poly[n - 1];
  double dp = nrm.dot(prev) - c;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& cur = poly[i];
    const double dc = nrm.dot(cur) - c;
    if (dc <= 0.0) {
      if (dp > 0.0) {
        const double t = dp / (dp - dc);
        out.push_back({prev + t * (cur - prev), true});
      }
      out.push_back({cur, dc == 0.0});
    } else if (dp < 0.0) {
      const double t = dp / (dp - dc);
      out.push_back({prev + t * (cur - prev), true});
    }
    prev = cur;
    dp = dc;
  }
  ImmersedSection r;
  if (out.size() < 3) return r;
  // Shoelace about a local reference point (the first vertex) for accuracy.
  const Vec2 ref = out[0].p;
  double a2 = 0.0, mx = 0.0, my = 0.0;
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;
  auto earthX = [&](const Vec2& p) { return cs * p.x() - sn * (p.y() - draft); };
  const double xref = earthX(ref);
  const std::size_t m = out.size();
  for (std::size_t i = 0; i < m; ++i) {
    const P& A = out[i];
    const P& B = out[(i + 1) % m];
    const Vec2 a = A.p - ref, b = B.p - ref;
    const double w = core::cross(a, b);
    a2 += w;
    mx += w * (a.x() + b.x());
    my += w * (a.y() + b.y());
    if (A.onLine && B.onLine) {
      // Chord from A to B along the waterline, as earth x relative to xref.
      const double xa = earthX(A.p) - xref, xb = earthX(B.p) - xref;
      s0 -= xb - xa;
      s1 -= 0.5 * (xb * xb - xa * xa);
      s2 -= (xb * xb * xb - xa * xa * xa) / 3.0;
    }
  }
  r.area = 0.5 * a2;
  if (r.area > 0.0) {
    r.centroidHull = ref + Vec2(mx, my) / (3.0 * a2);
    r.centroidEarth = Vec2(earthX(r.centroidHull), sn * r.centroidHull.x() + cs * (r.centroidHull.y() - draft));
  } else {
    r.area = std::max(r.area, 0.0);
  }
  if (s0 > 0.0) {
    r.waterlineLength = s0;
    const double xc = s1 / s0;
    r.waterlineCentre = xref + xc;
    r.waterplaneInertia = std::max(0.0, s2 - s1 * xc);
  }
  return r;
}

}  // namespace detail

HullSection boxSection(double beam, double depth) {
  if (!(std::isfinite(beam) && beam > 0.0 && std::isfinite(depth) && depth > 0.0))
    throw std::invalid_argument("boxSection: beam and depth must be finite and > 0");
  HullSection h;
  h.kind = "box";
  const double b = 0.5 * beam;
  h.polygon = {{-b, 0.0}, {b, 0.0}, {b, depth}, {-b, depth}};
  h.beam = beam;
  h.depth = depth;
  h.deckEdgePoints = {{-b, depth}, {b, depth}};
  h.bilgePoints = {{-b, 0.0}, {b, 0.0}};
  return h;
}

HullSection midshipSection(double beam, double depth, double bilgeRadius, int arcSegments) {
  if (!(std::isfinite(beam) && beam > 0.0 && std::isfinite(depth) && depth > 0.0))
    throw std::invalid_argument("midshipSection: beam and depth must be finite and > 0");
  if (!(std::isfinite(bilgeRadius) && bilgeRadius >= 0.0 && bilgeRadius < 0.5 * beam && bilgeRadius < depth))
    throw std::invalid_argument("midshipSection: the bilge radius must be in [0, min(B/2, D))");
  if (arcSegments < 1) throw std::invalid_argument("midshipSection: arcSegments must be >= 1");
  if (bilgeRadius == 0.0) {
    HullSection h = boxSection(beam, depth);
    h.kind = "midship";
    return h;
  }
  HullSection h;
  h.kind = "midship";
  const double b = 0.5 * beam, R = bilgeRadius, xc = b - R;
  auto& P = h.polygon;
  P.push_back({-xc, 0.0});
  if (xc > 0.0) P.push_back({xc, 0.0});
  const double dth = 0.5 * core::kPi / arcSegments;
  for (int k = 1; k < arcSegments; ++k) {  // starboard bilge: from the bottom to the side
    const double th = -0.5 * core::kPi + k * dth;
    P.push_back({xc + R * std::cos(th), R + R * std::sin(th)});
  }
  P.push_back({b, R});
  P.push_back({b, depth});
  P.push_back({-b, depth});
  P.push_back({-b, R});
  for (int k = 1; k < arcSegments; ++k) {  // port bilge: from the side to the bottom
    const double th = core::kPi + k * dth;
    P.push_back({-xc + R * std::cos(th), R + R * std::sin(th)});
  }
  h.beam = beam;
  h.depth = depth;
  h.bilgeRadius = R;
  h.deckEdgePoints = {{-b, depth}, {b, depth}};
  h.bilgePoints = {{-b, R}, {b, R}};
  return h;
}

std::vector<std::string> checkPolygon(std::vector<Vec2>& pts) {
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!std::isfinite(pts[i].x()) || !std::isfinite(pts[i].y()))
      problems.push_back("vertex " + std::to_string(i) + " is not finite");
  if (!problems.empty()) return problems;
  if (pts.size() >= 2 && pts.front() == pts.back()) pts.pop_back();  // closed by repeating the first vertex
  if (pts.size() < 3) {
    problems.push_back("fewer than 3 distinct vertices");
    return problems;
  }
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i)
    if (pts[i] == pts[(i + 1) % n])
      problems.push_back("vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) + " coincide at " +
                         fmtPoint(pts[i]));
  if (!problems.empty()) return problems;
  // Adjacent edges must not fold back onto each other.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = pts[(i + n - 1) % n];
    const Vec2& b = pts[i];
    const Vec2& c = pts[(i + 1) % n];
    if (core::cross(b - a, c - b) == 0.0 && (b - a).dot(c - b) < 0.0)
      problems.push_back("the edges at vertex " + std::to_string(i) + " " + fmtPoint(b) + " fold back onto each other");
  }
  // No two non-adjacent edges may touch.
  for (std::size_t i = 0; i < n && problems.size() < 5; ++i) {
    for (std::size_t j = i + 2; j < n && problems.size() < 5; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segmentsTouch(pts[i], pts[(i + 1) % n], pts[j], pts[(j + 1) % n]))
        problems.push_back("edge " + std::to_string(i) + "-" + std::to_string((i + 1) % n) + " " + fmtPoint(pts[i]) +
                           "-" + fmtPoint(pts[(i + 1) % n]) + " touches edge " + std::to_string(j) + "-" +
                           std::to_string((j + 1) % n) + " " + fmtPoint(pts[j]) + "-" + fmtPoint(pts[(j + 1) % n]));
    }
  }
  if (!problems.empty()) return problems;
  const double a = detail::signedArea(pts);
  if (!(std::fabs(a) > 0.0)) {
    problems.push_back("zero area");
    return problems;
  }
  if (a < 0.0) std::reverse(pts.begin(), pts.end());  // clockwise: fixed up
  return problems;
}

HullSection polygonSection(std::vector<Vec2> points) {
  const std::vector<std::string> problems = checkPolygon(points);
  if (!problems.empty()) throw std::invalid_argument("polygonSection: " + problems.front());
  HullSection h;
  h.kind = "polygon";
  h.polygon = std::move(points);
  setExtent(h);
  defaultEdgePoints(h);
  return h;
}

ImmersedSection immersedSection(const HullSection& hull, double draft, double phi, double rise) {
  return detail::clipBelow(hull.polygon, phi, rise + draft * std::cos(phi), draft);
}

std::vector<Vec2> mirroredPolygon(const std::vector<Vec2>& polygon) {
  std::vector<Vec2> m;
  m.reserve(polygon.size());
  for (auto it = polygon.rbegin(); it != polygon.rend(); ++it) m.emplace_back(-it->x(), it->y());
  return m;
}

Vessel mirroredVessel(const Vessel& v) {
  Vessel m = v;
  auto flip = [](std::vector<Vec2>& pts) {
    for (auto& p : pts) p.x() = -p.x();
  };
  m.hull.polygon = mirroredPolygon(v.hull.polygon);
  flip(m.hull.deckEdgePoints);
  flip(m.hull.bilgePoints);
  for (auto& h : m.holds) h.polygon = mirroredPolygon(h.polygon);
  for (auto& d : m.downflooding) d.point.x() = -d.point.x();
  m.hullCentreOfGravity.x() = -v.hullCentreOfGravity.x();
  return m;
}

}  // namespace bulkshift::assess
