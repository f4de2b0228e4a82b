// The tilting-box test seed by seed (tilt_session.hpp).
#include "bulkshift/assess/tilt_session.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <cstdio>
#include <string>

#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/core/vec.hpp"
#include "tilt_internal.hpp"
#include "../num_text.hpp"

namespace bulkshift::assess {

namespace {

/// Maps one seed's progress (0..1, "seed 1/1 <stage>") onto the whole run.
class SeedProgress final : public ProgressSink {
 public:
  SeedProgress(ProgressSink& outer, std::size_t index, std::size_t count) : outer_(outer), index_(index), count_(count) {}
  void progress(double fraction, std::string_view stage) override {
    std::string_view rest = stage;
    if (rest.rfind("seed 1/1 ", 0) == 0) rest.remove_prefix(9);
    if (rest == "done") return;  // the whole run reports "done" once, at the end
    const double f = (static_cast<double>(index_) + std::clamp(fraction, 0.0, 1.0)) / static_cast<double>(count_);
    outer_.progress(f, "seed " + std::to_string(index_ + 1) + "/" + std::to_string(count_) + " " + std::string(rest));
  }
  void warning(std::string_view w) override { outer_.warning(w); }

 private:
  ProgressSink& outer_;
  std::size_t index_, count_;
};

/// Forwards a one-seed run's observer calls with the seed's index in the whole request.
class SeedIndexObserver final : public TiltObserver {
 public:
  SeedIndexObserver(std::shared_ptr<TiltObserver> outer, std::size_t index) : outer_(std::move(outer)), index_(index) {}
  void sample(std::size_t, const TiltSample& s) override { outer_->sample(index_, s); }
  void frame(std::size_t, double angle, const TiltSnapshot& f) override { outer_->frame(index_, angle, f); }

