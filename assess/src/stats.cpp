// Statistics over repeats (stats.hpp).
#include "bulkshift/assess/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bulkshift::assess {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Regularised incomplete beta I_x(a, b) (continued fraction, Lentz).
double betaCf(double a, double b, double x) {
  const double tiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 300; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a - 1.0 + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + 1.0 + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < 1e-15) break;
  }
  return h;
}

double incompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double lbt = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double bt = std::exp(lbt);
  if (x < (a + 1.0) / (a + b + 2.0)) return bt * betaCf(a, b, x) / a;
  return 1.0 - bt * betaCf(b, a, 1.0 - x) / b;
}

/// P(T <= t) for Student's t with nu degrees of freedom, t >= 0.
double studentCdf(double t, double nu) { return 1.0 - 0.5 * incompleteBeta(0.5 * nu, 0.5, nu / (nu + t * t)); }
}  // namespace

double studentT(double confidence, int dof) {
  if (dof < 1 || !(confidence > 0.0 && confidence < 1.0)) return kNaN;
  const double target = 0.5 * (1.0 + confidence);
  double lo = 0.0, hi = 1e4;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (studentCdf(mid, dof) < target) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}


SampleStats sampleStats(const std::vector<std::optional<double>>& values) {
  SampleStats s;
  double sum = 0.0;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -s.min;
  for (const auto& v : values)
    if (v && std::isfinite(*v)) {
      sum += *v;
      s.min = std::min(s.min, *v);
      s.max = std::max(s.max, *v);
      ++s.count;
    }
  s.mean = s.count ? sum / s.count : kNaN;
  if (!s.count) s.min = s.max = kNaN;
  s.stdev = s.ci95Half = kNaN;
  if (s.count >= 2) {
    double ss = 0.0;
    for (const auto& v : values)
      if (v && std::isfinite(*v)) ss += (*v - s.mean) * (*v - s.mean);
    s.stdev = std::sqrt(ss / (s.count - 1));
    s.ci95Half = studentT(0.95, s.count - 1) * s.stdev / std::sqrt(static_cast<double>(s.count));
  }
  return s;
}

}  // namespace bulkshift::assess
