// Response over the steady-state window, the spectrum, and the capsize margins M1 and M3
// (roll.hpp; docs/roll.md). M2 is evaluated during the run (roll_sim.cpp).
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "bulkshift/assess/roll.hpp"

namespace bulkshift::assess {

using core::kDegToRad;
using core::kPi;
using core::Vec2;

std::vector<SpectrumPeak> spectrumPeaks(const std::vector<double>& xIn, double dt, int maxPeaks, double relThreshold) {
  std::vector<SpectrumPeak> peaks;
  const std::size_t n = xIn.size();
  if (n < 16 || !(dt > 0.0)) return peaks;
  double mean = 0.0;
  for (double v : xIn) mean += v;
  mean /= static_cast<double>(n);
  std::vector<double> x(n);
  double wsum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double w = 0.5 * (1.0 - std::cos(2.0 * kPi * static_cast<double>(k) / static_cast<double>(n - 1)));
    x[k] = (xIn[k] - mean) * w;
    wsum += w;
  }
  const std::size_t nb = n / 2;
  std::vector<double> mag(nb + 1, 0.0);
  for (std::size_t b = 0; b <= nb; ++b) {
    // Direct DFT with a recurrence for the twiddle (exact enough for n of a few 1e4).
    const double th = -2.0 * kPi * static_cast<double>(b) / static_cast<double>(n);
    const std::complex<double> step(std::cos(th), std::sin(th));
    std::complex<double> tw(1.0, 0.0), s(0.0, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      s += x[k] * tw;
      tw *= step;
      if ((k & 255) == 255) tw = std::polar(1.0, th * static_cast<double>(k + 1));
    }
    mag[b] = 2.0 * std::abs(s) / wsum;
  }
  double top = 0.0;
  for (std::size_t b = 2; b < nb; ++b) top = std::max(top, mag[b]);
  if (!(top > 0.0)) return peaks;
  const double df = 2.0 * kPi / (static_cast<double>(n) * dt);
  for (std::size_t b = 2; b < nb; ++b) {
    if (!(mag[b] > mag[b - 1] && mag[b] >= mag[b + 1]) || mag[b] < relThreshold * top) continue;
    const double lm = std::log(std::max(mag[b - 1], 1e-300)), l0 = std::log(mag[b]),
                 lp = std::log(std::max(mag[b + 1], 1e-300));
    const double den = lm - 2.0 * l0 + lp;
    const double delta = den < 0.0 ? 0.5 * (lm - lp) / den : 0.0;
    SpectrumPeak p;
    p.omega = (static_cast<double>(b) + delta) * df;
    p.amplitude = std::exp(l0 - 0.25 * (lm - lp) * delta);
    peaks.push_back(p);
  }
  std::sort(peaks.begin(), peaks.end(), [](const SpectrumPeak& a, const SpectrumPeak& b) { return a.amplitude > b.amplitude; });
  if (static_cast<int>(peaks.size()) > maxPeaks) peaks.resize(static_cast<std::size_t>(maxPeaks));
  return peaks;
}

namespace {

/// The cargo CoM (hull axes) averaged over the last whole wave period of the series (the
/// trapezoid rule over the samples in it), minus the CoM at the start; `from` is where the
/// interval starts and `swing` the CoM's peak-to-peak range over it. Without a whole period
/// (or a wave), the end minus the start, from = the end, swing = 0.
Vec2 netComShift(const RollSeries& s, double omega, double& from, Vec2& swing) {
  const auto& q = s.samples;
  const Vec2 c0 = q.front().cargoCom;
  const double tEnd = q.back().t;
  from = tEnd;
  swing = Vec2::Zero();
  if (!(omega > 0.0)) return q.back().cargoCom - c0;
  const double t0 = tEnd - 2.0 * kPi / omega;
  if (t0 < q.front().t) return q.back().cargoCom - c0;
  std::size_t k0 = q.size() - 1;
  while (k0 > 0 && q[k0 - 1].t >= t0 - 1e-12) --k0;
  if (k0 + 1 >= q.size()) return q.back().cargoCom - c0;
  Vec2 sum = Vec2::Zero(), lo = q[k0].cargoCom, hi = q[k0].cargoCom;
  for (std::size_t k = k0 + 1; k < q.size(); ++k) {
    sum += 0.5 * (q[k - 1].cargoCom + q[k].cargoCom) * (q[k].t - q[k - 1].t);
    lo = lo.cwiseMin(q[k].cargoCom);
    hi = hi.cwiseMax(q[k].cargoCom);
  }
  from = q[k0].t;
  swing = hi - lo;
  return sum / (tEnd - from) - c0;
}

}  // namespace