 private:
  std::shared_ptr<TiltObserver> outer_;
  std::size_t index_;
};

std::string fmt(double x, const char* f) { return detail::printNum(x, f); }

}  // namespace

TiltResult runTiltBySeed(const TiltRequest& req, ProgressSink& progress, const CancelToken& cancel,
                         const TiltSeedCallback& onSeed, bool* cancelled) {
  if (cancelled) *cancelled = false;
  TiltResult all;
  bool first = true;
  for (std::size_t k = 0; k < req.seeds.size(); ++k) {
    TiltRequest one = req;
    one.seeds = {req.seeds[k]};
    one.outDir.clear();
    if (req.observer) one.observer = std::make_shared<SeedIndexObserver>(req.observer, k);
    SeedProgress sp(progress, k, req.seeds.size());
    TiltResult r;
    try {
      r = runTilt(one, sp, cancel);
    } catch (const Cancelled&) {
      if (cancelled) *cancelled = true;
      break;
    }
    if (first) {
      all = r;
      all.seeds.clear();
      first = false;
    }
    for (const auto& w : r.warnings)
      if (std::find(all.warnings.begin(), all.warnings.end(), w) == all.warnings.end()) all.warnings.push_back(w);
    all.seeds.push_back(std::move(r.seeds.at(0)));
    all.complete = all.seeds.size() == req.seeds.size();
    summarizeTilt(all);
    if (onSeed) onSeed(all);
  }
  if (first) {  // cancelled before any seed finished: an empty result that still names the run
    all.protocol = req.protocol;
    all.criteria = req.criteria;
    all.caseFile = req.base.source;
    all.caseDocument = req.base.document;
    all.complete = false;
    summarizeTilt(all);
  }
  if (!req.outDir.empty() && !all.seeds.empty()) writeTiltOutputs(all, req.outDir);
  if (!cancelled || !*cancelled) progress.progress(1.0, "done");
  return all;
}

rules::svg::LinePlot tiltComPlot(const TiltResult& r, std::optional<double> currentAngle) {
  static const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
  using core::kRadToDeg;
  rules::svg::LinePlot plot;
  plot.title = "Centre-of-mass displacement against tilt (" + protocolName(r.protocol.kind) +
               (r.protocol.kind == TiltProtocolKind::Continuous ? ", " + fmt(r.protocol.rate * kRadToDeg, "%g") + " deg/s)"
                                                                 : ", step " + fmt(r.protocol.stepAngle * kRadToDeg, "%g") + " deg)");
  plot.xLabel = "tilt angle (deg)";
  plot.yLabel = "CoM displacement (mm)";
  for (std::size_t k = 0; k < r.seeds.size(); ++k) {
    const auto& s = r.seeds[k];
    rules::svg::Series a, n;
    a.label = "downhill, seed " + std::to_string(s.seed);
    n.label = "normal, seed " + std::to_string(s.seed);
    a.color = n.color = kColors[k % 8];
    n.dashed = true;
    for (const auto& t : s.curve) {
      a.x.push_back(t.angle * kRadToDeg);
      n.x.push_back(t.angle * kRadToDeg);
      a.y.push_back(-t.comAlong * 1e3);
      n.y.push_back(t.comNormal * 1e3);
    }
    plot.series.push_back(std::move(a));
    plot.series.push_back(std::move(n));
  }
  // A mean over only some of the seeds says so in its label (AngleStats::everySeed).
  auto of = [](const AngleStats& a) {
    return a.everySeed() ? std::string()
                         : " (" + std::to_string(a.count) + " of " + std::to_string(a.perSeed.size()) + " seeds)";
  };
  if (r.heapFormation.count)
    plot.markers.push_back({r.heapFormation.mean * kRadToDeg,
                            "heap formation " + fmt(r.heapFormation.mean * kRadToDeg, "%.1f") + of(r.heapFormation), "#2ca02c"});
  if (r.repose.count)
    plot.markers.push_back({r.repose.mean * kRadToDeg, "repose " + fmt(r.repose.mean * kRadToDeg, "%.1f") + of(r.repose), "#d62728"});
  if (currentAngle) plot.markers.push_back({*currentAngle * kRadToDeg, "now " + fmt(*currentAngle * kRadToDeg, "%.1f"), "#555555"});
  return plot;
}

TiltResult tiltResultFromJson(const nlohmann::json& j) {
  using core::kDegToRad;
  TiltResult r;
  std::string where;
  auto num = [](const nlohmann::json& v) {
    return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
  };
  try {
    where = "";
    if (!j.is_object() || j.value("schema", std::string()) != "bulkshift.tilt-result/1")
      throw std::invalid_argument("expected a bulkshift.tilt-result/1 document");
    r.complete = j.value("complete", true);
    r.caseFile = j.value("case", std::string());
    r.timeStep = j.value("time_step_s", 0.0);
    r.contactTime = j.value("contact_time_s", 0.0);
    r.impactSpeed = j.value("impact_speed_m_s", 0.0);
    where = "/protocol";
    const auto& p = j.at("protocol");
    r.protocol.kind = p.at("kind").get<std::string>() == "continuous" ? TiltProtocolKind::Continuous : TiltProtocolKind::StepRelax;
    if (p.contains("rate_deg_per_s")) r.protocol.rate = num(p["rate_deg_per_s"]) * kDegToRad;
    if (p.contains("step_deg")) r.protocol.stepAngle = num(p["step_deg"]) * kDegToRad;
    // The rest of the protocol and the criteria as the run had them: the criterion texts and
    // the IMSBC lower bound (AngleStats::lowerBound at max_angle) are rebuilt from them, and a
    // result read back used to describe the default criteria rather than the run's.
    // One table: the field, where it goes, and its scale (kDegToRad for an angle, 1 otherwise).
    struct Field {
      const char* name;
      double* to;
      double scale;
    };
    auto read = [](const nlohmann::json& o, std::initializer_list<Field> fields) {
      for (const Field& f : fields)
        if (o.contains(f.name) && o[f.name].is_number()) *f.to = o[f.name].get<double>() * f.scale;
    };
    TiltProtocol& q = r.protocol;
    read(p, {{"max_angle_deg", &q.maxAngle, kDegToRad}, {"stop_after_failure_deg", &q.stopAfterFailure, kDegToRad},
             {"sample_deg", &q.sampleAngle, kDegToRad}, {"spin_up_deg", &q.spinUpAngle, kDegToRad},
             {"step_rate_deg_per_s", &q.stepRate, kDegToRad}, {"coarse_step_deg", &q.coarseStepAngle, kDegToRad},
             {"hold_ke_threshold", &q.holdKeThreshold, 1.0}, {"min_hold_s", &q.minHold, 1.0},
             {"max_hold_s", &q.maxHold, 1.0}, {"coarse_quiet_share", &q.coarseQuietShare, 1.0}});
    if (p.contains("stop_after_failure_deg") && p["stop_after_failure_deg"].is_null()) q.stopAfterFailure = -1.0;
    where = "/criteria";
    if (j.contains("criteria")) {
      TiltCriteria& c = r.criteria;
      read(j.at("criteria"),
           {{"move_displacement_d", &c.moveDisplacement, 1.0}, {"motion_speed_sqrt_gd", &c.motionSpeed, 1.0},
            {"moved_speed_sqrt_gd", &c.movedSpeed, 1.0}, {"heap_layers", &c.heapLayers, 1.0},
            {"sustain_deg", &c.sustain, kDegToRad}, {"sustain_share", &c.sustainShare, 1.0},
            {"heap_com_shift_d", &c.heapComShift, 1.0}, {"bulk_fraction", &c.bulkFraction, 1.0},
            {"bulk_com_shift_l", &c.bulkComShift, 1.0}, {"after_failure_deg", &c.afterFailure, kDegToRad}});
    }
    where = "/seeds";
    const auto& seeds = j.at("seeds");
    const auto& curves = j.at("curves");
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      where = "/seeds/" + std::to_string(k);
      const auto& sj = seeds.at(k);
      TiltSeedResult s;
      s.seed = sj.at("seed").get<std::uint64_t>();
      s.particles = sj.value("particles", std::size_t{0});
      s.mass = sj.value("mass_kg_per_slice", 0.0);
      s.packingFraction = sj.value("packing_fraction", 0.0);
      s.scales.bedHeight = sj.value("bed_height_m", 0.0);
      s.scales.bedLength = sj.value("bed_length_m", 0.0);
      s.scales.dMean = sj.value("d_mean_m", 0.0);
      s.steps = sj.value("steps", std::uint64_t{0});
      s.wallSeconds = sj.value("wall_seconds", 0.0);
      s.stoppedEarly = sj.value("stopped_early", false);
      s.maxOverlapRatio = sj.value("max_overlap_ratio", 0.0);
      s.maxOverlapAngle = sj.value("max_overlap_angle_deg", 0.0) * kDegToRad;
      s.maxApproachSpeed = sj.value("max_approach_speed_m_s", 0.0);
      if (sj.contains("max_approach_angle_deg") && sj["max_approach_angle_deg"].is_number())
        s.maxApproachAngle = sj["max_approach_angle_deg"].get<double>() * kDegToRad;
      if (sj.contains("fastest_contact_steps") && sj["fastest_contact_steps"].is_number())
        s.fastestContactSteps = sj["fastest_contact_steps"].get<double>();
      auto est = [&](const char* name, AngleEstimate& e) {
        const auto& ej = sj.at(name);
        e.found = ej.value("found", false);
        if (e.found) e.angle = num(ej.at("angle_deg")) * kDegToRad;
        e.index = ej.value("sample", std::size_t{0});
        e.criterion = ej.value("criterion", std::string());
      };
      est("heap_formation", s.angles.heapFormation);
      est("repose", s.angles.repose);
      est("surface_after_failure", s.angles.surfaceAfterFailure);
      where = "/curves/" + std::to_string(k);
      const auto& cj = curves.at(k);
      const auto& ang = cj.at("angle_deg");
      for (std::size_t i = 0; i < ang.size(); ++i) {
        TiltSample t;
        auto col = [&](const char* name) { return cj.contains(name) && i < cj[name].size() ? num(cj[name][i]) : std::numeric_limits<double>::quiet_NaN(); };
        t.angle = num(ang[i]) * kDegToRad;
        t.time = col("time_s");
        t.comAlong = col("com_along_m");
        t.comNormal = col("com_normal_m");
        t.kineticEnergy = col("kinetic_energy_j");
        t.keMaxWindow = col("ke_max_window_rel");
        t.movedFraction = col("moved_fraction");
        t.inMotionFraction = col("in_motion_fraction");
        t.surfaceSlope = col("surface_slope_box_deg") * kDegToRad;
        t.surfaceAngle = col("surface_angle_deg") * kDegToRad;
        t.spilledFraction = col("spilled_fraction");
        t.spilledMass = col("spilled_mass_kg");
        const double n = col("particles");
        t.particles = std::isfinite(n) ? static_cast<std::size_t>(n) : 0;
        t.hold = col("hold_s");
        s.curve.push_back(t);
      }
      r.seeds.push_back(std::move(s));
    }
    where = "/warnings";
    if (j.contains("warnings"))
      for (const auto& w : j["warnings"]) r.warnings.push_back(w.get<std::string>());
  } catch (const std::exception& e) {
    core::Diagnostics d;
    d.error(where.empty() ? "/" : where, std::string("not a readable tilt result: ") + e.what());
    throw core::InputError(d);
  }
  summarizeTilt(r);
  return r;
}

}  // namespace bulkshift::assess
