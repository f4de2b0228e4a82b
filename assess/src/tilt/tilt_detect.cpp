// The tilting test's detection criteria, the surface fit and the statistics over seeds
// (tilt.hpp, docs/tilting-test.md). Pure functions of the sampled curves: unit-tested on
// synthetic curves (tests/core/tilt_unit_test.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/core/vec.hpp"
#include "tilt_internal.hpp"
#include "../num_text.hpp"

namespace bulkshift::assess {

using core::kRadToDeg;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string g(double x) { return detail::printNum(x); }
std::string g3(double x) { return detail::printNum(x, "%.3g"); }

}  // namespace

std::array<double, 4> interiorBounds(const core::Model& m) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  auto add = [&](const core::Vec2& p) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  };
  if (m.spec.container.interior.size() >= 3) {
    for (const auto& p : m.spec.container.interior) add(p);
  } else {
    for (const auto& s : m.segments) {
      add(s.a);
      add(s.b);
    }
  }
  return {x0, x1, y0, y1};
}

double fitSurfaceSlope(const std::vector<double>& x, const std::vector<double>& top, double x0, double x1, double y0,
                       double bedHeight, double dMean) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0, xmin = 1e300, xmax = -1e300;
  for (std::size_t b = 0; b < x.size() && b < top.size(); ++b) {
    if (std::isnan(top[b]) || x[b] < x0 + 2.0 * dMean || x[b] > x1 - 2.0 * dMean) continue;
    if (top[b] - y0 < 0.15 * bedHeight) continue;
    sx += x[b];
    sy += top[b];
    sxx += x[b] * x[b];
    sxy += x[b] * top[b];
    n += 1;
    xmin = std::min(xmin, x[b]);
    xmax = std::max(xmax, x[b]);
  }
  if (n < 3 || xmax - xmin < 0.25 * (x1 - x0)) return kNaN;
  const double den = n * sxx - sx * sx;
  if (!(den > 0)) return kNaN;
  return std::atan((n * sxy - sx * sy) / den);
}

double bulkComSpan(const TiltCriteria& c, const TiltScales& s) {
  if (!(c.movedSpeed > 0.0) || !(s.gravity > 0.0) || !(s.dMean > 0.0)) return 0.0;
  return c.moveDisplacement * s.dMean / (c.movedSpeed * std::sqrt(s.gravity * s.dMean));
}

namespace {
std::string speedFloorText(const TiltCriteria& c) {
  if (!(c.movedSpeed > 0.0)) return "";
  return " or, in a continuous tilt, more than " + g(c.movedSpeed) + " sqrt(g d_mean) x the window's duration";
}
}  // namespace

std::string heapCriterionText(const TiltCriteria& c) {
  return "heap_formation: first window in which the mass that moved more than " + g(c.moveDisplacement) +
         " d_mean (box frame)" + speedFloorText(c) + " is at least " + g(c.heapLayers) +
         " surface layer(s) of the bed (heap_layers x d_mean / H of its mass), sustained over " +
         g(c.sustain * kRadToDeg) + " deg of tilt: mean moved fraction there >= " + g(c.sustainShare) +
         " x that threshold and a downhill CoM shift >= " + g(c.heapComShift) + " d_mean x d_mean / H";
}

std::string reposeCriterionText(const TiltCriteria& c) {
  return "bulk_slide: first window in which at least " + g(c.bulkFraction) + " of the bed's mass moved more than " +
         g(c.moveDisplacement) + " d_mean (box frame)" + speedFloorText(c) + " and the CoM moved downhill by at least " +
         g(c.bulkComShift) +
         " x the bed length" +
         (c.movedSpeed > 0.0 ? " (a continuous window shorter than " + g(c.moveDisplacement / c.movedSpeed) +
                                   " sqrt(d_mean/g) is judged with the windows up to that time from its start: each "
                                   "must pass the mass fraction, the CoM shift is taken over them)"
                             : std::string()) +
         "; the angle is the box-top angle to the horizontal at the end of that window (IMSBC 2.1.2)";
}

double movedThreshold(const TiltProtocol& p, const TiltCriteria& c, double dMean, double gravity) {
  const double d = c.moveDisplacement * dMean;
  if (!(c.movedSpeed > 0.0) || p.kind != TiltProtocolKind::Continuous || !(p.rate > 0.0) || !(gravity > 0.0))
    return d;
  return std::min(d, c.movedSpeed * std::sqrt(gravity * dMean) * p.sampleAngle / p.rate);
}

TiltCriteria effectiveCriteria(const TiltRequest& req) {
  TiltCriteria c = req.criteria;
  if (req.protocol.kind != TiltProtocolKind::Continuous) c.movedSpeed = 0.0;
  return c;
}

