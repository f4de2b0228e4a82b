// Hold geometry (fill, Grain Code surface shift) and the stability quantities of the IS Code
// and the Grain Code over a GZ curve. SI and radians throughout.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "../json_util.hpp"
#include "bulkshift/assess/condition.hpp"
#include "bulkshift/core/diagnostics.hpp"

namespace bulkshift::assess {

using core::Vec2;

namespace {
constexpr double kDeg = core::kDegToRad;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

ClipResult clipBelow(const std::vector<Vec2>& polygon, Vec2 n, double c) {
  // Sutherland-Hodgman against the half-plane n . p <= c. For a non-convex polygon the output
  // may run back and forth along the line; its area and first moments are still exact
  // (docs/hydrostatics.md, "The clip").
  std::vector<Vec2> out;
  const std::size_t m = polygon.size();
  out.reserve(m + 4);
  std::vector<bool> onLine;
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % m];
    const double da = n.dot(a) - c, db = n.dot(b) - c;
    if (da <= 0.0) {
      out.push_back(a);
      onLine.push_back(da == 0.0);
    }
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
      const double t = da / (da - db);
      out.push_back(a + t * (b - a));
      onLine.push_back(true);
    }
  }
  ClipResult r;
  if (out.size() < 3) return r;
  double a2 = 0.0, cx = 0.0, cy = 0.0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Vec2& p = out[i];
    const Vec2& q = out[(i + 1) % out.size()];
    const double w = cross(p, q);
    a2 += w;
    cx += (p.x() + q.x()) * w;
    cy += (p.y() + q.y()) * w;
    if (onLine[i] && onLine[(i + 1) % out.size()]) r.chord += (q - p).norm();
  }
  r.area = 0.5 * a2;
  if (r.area > 0.0) r.centroid = Vec2(cx / (3.0 * a2), cy / (3.0 * a2));
  return r;
}

