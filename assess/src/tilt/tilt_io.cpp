// Tilt cases: a pour case (case_io.cpp) plus a "tilt" object, with every problem reported
// as "<file>: <pointer>: expected <what>, got <value>" (docs/input-format.md, "Tilt cases").
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "../json_util.hpp"
#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/core/vec.hpp"

namespace bulkshift::assess {

namespace {

using detail::json;
using detail::ObjectReader;
using detail::Range;
using detail::Reporter;
using core::kDegToRad;

/// A number in degrees stored in radians.
bool degrees(ObjectReader& r, std::string_view key, double& rad, const Range& range) {
  double d = rad / kDegToRad;
  if (!r.number(key, d, range)) return false;
  rad = d * kDegToRad;
  return true;
}

void readCriteria(const Reporter& rep, const json* node, TiltCriteria& c) {
  ObjectReader r(rep, node, "/tilt/criteria",
                 {"move_displacement_d", "motion_speed_sqrt_gd", "moved_speed_sqrt_gd", "heap_layers", "sustain_deg", "sustain_share",
                  "heap_com_shift_d", "bulk_fraction", "bulk_com_shift_l", "after_failure_deg"},
                 "a criteria object");
  r.number("move_displacement_d", c.moveDisplacement, Range::gt(0));
  r.number("motion_speed_sqrt_gd", c.motionSpeed, Range::gt(0));
  r.number("moved_speed_sqrt_gd", c.movedSpeed, Range::ge(0));
  r.number("heap_layers", c.heapLayers, Range::gt(0));
  degrees(r, "sustain_deg", c.sustain, Range::ge(0));
  r.number("sustain_share", c.sustainShare, Range::ge(0));
  r.number("heap_com_shift_d", c.heapComShift, Range::ge(0));
  r.number("bulk_fraction", c.bulkFraction, Range::between(0, false, 1, true));
  r.number("bulk_com_shift_l", c.bulkComShift, Range::ge(0));
  degrees(r, "after_failure_deg", c.afterFailure, Range::ge(0));
}

void readTilt(const Reporter& rep, const json* node, TiltRequest& t, std::uint64_t baseSeed) {
  ObjectReader r(rep, node, "/tilt",
                 {"description", "protocol", "rate_deg_per_s", "max_angle_deg", "stop_after_failure_deg", "sample_deg",
                  "spin_up_deg", "step_deg", "step_rate_deg_per_s", "hold_ke_threshold", "min_hold_s", "max_hold_s",
                  "coarse_step_deg", "coarse_quiet_share",
                  "seeds", "criteria", "output"},
                 "a tilt object");
  t.seeds = {baseSeed, baseSeed + 1, baseSeed + 2};
  if (!r.ok()) return;
  std::string ignored;
  r.string("description", ignored, false, false);
  auto& p = t.protocol;
  if (const json* v = r.get("protocol")) {
    if (*v == "continuous") p.kind = TiltProtocolKind::Continuous;
    else if (*v == "step") p.kind = TiltProtocolKind::StepRelax;
    else rep.expected(r.pointer("protocol"), "one of \"continuous\", \"step\"", v);
  }
  degrees(r, "rate_deg_per_s", p.rate, Range::gt(0));
  const bool maxOk = degrees(r, "max_angle_deg", p.maxAngle, Range::between(0, false, 89, true)) || !r.has("max_angle_deg");
  if (const json* v = r.get("stop_after_failure_deg"); v != nullptr && v->is_null()) p.stopAfterFailure = -1.0;
  else degrees(r, "stop_after_failure_deg", p.stopAfterFailure, Range::ge(0));
  const std::string maxText = "max_angle_deg (" + detail::formatNumber(p.maxAngle / kDegToRad) + ")";
  auto smallAngle = [&](std::string_view key, double& out) {
    double v = out;
    if (!degrees(r, key, v, Range::gt(0))) return;
    if (maxOk && v > p.maxAngle) rep.expected(r.pointer(key), "a number > 0 and <= " + maxText, r.get(key));
    else out = v;
  };
  smallAngle("sample_deg", p.sampleAngle);
  degrees(r, "spin_up_deg", p.spinUpAngle, Range::ge(0));
  smallAngle("step_deg", p.stepAngle);
  degrees(r, "step_rate_deg_per_s", p.stepRate, Range::gt(0));
  r.number("hold_ke_threshold", p.holdKeThreshold, Range::gt(0));
  r.number("min_hold_s", p.minHold, Range::ge(0));
  r.number("max_hold_s", p.maxHold, Range::gt(0));
  if (const json* v = r.get("coarse_step_deg"); v != nullptr && !(v->is_number() && v->get<double>() == 0.0)) {
    double c = p.coarseStepAngle;
    if (degrees(r, "coarse_step_deg", c, Range::gt(0))) {
      const double n = c / p.stepAngle;
      if (std::fabs(n - std::round(n)) > 1e-9 * n || std::round(n) < 2.0)
        rep.expected(r.pointer("coarse_step_deg"),
                     "0 (off) or a whole multiple >= 2 of step_deg (" + detail::formatNumber(p.stepAngle / kDegToRad) + ")", v);
      else
        p.coarseStepAngle = std::round(n) * p.stepAngle;
    }
  }
  r.number("coarse_quiet_share", p.coarseQuietShare, Range::between(0, false, 1, true));
  if (p.maxHold < p.minHold)
    rep.expected(r.pointer("max_hold_s"), "a number >= min_hold_s (" + detail::formatNumber(p.minHold) + ")",
                 r.get("max_hold_s"));
  if (const json* v = r.get("seeds")) {
    if (v->is_array()) {
      std::vector<std::uint64_t> seeds;
      bool good = !v->empty();
      for (std::size_t k = 0; k < v->size() && good; ++k)
        good = (*v)[k].is_number_unsigned() || ((*v)[k].is_number_integer() && (*v)[k].get<long long>() >= 0);
      if (good) {
        for (const auto& e : *v) seeds.push_back(e.get<std::uint64_t>());
        // A seed given twice would run again, overwrite its own curves and count as a second,
        // independent repeat (narrowing the spread it reports).
        std::vector<std::uint64_t> sorted = seeds;
        std::sort(sorted.begin(), sorted.end());
        const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
        if (twice != sorted.end())
          rep.expected(r.pointer("seeds"), "seeds given once each (" + std::to_string(*twice) + " is given twice)", v);
        else
          t.seeds = seeds;
      } else {
        rep.expected(r.pointer("seeds"), "a count 1..1000 or a non-empty array of seeds (integers >= 0)", v);
      }
    } else {
      int n = 3;
      if (r.integer("seeds", n, 1, 1000)) {
        t.seeds.clear();
        for (int k = 0; k < n; ++k) t.seeds.push_back(baseSeed + static_cast<std::uint64_t>(k));
      }
    }
  }
  readCriteria(rep, r.get("criteria"), t.criteria);
  ObjectReader o(rep, r.get("output"), "/tilt/output", {"snapshots", "vtk_frames"}, "an output object");
  o.boolean("snapshots", t.output.snapshots);
  o.integer("vtk_frames", t.output.vtkFrames, 0, 100000);
}

}  // namespace

TiltRequest parseTiltCase(const nlohmann::json& doc, const std::string& file, const std::string& baseDir) {
  TiltRequest t;
  core::Diagnostics diag;
  json rest = doc;
  const json* tiltNode = nullptr;
  json tiltCopy;
  if (rest.is_object()) {
    if (auto it = rest.find("tilt"); it != rest.end()) {
      tiltCopy = *it;
      tiltNode = &tiltCopy;
      rest.erase(it);
    }
  }
  try {
    t.base = parseCase(rest, file, baseDir);
  } catch (const core::InputError& e) {
    diag.append(e.diagnostics());
    if (!rest.is_object()) throw;  // "expected a case object": nothing more to say
  }
  t.base.document = doc;
  readTilt(Reporter{file, &diag}, tiltNode, t, t.base.packing.seed);
  if (diag.hasErrors()) throw core::InputError(std::move(diag));
  return t;
}

TiltRequest loadTiltCase(const std::string& path, const std::vector<std::string>& sets) {
  json doc = loadJsonDocument(path);
  applySets(doc, sets, path);
  const std::string baseDir = std::filesystem::path(path).parent_path().string();
  return parseTiltCase(doc, path, baseDir);
}

void applyTiltOverrides(TiltRequest& req, const TiltOverrides& o) {
  if (o.protocol) req.protocol.kind = *o.protocol;
  else if (o.rate) req.protocol.kind = TiltProtocolKind::Continuous;
  if (o.rate) req.protocol.rate = *o.rate;
  if (o.seeds) {
    const std::uint64_t base = req.base.packing.seed;
    req.seeds.clear();
    for (int k = 0; k < *o.seeds; ++k) req.seeds.push_back(base + static_cast<std::uint64_t>(k));
  }
  if (o.threads) {
    req.base.world.solver.threads = *o.threads;
    if (req.base.document.is_object()) req.base.document["solver"]["threads"] = *o.threads;
  }
}

}  // namespace bulkshift::assess