RollResponse analyseResponse(const RollSeries& s, double omega, const SteadyStateRule& rule) {
  RollResponse r;
  r.maxAbsRoll = s.maxAbsRoll;
  if (s.samples.size() < 2) return r;
  const double tEnd = s.samples.back().t;
  double len = rule.maxFraction * tEnd;
  if (omega > 0.0) len = std::min(len, rule.periods * 2.0 * kPi / omega);
  r.windowEnd = tEnd;
  r.windowStart = tEnd - len;
  std::vector<double> phi;
  double sum = 0.0, moving = 0.0;
  for (const auto& q : s.samples) {
    if (q.t + 1e-12 < r.windowStart) continue;
    phi.push_back(q.phi);
    sum += q.phi;
    moving += q.movingFraction;
    r.windowPeak = std::max(r.windowPeak, std::abs(q.phi));
  }
  if (phi.size() < 8) return r;
  r.bias = sum / static_cast<double>(phi.size());
  r.movingFraction = moving / static_cast<double>(phi.size());
  // Cycles between successive upward crossings of the bias: half the range in each.
  double ampSum = 0.0;
  int cycles = 0;
  bool started = false;
  double hi = -1e300, lo = 1e300;
  for (std::size_t k = 1; k < phi.size(); ++k) {
    const bool up = phi[k - 1] < r.bias && phi[k] >= r.bias;
    if (up) {
      if (started) {
        ampSum += 0.5 * (hi - lo);
        ++cycles;
      }
      started = true;
      hi = -1e300;
      lo = 1e300;
    }
    hi = std::max(hi, phi[k]);
    lo = std::min(lo, phi[k]);
  }
  r.cycles = cycles;
  r.meanAmplitude = cycles ? ampSum / cycles : 0.5 * (*std::max_element(phi.begin(), phi.end()) - *std::min_element(phi.begin(), phi.end()));
  const double dtS = (s.samples.back().t - s.samples.front().t) / static_cast<double>(s.samples.size() - 1);
  // Samples are uniform except the last (capsize or the end); the spectrum uses them as uniform.
  r.peaks = spectrumPeaks(phi, dtS, 3, 0.1);
  r.comShift = netComShift(s, omega, r.comShiftFrom, r.comSwing);
  r.valid = cycles >= 2 && !s.capsized;
  return r;
}

std::vector<HalfCycle> halfCycles(const RollSeries& s) {
  std::vector<HalfCycle> out;
  const auto& q = s.samples;
  // The crossings of phi = 0: the instant linearly interpolated, the CoM taken at the sample
  // nearer to it (samples are sample_interval_s apart: the CoM of a bed at rest moves little
  // in one).
  struct Crossing {
    double t;
    std::size_t k;  // the sample nearer the crossing
  };
  std::vector<Crossing> xs;
  for (std::size_t k = 1; k < q.size(); ++k) {
    const double a = q[k - 1].phi, b = q[k].phi;
    if ((a >= 0.0) != (b >= 0.0)) {  // phi = 0 counts to the positive side
      const double u = a / (a - b);
      xs.push_back({q[k - 1].t + u * (q[k].t - q[k - 1].t), u < 0.5 ? k - 1 : k});
    }
  }
  for (std::size_t c = 1; c < xs.size(); ++c) {
    HalfCycle h;
    h.start = xs[c - 1].t;
    h.end = xs[c].t;
    for (std::size_t k = xs[c - 1].k; k <= xs[c].k; ++k) {
      if (std::abs(q[k].phi) > std::abs(h.peak)) h.peak = q[k].phi;
      h.movingFraction = std::max(h.movingFraction, q[k].movingFraction);
    }
    h.shift = q[xs[c].k].cargoCom.x() - q[xs[c - 1].k].cargoCom.x();
    out.push_back(h);
  }
  return out;
}

CargoFlow cargoFlow(const std::vector<HalfCycle>& cycles, double threshold) {
  CargoFlow f;
  f.threshold = threshold;
  f.halfCycles = static_cast<int>(cycles.size());
  for (const auto& h : cycles) {
    const double a = std::abs(h.peak);
    if (flows(h, threshold)) {
      ++f.flowing;
      f.onsetRoll = f.onsetRoll ? std::min(*f.onsetRoll, a) : a;
    } else {
      f.heldToRoll = f.heldToRoll ? std::max(*f.heldToRoll, a) : a;
    }
    if (std::abs(h.shift) > std::abs(f.largestShift)) {
      f.largestShift = h.shift;
      f.largestShiftPeak = h.peak;
    }
  }
  return f;
}

