#include "bulkshift/core/container.hpp"

#include <cmath>

namespace bulkshift::core {

ContainerSpec makeBox(double width, double height, bool openTop) {
  ContainerSpec c;
  Polyline p;
  p.name = "box";
  p.points = {{0.0, height}, {0.0, 0.0}, {width, 0.0}, {width, height}};
  p.closed = !openTop;
  c.walls.push_back(p);
  c.pivot = {0.0, 0.0};
  c.interior = {{0.0, 0.0}, {width, 0.0}, {width, height}, {0.0, height}};
  return c;
}

ContainerSpec makeTiltingBox(double length, double height, double pitch, double barHeight, double barWidth) {
  ContainerSpec c = makeBox(length, height, true);
  c.walls[0].name = "box";
  // Bars of the bottom grating standing on the floor, one every `pitch`, centred in each
  // pitch; each bar is an open polyline (left side, top, right side) on the floor.
  if (pitch > 0.0 && barHeight > 0.0 && barWidth > 0.0) {
    const int n = static_cast<int>(std::floor(length / pitch + 1e-9));
    const double margin = 0.5 * (length - n * pitch);
    for (int k = 0; k <= n; ++k) {
      const double xc = margin + k * pitch;
      double x0 = xc - 0.5 * barWidth, x1 = xc + 0.5 * barWidth;
      if (x0 < 0.0) x0 = 0.0;
      if (x1 > length) x1 = length;
      if (x1 - x0 < 1e-12) continue;
      Polyline bar;
      bar.name = "grating bar " + std::to_string(k);
      bar.points = {{x0, 0.0}, {x0, barHeight}, {x1, barHeight}, {x1, 0.0}};
      c.walls.push_back(bar);
    }
  }
  return c;
}

double polygonArea(const std::vector<Vec2>& poly) {
  double a = 0.0;
  for (std::size_t k = 0; k < poly.size(); ++k) a += cross(poly[k], poly[(k + 1) % poly.size()]);
  return 0.5 * a;
}

bool pointInPolygon(const std::vector<Vec2>& poly, const Vec2& p) {
  bool in = false;
  for (std::size_t k = 0, m = poly.size() - 1; k < poly.size(); m = k++) {
    const Vec2& a = poly[k];
    const Vec2& b = poly[m];
    if (((a.y() > p.y()) != (b.y() > p.y())) && (p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()))
      in = !in;
  }
  return in;
}

namespace {
bool segmentsCross(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2) {
  const double d1 = cross(q2 - q1, p1 - q1), d2 = cross(q2 - q1, p2 - q1);
  const double d3 = cross(p2 - p1, q1 - p1), d4 = cross(p2 - p1, q2 - p1);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}
}  // namespace

bool polygonSelfIntersects(const std::vector<Vec2>& poly) {
  const std::size_t n = poly.size();
  if (n < 4) return false;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 2; b < n; ++b) {
      if (a == 0 && b == n - 1) continue;  // adjacent through the closing edge
      if (segmentsCross(poly[a], poly[(a + 1) % n], poly[b], poly[(b + 1) % n])) return true;
    }
  return false;
}

}  // namespace bulkshift::core
