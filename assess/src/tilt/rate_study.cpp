// The tilting test against the tilt rate (rate_study.hpp).
#include "bulkshift/assess/rate_study.hpp"
#include "bulkshift/assess/output_dir.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string_view>

#include "bulkshift/core/checkpoint.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/core/vec.hpp"
#include "bulkshift/rules/svg_plot.hpp"
#include "tilt_internal.hpp"
#include "../num_text.hpp"

namespace bulkshift::assess {

namespace fs = std::filesystem;
namespace svg = rules::svg;
using core::kDegToRad;
using core::kRadToDeg;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
nlohmann::json deg(double x) { return std::isfinite(x) ? num(std::round(x * kRadToDeg * 1e9) / 1e9) : nlohmann::json(nullptr); }

std::string fmt(double x, const char* f = "%.4g") { return detail::printNum(x, f, ""); }

std::string rateLabel(double rate) { return rate > 0.0 ? fmt(rate * kRadToDeg, "%g") + " deg/s" : "step-and-relax"; }

class PointProgress final : public ProgressSink {
 public:
  PointProgress(ProgressSink& outer, double lo, double hi, std::string label)
      : outer_(outer), lo_(lo), hi_(hi), label_(std::move(label)) {}
  void progress(double f, std::string_view stage) override {
    outer_.progress(lo_ + (hi_ - lo_) * std::clamp(f, 0.0, 1.0), label_ + ": " + std::string(stage));
  }
  void warning(std::string_view m) override { outer_.warning(m); }

 private:
  ProgressSink& outer_;
  double lo_, hi_;
  std::string label_;
};

RatePoint runPoint(const RateStudyRequest& req, double rate, ProgressSink& progress, double lo, double hi,
                   const CancelToken& cancel) {
  TiltRequest t = req.base;
  t.outDir.clear();
  if (rate > 0.0) {
    t.protocol.kind = TiltProtocolKind::Continuous;
    t.protocol.rate = rate;
  } else {
    t.protocol.kind = TiltProtocolKind::StepRelax;
  }
  PointProgress p(progress, lo, hi, rateLabel(rate));
  RatePoint pt;
  pt.rate = rate;
  pt.result = runTilt(t, p, cancel);
  pt.heap = pt.result.heapFormation;
  pt.repose = pt.result.repose;
  pt.surface = pt.result.surfaceAfterFailure;
  double sum = 0.0;
  int n = 0;
  for (const auto& s : pt.result.seeds) {
    const double f = s.angles.heapFormation.found ? flowAfter(s, s.angles.heapFormation.angle, req.flowWindow) : kNaN;
    pt.flowPerSeed.push_back(f);
    if (std::isfinite(f)) {
      sum += f;
      ++n;
    }
  }
  pt.flowMean = n ? sum / n : kNaN;
  return pt;
}

bool settledBetween(const RatePoint& a, const RatePoint& b, double tol) {
  if (a.heap.count == 0 || b.heap.count == 0 || a.repose.count == 0 || b.repose.count == 0) return false;
  return std::fabs(a.heap.mean - b.heap.mean) < tol && std::fabs(a.repose.mean - b.repose.mean) < tol;
}

void writeOutputs(const RateStudyResult& r, const std::string& dir) {
  if (dir.empty()) return;
  fs::create_directories(dir);
  core::writeFileAtomic((fs::path(dir) / "rate_study.json").string(), r.toJson().dump(2) + "\n");
  std::ostringstream csv;
  csv << "rate_deg_per_s,protocol,heap_mean_deg,heap_std_deg,repose_mean_deg,repose_std_deg,surface_mean_deg,flow_after_heap_d\n";
  for (const auto& p : r.points)
    csv << fmt(p.rate * kRadToDeg, "%.9g") << ',' << (p.rate > 0 ? "continuous" : "step") << ','
        << fmt(p.heap.mean * kRadToDeg, "%.6g") << ',' << fmt(p.heap.stdev * kRadToDeg, "%.6g") << ','
        << fmt(p.repose.mean * kRadToDeg, "%.6g") << ',' << fmt(p.repose.stdev * kRadToDeg, "%.6g") << ','
        << fmt(p.surface.mean * kRadToDeg, "%.6g") << ',' << fmt(p.flowMean, "%.6g") << '\n';
  core::writeFileAtomic((fs::path(dir) / "rate_study.csv").string(), csv.str());
  // The seed's Fig. 2: CoM displacement against the tilt angle, one line per rate (first seed).
  svg::LinePlot com;
  com.title = "Centre-of-mass displacement against tilt angle, by tilt rate (first seed)";
  com.xLabel = "tilt angle (deg)";
  com.yLabel = "downhill CoM displacement along the base (mm)";
  for (std::size_t k = 0; k < r.points.size(); ++k) {
    const auto& p = r.points[k];
    if (p.result.seeds.empty()) continue;
    svg::Series s;
    s.label = rateLabel(p.rate);
    s.color = kColors[k % 8];
    s.dashed = p.rate == 0.0;
    for (const auto& t : p.result.seeds.front().curve) {
      s.x.push_back(t.angle * kRadToDeg);
      s.y.push_back(-t.comAlong * 1e3);
    }
    com.series.push_back(std::move(s));
  }
  core::writeFileAtomic((fs::path(dir) / "rate_com.svg").string(), com.render());
  // Angles against the rate (continuous rates only: the step limit has no rate to stand at).
  svg::LinePlot ang;
  ang.title = "Critical angles against tilt rate (seed means)";
  ang.xLabel = "tilt rate (deg/s)";
  ang.yLabel = "angle (deg)";
  svg::Series h, rp;
  h.label = "heap formation";
  h.color = "#2ca02c";
  rp.label = "angle of repose";
  rp.color = "#d62728";
  std::vector<const RatePoint*> cont;
  for (const auto& p : r.points)
    if (p.rate > 0.0) cont.push_back(&p);
  std::sort(cont.begin(), cont.end(), [](const RatePoint* a, const RatePoint* b) { return a->rate < b->rate; });
  for (const auto* p : cont) {
    h.x.push_back(p->rate * kRadToDeg);
    h.y.push_back(p->heap.count ? p->heap.mean * kRadToDeg : kNaN);
    rp.x.push_back(p->rate * kRadToDeg);
    rp.y.push_back(p->repose.count ? p->repose.mean * kRadToDeg : kNaN);
  }
  // A dot at each rate: the data are at discrete rates, and a single rate drew no line at all
  // (an empty rate_angles.svg).
  h.points = rp.points = true;
  ang.series = {h, rp};
  core::writeFileAtomic((fs::path(dir) / "rate_angles.svg").string(), ang.render());
}

}  // namespace