namespace {
/// The offset c of the line n . p = c below which the polygon holds `area` (bisection).
double offsetForArea(const std::vector<Vec2>& poly, Vec2 n, double area) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : poly) {
    lo = std::min(lo, n.dot(p));
    hi = std::max(hi, n.dot(p));
  }
  const double span = hi - lo;
  for (int it = 0; it < 200 && hi - lo > 1e-13 * span; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (clipBelow(poly, n, mid).area < area) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

double fillHeightForArea(const std::vector<Vec2>& polygon, double area) {
  return offsetForArea(polygon, Vec2(0.0, 1.0), area);
}

HoldFill resolveFill(const HoldLoading& h, const std::string& file, const std::string& pointer) {
  HoldFill f;
  const ClipResult whole = clipBelow(h.section, Vec2(0.0, 1.0), std::numeric_limits<double>::max());
  double top = -std::numeric_limits<double>::infinity(), bottom = -top;
  for (const auto& p : h.section) {
    top = std::max(top, p.y());
    bottom = std::min(bottom, p.y());
  }
  f.holdVolume = whole.area * h.length;
  const double rho = h.cargo.bulkDensity;
  core::Diagnostics d;
  const detail::Reporter rep{file, &d};
  auto fail = [&](const std::string& key, const std::string& what) {
    rep.error(pointer + "/" + key, what);
    throw core::InputError(d);
  };
  switch (h.fillKind) {
    case FillKind::Height:
      if (!(h.fillValue > bottom && h.fillValue <= top))
        fail("height_m", "expected a height in (" + detail::formatNumber(bottom) + ", " + detail::formatNumber(top) +
                             "] m (the hold's floor to its top, hull axes), got " + detail::formatNumber(h.fillValue));
      f.height = h.fillValue;
      break;
    case FillKind::Volume:
    case FillKind::Mass: {
      const double vol = h.fillKind == FillKind::Volume ? h.fillValue : h.fillValue / rho;
      if (!(vol <= f.holdVolume * (1.0 + 1e-12)))
        fail(h.fillKind == FillKind::Volume ? "volume_m3" : "mass_t",
             "expected at most the hold's volume " + detail::formatNumber(f.holdVolume) + " m3" +
                 (h.fillKind == FillKind::Mass ? " (" + detail::formatNumber(f.holdVolume * rho / 1000.0) +
                                                      " t at this bulk density)"
                                                : std::string()) +
                 ", got " + detail::formatNumber(h.fillKind == FillKind::Mass ? h.fillValue / 1000.0 : h.fillValue) +
                 (h.fillKind == FillKind::Mass ? " t = " + detail::formatNumber(vol) + " m3" : std::string()));
      f.height = vol >= f.holdVolume ? top : fillHeightForArea(h.section, vol / h.length);
      break;
    }
  }
  const ClipResult c = clipBelow(h.section, Vec2(0.0, 1.0), f.height);
  f.area = c.area;
  f.centroid = c.centroid;
  f.volume = c.area * h.length;
  f.mass = f.volume * rho;
  f.surfaceBreadth = c.chord;
  return f;
}

VolumetricHeelingMoment surfaceShiftVhm(const std::vector<Vec2>& section, double length, double fillHeight,
                                        double shiftAngle) {
  VolumetricHeelingMoment v;
  v.shiftAngle = shiftAngle;
  const ClipResult level = clipBelow(section, Vec2(0.0, 1.0), fillHeight);
  if (!(level.area > 0.0)) return v;
  const Vec2 n(std::sin(shiftAngle), std::cos(shiftAngle));
  const double c = offsetForArea(section, n, level.area);
  const ClipResult tilted = clipBelow(section, n, c);
  v.shiftX = level.centroid.x() - tilted.centroid.x();
  v.shiftY = tilted.centroid.y() - level.centroid.y();
  v.vhm = length * level.area * std::fabs(v.shiftX);
  return v;
}

// ---- stability -------------------------------------------------------------------------------

double gzArea(const StabilityCurve& c, double a, double b) {
  if (b <= a) return 0.0;
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                              0.2369268850561891};
  const int panels = std::max(1, int(std::ceil((b - a) / (0.5 * kDeg))));
  const double h = (b - a) / panels;
  double s = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double m = a + (p + 0.5) * h;
    for (int k = 0; k < 5; ++k) s += w[k] * c.gz(m + 0.5 * h * x[k]);
  }
  return 0.5 * h * s;
}

namespace {
/// The maximum of f on [a, b]: a scan every 0.25 deg, then golden section around the best.
std::pair<double, double> maximise(const std::function<double(double)>& f, double a, double b) {
  const int n = std::max(2, int(std::ceil((b - a) / (0.25 * kDeg))));
  double best = a, fb = f(a);
  for (int i = 1; i <= n; ++i) {
    const double x = a + (b - a) * i / n;
    const double fx = f(x);
    if (fx > fb) {
      fb = fx;
      best = x;
    }
  }
  double lo = std::max(a, best - (b - a) / n), hi = std::min(b, best + (b - a) / n);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 80 && hi - lo > 1e-12; ++it) {
    if (f1 < f2) {
      lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = f(x2);
    } else {
      hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = f(x1);
    }
  }
  const double xm = 0.5 * (lo + hi), fm = f(xm);
  if (fm >= fb) return {xm, fm};
  return {best, fb};
}