std::optional<std::string> windowSpeedWarning(const TiltProtocol& p, const TiltCriteria& c, double dMean,
                                              double gravity) {
  if (p.kind != TiltProtocolKind::Continuous || !(p.rate > 0.0) || !(p.sampleAngle > 0.0) || !(dMean > 0.0) ||
      !(gravity > 0.0))
    return std::nullopt;
  const double window = p.sampleAngle / p.rate;                                  // s
  const double unit = std::sqrt(gravity * dMean);                                // sqrt(g d_mean)
  const double moved = movedThreshold(p, c, dMean, gravity) / window / unit;     // in sqrt(g d_mean)
  if (!(moved > c.motionSpeed * (1.0 + 1e-9))) return std::nullopt;  // the speed floor at motionSpeed is not warned
  // The window at which the moved test's speed equals the in-motion speed.
  const double minWindow = c.moveDisplacement / c.motionSpeed * std::sqrt(dMean / gravity) * p.rate;  // rad
  return "/tilt/sample_deg: at " + g3(p.rate * kRadToDeg) + " deg/s a window of " + g3(p.sampleAngle * kRadToDeg) +
         " deg lasts " + g3(window) + " s, so a particle counts as moved (" + g3(c.moveDisplacement) +
         " d_mean in a window) only at a mean speed above " + g3(moved) +
         " sqrt(g d_mean), faster than the in-motion speed " + g3(c.motionSpeed) +
         " sqrt(g d_mean): the angles found then grow with the rate and fall with a longer window, so read them "
         "with the window they were found with; a window of at least " +
         g3(minWindow * kRadToDeg) + " deg (or a rate of at most " +
         g3(p.sampleAngle / (c.moveDisplacement / c.motionSpeed * std::sqrt(dMean / gravity)) * kRadToDeg) +
         " deg/s) avoids this (docs/tilting-test.md, \"Window and rate\")";
}

std::string surfaceCriterionText(const TiltCriteria& c) {
  return "surface_fit_after_failure: least-squares free-surface slope to the horizontal at the first sample " +
         g(c.afterFailure * kRadToDeg) +
         " deg past the repose angle (columns 2 d_mean clear of the end walls and at least 0.15 H deep)";
}

TiltAngles detectAngles(const std::vector<TiltSample>& cv, const TiltCriteria& c, const TiltScales& s,
                        bool complete) {
  TiltAngles out;
  out.heapFormation.criterion = heapCriterionText(c);
  out.repose.criterion = reposeCriterionText(c);
  out.surfaceAfterFailure.criterion = surfaceCriterionText(c);
  const std::size_t n = cv.size();
  if (n < 2 || !(s.dMean > 0) || !(s.bedHeight > 0) || !(s.bedLength > 0)) return out;
  const double layer = s.dMean / s.bedHeight;  // mass fraction of one surface layer
  const double fHeap = c.heapLayers * layer;
  const double comHeap = c.heapComShift * s.dMean * layer;
  const double eps = 1e-9;
  // Heap formation.
  for (std::size_t k = 1; k < n; ++k) {
    if (cv[k].movedFraction < fHeap) continue;
    const double end = cv[k].angle + c.sustain;
    std::size_t j = k;
    double sum = 0.0;
    int cnt = 0;
    while (j < n && cv[j].angle <= end + eps) {
      sum += cv[j].movedFraction;
      ++cnt;
      ++j;
    }
    const bool whole = j < n || cv[n - 1].angle >= end - eps;
    if (!whole && !complete) break;  // not decidable yet
    const double shift = -(cv[j - 1].comAlong - cv[k - 1].comAlong);
    if (sum / cnt >= c.sustainShare * fHeap && shift >= comHeap) {
      out.heapFormation.found = true;
      out.heapFormation.angle = cv[k].angle;
      out.heapFormation.index = k;
      break;
    }
  }
  // Bulk sliding: the IMSBC angle of repose. With the moved test's speed floor (continuous
  // protocol) a window shorter than bulkComSpan(c, s) is judged with the windows after it up
  // to that span from its start: every one must pass the bulk fraction (the bulk keeps moving
  // for that time) and the CoM shift is taken over the span; the angle is the first window's.
  const double span = bulkComSpan(c, s);
  for (std::size_t k = 1; k < n; ++k) {
    if (cv[k].movedFraction < c.bulkFraction) continue;
    std::size_t e = k;
    bool sustained = true;
    if (span > 0.0 && cv[k].time > cv[k - 1].time) {
      while (e < n && cv[e].time - cv[k - 1].time < span) {
        if (cv[e].movedFraction < c.bulkFraction) { sustained = false; break; }
        ++e;
      }
      if (sustained && e == n) {
        if (!complete) break;  // not decidable yet
        e = n - 1;             // the curve ended inside the span: judged on what there is
      } else if (sustained && cv[e].movedFraction < c.bulkFraction) {
        sustained = false;
      }
    }
    if (!sustained) continue;
    const double shift = -(cv[e].comAlong - cv[k - 1].comAlong);
    if (shift >= c.bulkComShift * s.bedLength) {
      out.repose.found = true;
      out.repose.angle = cv[k].angle;
      out.repose.index = k;
      break;
    }
  }
  // A bulk slide is also the onset of flow if nothing came first.
  if (out.repose.found && (!out.heapFormation.found || out.heapFormation.index > out.repose.index)) {
    out.heapFormation.found = true;
    out.heapFormation.angle = out.repose.angle;
    out.heapFormation.index = out.repose.index;
  }
  // Surface angle after failure.
  if (out.repose.found) {
    const double target = out.repose.angle + c.afterFailure;
    for (std::size_t k = out.repose.index; k < n; ++k) {
      if (cv[k].angle + eps < target || std::isnan(cv[k].surfaceAngle)) continue;
      out.surfaceAfterFailure.found = true;
      out.surfaceAfterFailure.angle = cv[k].surfaceAngle;
      out.surfaceAfterFailure.index = k;
      break;
    }
    if (!out.surfaceAfterFailure.found && complete) {
      for (std::size_t k = n; k-- > out.repose.index + 1;) {
        if (std::isnan(cv[k].surfaceAngle)) continue;
        out.surfaceAfterFailure.found = true;
        out.surfaceAfterFailure.angle = cv[k].surfaceAngle;
        out.surfaceAfterFailure.index = k;
        out.surfaceAfterFailure.criterion += " (the run ended earlier: the last sample, " +
                                             g(cv[k].angle * kRadToDeg) + " deg, was used)";
        break;
      }
    }
  }
  return out;
}