double flowAfter(const TiltSeedResult& s, double a, double window) {
  const auto& c = s.curve;
  auto at = [&](double angle) {
    for (std::size_t k = 1; k < c.size(); ++k)
      if (c[k].angle >= angle - 1e-12) {
        const double a0 = c[k - 1].angle, a1 = c[k].angle;
        const double w = a1 > a0 ? std::clamp((angle - a0) / (a1 - a0), 0.0, 1.0) : 1.0;
        return c[k - 1].comAlong + w * (c[k].comAlong - c[k - 1].comAlong);
      }
    return kNaN;
  };
  if (c.empty() || !(s.scales.dMean > 0.0)) return kNaN;
  const double x0 = at(a), x1 = at(a + window);
  return (x0 - x1) / s.scales.dMean;  // downhill is -x
}

nlohmann::json RateStudyResult::toJson() const {
  nlohmann::json j;
  j["schema"] = "bulkshift.rate_study/1";
  j["mode"] = converge ? "convergence" : "list";
  j["tolerance_deg"] = deg(tolerance);
  j["converged"] = converged;
  j["converged_rate_deg_per_s"] = converged ? deg(convergedRate) : nlohmann::json(nullptr);
  j["status"] = status;
  j["flow_after_heap"] = "downhill CoM shift along the base from the heap-formation angle to 3 deg past it, in d_mean";
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : points) {
    nlohmann::json fl = nlohmann::json::array();
    for (double f : p.flowPerSeed) fl.push_back(num(f));
    pts.push_back({{"tilt_rate_deg_per_s", p.rate > 0 ? deg(p.rate) : nlohmann::json(0.0)},
                   {"protocol", p.rate > 0 ? "continuous" : "step"},
                   {"heap_formation_angle_deg", p.heap.toJson()},
                   {"repose_angle_deg", p.repose.toJson()},
                   {"surface_angle_after_failure_deg", p.surface.toJson()},
                   {"flow_after_heap_d", {{"mean", num(p.flowMean)}, {"per_seed", fl}}}});
  }
  j["points"] = pts;
  return j;
}

RateStudyResult runRateStudy(const RateStudyRequest& req, ProgressSink& progress, const CancelToken& cancel) {
  core::Diagnostics d;
  if (req.rates.empty()) d.error("--rate-study", "expected at least one rate");
  for (double r : req.rates)
    if (!(r > 0.0) || !std::isfinite(r)) d.error("--rate-study", "expected rates > 0 deg/s, got " + fmt(r * kRadToDeg) + " deg/s");
  if (req.converge && !(req.tolerance > 0.0)) d.error("--tolerance", "expected an angle > 0");
  if (req.converge && req.maxRates < 2) d.error("--max-rates", "expected at least 2");
  if (d.hasErrors()) throw core::InputError(d);
  prepareOutputDir(req.outDir, progress);
  RateStudyResult out;
  out.converge = req.converge;
  out.tolerance = req.tolerance;
  out.convergedRate = kNaN;
  std::vector<double> rates = req.rates;
  if (req.converge) {
    rates = {req.rates.front()};
    for (int k = 1; k < req.maxRates && rates.back() * 0.5 >= req.minRate * (1.0 - 1e-12); ++k) rates.push_back(rates.back() * 0.5);
  } else {
    std::sort(rates.begin(), rates.end(), [](double a, double b) { return a > b; });
  }
  const double total = static_cast<double>(rates.size() + (req.includeStep ? 1 : 0));
  std::size_t k = 0;
  try {
    for (; k < rates.size(); ++k) {
      out.points.push_back(runPoint(req, rates[k], progress, static_cast<double>(k) / total, static_cast<double>(k + 1) / total, cancel));
      if (req.converge && k > 0 && settledBetween(out.points[k - 1], out.points[k], req.tolerance)) {
        out.converged = true;
        out.convergedRate = rates[k - 1];
        ++k;
        break;
      }
    }
    if (req.includeStep) out.points.push_back(runPoint(req, 0.0, progress, static_cast<double>(k) / total, 1.0, cancel));
  } catch (const Cancelled&) {
    out.status = "cancelled after " + std::to_string(out.points.size()) + " point(s)";
    writeOutputs(out, req.outDir);
    throw;
  }
  if (req.converge)
    out.status = out.converged ? "converged: both angles changed by less than " + fmt(req.tolerance * kRadToDeg, "%g") +
                                     " deg from " + rateLabel(out.convergedRate) + " to half that rate"
                               : "not converged down to " + rateLabel(rates.back());
  else
    out.status = "done";
  writeOutputs(out, req.outDir);
  progress.progress(1.0, "done");
  return out;
}

}  // namespace bulkshift::assess