ResidualStability residualStability(const RestoringMoment& total, double displacement, double cargoMass, Vec2 d,
                                    double limitAngle, double lengthScale, double g) {
  ResidualStability r;
  r.heelLimit = 12.0 * kDegToRad;
  r.requiredArea = 0.075 / lengthScale;
  const double lim = limitAngle > 0 ? limitAngle : 0.5 * kPi;
  // Restoring minus heeling (the shift's extra weight moment, restoring sign convention).
  auto f = [&](double p) { return total(p) + cargoMass * g * (d.x() * std::cos(p) - d.y() * std::sin(p)); };
  const double dir = f(0.0) < 0.0 ? 1.0 : (f(0.0) > 0.0 ? -1.0 : 1.0);
  auto F = [&](double u) { return dir * f(dir * u); };
  const double du = 0.1 * kDegToRad;
  double u0 = 0.0;
  if (F(0.0) < 0.0) {
    double u = 0.0;
    bool found = false;
    while (u < lim) {
      const double u1 = std::min(lim, u + du);
      if (F(u1) >= 0.0) {
        double a = u, b = u1;
        for (int it = 0; it < 60; ++it) {
          const double m = 0.5 * (a + b);
          (F(m) >= 0.0 ? b : a) = m;
        }
        u0 = 0.5 * (a + b);
        found = true;
        break;
      }
      u = u1;
    }
    if (!found) {
      r.found = false;
      r.heel = dir * lim;
      r.margin = -1.0;
      return r;
    }
  }
  r.found = true;
  r.heel = dir * u0;
  // Largest difference between u0 and the limit.
  double uMax = u0, fMax = F(u0);
  const int nScan = static_cast<int>(std::ceil((lim - u0) / du));
  for (int k = 1; k <= nScan; ++k) {
    const double u = k == nScan ? lim : u0 + k * du;
    if (F(u) > fMax) {
      fMax = F(u);
      uMax = u;
    }
  }
  const double uEnd = std::min({uMax, 40.0 * kDegToRad, lim});
  double area = 0.0;
  if (uEnd > u0) {
    const int n = std::max(8, static_cast<int>(std::ceil((uEnd - u0) / du)) * 2);
    const double h = (uEnd - u0) / n;
    for (int k = 0; k <= n; ++k) {
      const double wgt = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      area += wgt * F(u0 + k * h);
    }
    area *= h / 3.0 / (displacement * g);
  }
  r.areaTo = dir * uEnd;
  r.residualArea = area;
  r.margin = std::min(1.0 - u0 / r.heelLimit, r.residualArea / r.requiredArea - 1.0);
  return r;
}

CriticalAmplitude criticalAmplitude(double omega, const std::function<bool(double, double)>& capsizes,
                                    const CriticalAmplitudeSpec& spec, ProgressSink& progress, const CancelToken& cancel) {
  CriticalAmplitude out;
  out.omega = omega;
  const int n = std::max(2, spec.scanPoints);
  const int budget = static_cast<int>(spec.phases.size()) *
                     (n + static_cast<int>(std::ceil(std::log2(std::max(1.0, spec.aMax / spec.tolerance)))) + 1);
  double best = std::numeric_limits<double>::infinity(), bestLo = 0.0;
  auto run = [&](double a, double ph) {
    if (cancel.cancelled()) throw Cancelled{};
    const bool c = capsizes(a, ph);
    ++out.runs;
    out.scan.emplace_back(a, c);
    progress.progress(std::min(1.0, static_cast<double>(out.runs) / budget), "critical amplitude");
    return c;
  };
  for (double ph : spec.phases) {
    double lo = 0.0, hi = -1.0;
    for (int k = 0; k < n; ++k) {
      double a = spec.aMin * std::pow(spec.aMax / spec.aMin, static_cast<double>(k) / (n - 1));
      const bool last = a >= best;
      if (last) a = best;  // another phase capsized here: only a smaller amplitude can improve
      if (run(a, ph)) {
        hi = a;
        break;
      }
      lo = a;
      if (last) break;
    }
    if (hi < 0) continue;
    while (hi - lo > spec.tolerance) {
      const double m = 0.5 * (lo + hi);
      if (m <= lo || m >= hi) break;  // lo and hi are adjacent doubles: as fine as it gets
      (run(m, ph) ? hi : lo) = m;
    }
    if (hi < best) {
      best = hi;
      bestLo = lo;
    }
  }
  out.found = std::isfinite(best);
  out.amplitude = out.found ? best : 0.0;
  out.lowerBound = out.found ? bestLo : spec.aMax;
  return out;
}

}  // namespace bulkshift::assess