double bisect(const std::function<double(double)>& f, double lo, double hi) {
  double flo = f(lo);
  for (int it = 0; it < 200 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if ((fm > 0.0) == (flo > 0.0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}
}  // namespace

IsCodeCriteria isCodeCriteria(const StabilityCurve& c) {
  IsCodeCriteria k;
  k.upper40 = std::min(40.0 * kDeg, c.floodingAngle.value_or(40.0 * kDeg));
  k.area0to30 = gzArea(c, 0.0, 30.0 * kDeg);
  k.area0to40 = gzArea(c, 0.0, k.upper40);
  k.area30to40 = k.upper40 > 30.0 * kDeg ? gzArea(c, 30.0 * kDeg, k.upper40) : 0.0;
  const double top30 = std::max(30.0 * kDeg, std::min(c.maxHeel, c.floodingAngle.value_or(c.maxHeel)));
  k.maxGzFrom30 = maximise(c.gz, 30.0 * kDeg, top30).second;
  const auto m = maximise(c.gz, 0.0, c.maxHeel);
  k.maxGzAngle = m.first;
  k.maxGz = m.second;
  return k;
}

std::optional<double> firstIntercept(const StabilityCurve& c, const std::function<double(double)>& arm, double from) {
  auto f = [&](double p) { return c.gz(p) - arm(p); };
  const double step = 0.1 * kDeg;
  double a = from, fa = f(a);
  if (fa > 0.0) return from;
  while (a < c.maxHeel) {
    const double b = std::min(c.maxHeel, a + step);
    const double fb = f(b);
    if (fb > 0.0) return bisect(f, a, b);
    a = b;
    fa = fb;
  }
  return std::nullopt;
}

std::optional<double> secondIntercept(const StabilityCurve& c, const std::function<double(double)>& arm, double from) {
  auto f = [&](double p) { return c.gz(p) - arm(p); };
  const double step = 0.1 * kDeg;
  double a = from;
  while (a < c.maxHeel) {
    const double b = std::min(c.maxHeel, a + step);
    if (f(b) < 0.0 && f(a) >= 0.0) return bisect(f, a, b);
    a = b;
  }
  return std::nullopt;
}

WeatherCriterion weatherCriterion(const StabilityCurve& c, double windArea, double windLever, double displacementKg,
                                  double g, double phi1) {
  WeatherCriterion w;
  // lw1 = P A Z / (1000 g Delta), Delta in tonnes: = P A Z / (g Delta_kg).
  w.lw1 = kWindPressurePa * windArea * windLever / (g * displacementKg);
  w.lw2 = 1.5 * w.lw1;
  w.phi1 = phi1;
  const auto p0 = firstIntercept(c, [&](double) { return w.lw1; });
  const auto pi2 = firstIntercept(c, [&](double) { return w.lw2; });
  if (!p0 || !pi2) return w;
  w.phi0 = *p0;
  w.rollBack = w.phi0 - phi1;
  w.firstIntercept = *pi2;
  w.secondIntercept = secondIntercept(c, [&](double) { return w.lw2; }, *pi2);
  w.phi2 = std::min(50.0 * kDeg, c.floodingAngle.value_or(50.0 * kDeg));
  if (w.secondIntercept) w.phi2 = std::min(w.phi2, *w.secondIntercept);
  // a: between lw2 and GZ from phi0 - phi1 to the lw2 intercept; b: from there to phi2.
  StabilityCurve diff = c;
  diff.gz = [&](double p) { return w.lw2 - c.gz(p); };
  w.areaA = gzArea(diff, w.rollBack, w.firstIntercept);
  diff.gz = [&](double p) { return c.gz(p) - w.lw2; };
  w.areaB = w.phi2 > w.firstIntercept ? gzArea(diff, w.firstIntercept, w.phi2) : 0.0;
  w.found = true;
  return w;
}

GrainHeel grainHeel(const StabilityCurve& c, double lambda0, double lambda40) {
  GrainHeel r;
  r.lambda0 = lambda0;
  r.lambda40 = lambda40;
  const auto arm = [&](double p) { return lambda0 + (lambda40 - lambda0) * p / (40.0 * kDeg); };
  const auto h = firstIntercept(c, arm);
  if (!h) return r;
  r.found = true;
  r.heel = *h;
  const auto diffMax = maximise([&](double p) { return c.gz(p) - arm(p); }, r.heel, c.maxHeel);
  r.areaTo = std::min({diffMax.first, 40.0 * kDeg, c.floodingAngle.value_or(40.0 * kDeg)});
  StabilityCurve d = c;
  d.gz = [&](double p) { return c.gz(p) - arm(p); };
  r.residualArea = r.areaTo > r.heel ? gzArea(d, r.heel, r.areaTo) : 0.0;
  return r;
}

}  // namespace bulkshift::assess