AngleStats angleStats(const std::vector<std::optional<double>>& perSeed, const std::string& criterion) {
  AngleStats a;
  a.perSeed = perSeed;
  a.criterion = criterion;
  const SampleStats s = sampleStats(perSeed);
  a.count = s.count;
  a.mean = s.mean;
  a.stdev = s.stdev;
  a.ci95Half = s.ci95Half;
  a.ci95Low = s.count >= 2 ? s.mean - s.ci95Half : kNaN;
  a.ci95High = s.count >= 2 ? s.mean + s.ci95Half : kNaN;
  return a;
}

nlohmann::json AngleStats::toJson() const {
  auto deg = [](double x) {
    return std::isfinite(x) ? nlohmann::json(std::round(x * kRadToDeg * 1e9) / 1e9) : nlohmann::json(nullptr);
  };
  nlohmann::json per = nlohmann::json::array();
  for (const auto& v : perSeed) per.push_back(v ? deg(*v) : nlohmann::json(nullptr));
  nlohmann::json j{{"mean", deg(mean)},
                   {"std", deg(stdev)},
                   {"ci95", std::isfinite(ci95Low) ? nlohmann::json::array({deg(ci95Low), deg(ci95High)})
                                                   : nlohmann::json(nullptr)},
                   {"ci95_half_width", deg(ci95Half)},
                   {"per_seed", per},
                   {"found", count},
                   {"seeds", perSeed.size()},
                   {"criterion", criterion}};
  j["mean_to_half_degree"] =
      std::isfinite(mean) ? nlohmann::json(std::round(2.0 * mean * kRadToDeg) / 2.0) : nlohmann::json(nullptr);
  return j;
}

std::string reposeNotGivenText(std::size_t missing, std::size_t seeds, double maxAngle) {
  char b[400];
  std::snprintf(b, sizeof b,
                "%zu of %zu seeds did not slide in bulk by the end of the tilt (%.1f deg): their angle of repose is "
                "above it, so the mean of the seeds that slid would understate the material's; no IMSBC angle is "
                "given (lower_bound_deg counts those seeds at %.1f deg)",
                missing, seeds, maxAngle * kRadToDeg, maxAngle * kRadToDeg);
  return b;
}

double AngleStats::lowerBound(double reached) const {
  if (perSeed.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (const auto& v : perSeed) sum += v ? *v : reached;
  return sum / static_cast<double>(perSeed.size());
}

void summarizeTilt(TiltResult& r) {
  std::vector<std::optional<double>> h, a, sa;
  for (const auto& s : r.seeds) {
    h.push_back(s.angles.heapFormation.found ? std::optional<double>(s.angles.heapFormation.angle) : std::nullopt);
    a.push_back(s.angles.repose.found ? std::optional<double>(s.angles.repose.angle) : std::nullopt);
    sa.push_back(s.angles.surfaceAfterFailure.found ? std::optional<double>(s.angles.surfaceAfterFailure.angle)
                                                    : std::nullopt);
  }
  r.heapFormation = angleStats(h, heapCriterionText(r.criteria));
  r.repose = angleStats(a, reposeCriterionText(r.criteria));
  r.surfaceAfterFailure = angleStats(sa, surfaceCriterionText(r.criteria));
}

std::string protocolName(TiltProtocolKind k) { return k == TiltProtocolKind::Continuous ? "continuous" : "step"; }

}  // namespace bulkshift::assess
