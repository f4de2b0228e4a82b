// The tilting test's outputs: result.json, CSV curves and profiles per seed, the SVG plot
// of the CoM displacement against the tilt angle and the SVG snapshots at the critical
// angles coloured by kinetic energy (tilt.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/core/checkpoint.hpp"
#include "bulkshift/core/vec.hpp"
#include "bulkshift/rules/svg_plot.hpp"
#include "bulkshift/assess/tilt_session.hpp"
#include "tilt_internal.hpp"
#include "../num_text.hpp"

namespace bulkshift::assess {

namespace fs = std::filesystem;
using core::kRadToDeg;
namespace svg = rules::svg;

namespace {

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
/// Degrees, rounded to 1e-9 deg (so that 30 deg does not print as 29.999999999999996).
nlohmann::json deg(double x) { return num(std::round(x * kRadToDeg * 1e9) / 1e9); }

nlohmann::json estimateJson(const AngleEstimate& e, const std::vector<TiltSample>& cv) {
  nlohmann::json j{{"found", e.found}, {"angle_deg", e.found ? deg(e.angle) : nlohmann::json(nullptr)}};
  if (e.found) {
    j["sample"] = e.index;
    if (e.index < cv.size()) j["tilt_deg"] = deg(cv[e.index].angle);
  }
  j["criterion"] = e.criterion;
  return j;
}

std::string fmt(double x, const char* f = "%.6g") { return detail::printNum(x, f, ""); }


std::string snapshotSvg(const TiltResult& r, const TiltSeedResult& s, const TiltSnapshot& snap, const std::string& title) {
  // Box frame -> world (tilted by the snapshot's angle about the pivot) -> SVG.
  const double c = std::cos(snap.angle), sn = std::sin(snap.angle);
  auto world = [&](double x, double y) { return std::pair<double, double>{c * x - sn * y, sn * x + c * y}; };
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  auto grow = [&](double x, double y) {
    const auto [wx, wy] = world(x, y);
    xlo = std::min(xlo, wx);
    xhi = std::max(xhi, wx);
    ylo = std::min(ylo, wy);
    yhi = std::max(yhi, wy);
  };
  for (const auto& w : r.wallSegments) {
    grow(w[0], w[1]);
    grow(w[2], w[3]);
  }
  for (std::size_t k = 0; k < snap.x.size(); ++k) grow(snap.x[k], snap.y[k]);
  const double span = std::max(xhi - xlo, yhi - ylo);
  xlo -= 0.03 * span;
  xhi += 0.03 * span;
  ylo -= 0.03 * span;
  yhi += 0.03 * span;
  const double W = 900.0, scale = W / (xhi - xlo), H = (yhi - ylo) * scale + 60;
  auto X = [&](double x) { return (x - xlo) * scale; };
  auto Y = [&](double y) { return 40 + (yhi - y) * scale; };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(W, "%.0f") << "\" height=\"" << fmt(H + 30, "%.0f")
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"10\" y=\"20\" font-size=\"14\">" << svg::escape(title) << "</text>\n";
  // Colour: the particle's largest kinetic energy in the window, relative to m g d_mean, on
  // a log scale from 0.1 (red) to 10 (blue) times the "in motion" threshold.
  const double thr = 0.5 * r.criteria.motionSpeed * r.criteria.motionSpeed;
  const double lo = std::log10(0.1 * thr), hi = std::log10(10.0 * thr);
  for (std::size_t k = 0; k < snap.x.size(); ++k) {
    const auto [wx, wy] = world(snap.x[k], snap.y[k]);
    const double e = std::max(static_cast<double>(snap.ke[k]), 1e-300);
    const double t = (std::log10(e) - lo) / (hi - lo);
    o << "<circle cx=\"" << fmt(X(wx), "%.2f") << "\" cy=\"" << fmt(Y(wy), "%.2f") << "\" r=\""
      << fmt(std::max(0.3, snap.r[k] * scale), "%.2f") << "\" fill=\"" << svg::redToBlue(t) << "\"/>\n";
  }
  for (const auto& w : r.wallSegments) {
    const auto [ax, ay] = world(w[0], w[1]);
    const auto [bx, by] = world(w[2], w[3]);
    o << "<line x1=\"" << fmt(X(ax), "%.2f") << "\" y1=\"" << fmt(Y(ay), "%.2f") << "\" x2=\"" << fmt(X(bx), "%.2f")
      << "\" y2=\"" << fmt(Y(by), "%.2f") << "\" stroke=\"black\" stroke-width=\"2\"/>\n";
  }
  o << "<text x=\"10\" y=\"" << fmt(H + 20, "%.0f") << "\">red: at rest; blue: moving (largest kinetic energy in the "
    << fmt(s.curve.size() > 1 ? (s.curve[1].angle - s.curve[0].angle) * kRadToDeg : 0.0, "%.3g")
    << "-degree window, log scale, 0.1 to 10 x the motion threshold 0.5 (" << fmt(r.criteria.motionSpeed)
    << ")^2 m g d_mean)</text>\n</svg>\n";
  return o.str();
}

}  // namespace

nlohmann::json TiltResult::toJson() const {
  nlohmann::json j;
  j["schema"] = "bulkshift.tilt-result/1";
  j["complete"] = complete;
  j["case"] = caseFile;
  j["heap_formation_angle_deg"] = heapFormation.toJson();
  j["repose_angle_deg"] = repose.toJson();
  j["surface_angle_after_failure_deg"] = surfaceAfterFailure.toJson();
  const auto& p = protocol;
  j["tilt_rate_deg_per_s"] = p.kind == TiltProtocolKind::Continuous ? p.rate * kRadToDeg : 0.0;
  nlohmann::json pj{{"kind", protocolName(p.kind)},
                    {"max_angle_deg", deg(p.maxAngle)},
                    {"stop_after_failure_deg", p.stopAfterFailure >= 0 ? deg(p.stopAfterFailure) : nlohmann::json(nullptr)}};
  if (p.kind == TiltProtocolKind::Continuous) {
    pj["rate_deg_per_s"] = deg(p.rate);
    pj["sample_deg"] = deg(p.sampleAngle);
    pj["spin_up_deg"] = deg(p.spinUpAngle);
    pj["drive"] = "walls turning about the pivot in the inertial frame";
  } else {
    pj["step_deg"] = deg(p.stepAngle);
    pj["step_rate_deg_per_s"] = deg(p.stepRate);
    pj["hold_ke_threshold"] = p.holdKeThreshold;
    pj["min_hold_s"] = p.minHold;
    pj["max_hold_s"] = p.maxHold;
    pj["coarse_step_deg"] = deg(p.coarseStepAngle);
    pj["coarse_quiet_share"] = p.coarseQuietShare;
    pj["drive"] = "gravity turned in the box frame (quasi-static; tilt_rate_deg_per_s = 0 stands for this limit)";
  }
  j["protocol"] = pj;
  const auto& c = criteria;
  j["criteria"] = {{"move_displacement_d", c.moveDisplacement},
                   {"motion_speed_sqrt_gd", c.motionSpeed},
                   {"moved_speed_sqrt_gd", c.movedSpeed},
                   {"heap_layers", c.heapLayers},
                   {"sustain_deg", deg(c.sustain)},
                   {"sustain_share", c.sustainShare},
                   {"heap_com_shift_d", c.heapComShift},
                   {"bulk_fraction", c.bulkFraction},
                   {"bulk_com_shift_l", c.bulkComShift},
                   {"after_failure_deg", deg(c.afterFailure)},
                   {"heap_formation", heapCriterionText(c)},
                   {"repose", reposeCriterionText(c)},
                   {"surface_after_failure", surfaceCriterionText(c)}};
  j["material"] = materialToJson(material);
  j["wall_material"] = materialToJson(wallMaterial);
  if (caseDocument.is_object() && caseDocument.contains("container")) j["container"] = caseDocument["container"];
  j["time_step_s"] = timeStep;
  j["contact_time_s"] = contactTime;
  j["impact_speed_m_s"] = impactSpeed;
  // IMSBC reporting: the mean of the tests to half a degree; the shipboard conversion.
  nlohmann::json im;
  const bool all = repose.everySeed();
  im["angle_of_repose_deg"] = all ? repose.toJson()["mean_to_half_degree"] : nlohmann::json(nullptr);
  im["note"] = "IMSBC App. 2 2.1: the angle of repose is the box-top angle to the horizontal when the material just "
               "begins to slide in bulk; the code reports the mean of three tests to half a degree (the mean of "
               "three is tagged [R], unverified, in rules.md 1.7)";
  im["shipboard_equivalent_deg"] = all ? nlohmann::json(repose.mean * kRadToDeg - 3.0) : nlohmann::json(nullptr);
  if (!all && !repose.perSeed.empty()) {
    const std::size_t missing = repose.perSeed.size() - static_cast<std::size_t>(repose.count);
    im["lower_bound_deg"] = repose.lowerBound(p.maxAngle) * kRadToDeg;
    im["not_given"] = reposeNotGivenText(missing, repose.perSeed.size(), p.maxAngle);
  }
  im["shipboard_conversion"] = "alpha_t = alpha_s + 3 deg (IMSBC App. 2 2.2). UNVERIFIED: the +3 deg is tagged [R] in "
                               "rules.md 1.8 (not confirmed against the official text); do not use it as a rule";
  j["imsbc"] = im;
  nlohmann::json seedsJ = nlohmann::json::array(), curves = nlohmann::json::array();
  for (const auto& s : seeds) {
    seedsJ.push_back({{"seed", s.seed},
                      {"particles", s.particles},
                      {"mass_kg_per_slice", s.mass},
                      {"packing_fraction", s.packingFraction},
                      {"bed_height_m", s.scales.bedHeight},
                      {"bed_length_m", s.scales.bedLength},
                      {"d_mean_m", s.scales.dMean},
                      {"steps", s.steps},
                      {"wall_seconds", s.wallSeconds},
                      {"stopped_early", s.stoppedEarly},
                      {"coarse_steps", s.coarseSteps},
                      {"coarse_rejected_at_deg", s.coarseRejectedAt >= 0 ? deg(s.coarseRejectedAt) : nlohmann::json(nullptr)},
                      {"max_overlap_ratio", s.maxOverlapRatio},
                      {"max_overlap_angle_deg", deg(s.maxOverlapAngle)},
                      {"max_approach_speed_m_s", s.maxApproachSpeed},
                      {"max_approach_angle_deg", s.maxApproachSpeed > 0.0 ? nlohmann::json(deg(s.maxApproachAngle)) : nlohmann::json(nullptr)},
                      {"fastest_contact_steps", s.maxApproachSpeed > 0.0 ? nlohmann::json(s.fastestContactSteps) : nlohmann::json(nullptr)},
                      {"final_angle_deg", s.curve.empty() ? nlohmann::json(nullptr) : deg(s.curve.back().angle)},
                      {"heap_formation", estimateJson(s.angles.heapFormation, s.curve)},
                      {"repose", estimateJson(s.angles.repose, s.curve)},
                      {"surface_after_failure", estimateJson(s.angles.surfaceAfterFailure, s.curve)}});
    nlohmann::json cj;
    cj["seed"] = s.seed;
    auto col = [&](const char* name, auto f) {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& t : s.curve) a.push_back(f(t));
      cj[name] = a;
    };
    col("angle_deg", [](const TiltSample& t) { return deg(t.angle); });
    col("time_s", [](const TiltSample& t) { return num(t.time); });
    col("com_along_m", [](const TiltSample& t) { return num(t.comAlong); });
    col("com_normal_m", [](const TiltSample& t) { return num(t.comNormal); });
    col("kinetic_energy_j", [](const TiltSample& t) { return num(t.kineticEnergy); });
    col("ke_max_window_rel", [](const TiltSample& t) { return num(t.keMaxWindow); });
    col("moved_fraction", [](const TiltSample& t) { return num(t.movedFraction); });
    col("in_motion_fraction", [](const TiltSample& t) { return num(t.inMotionFraction); });
    col("surface_slope_box_deg", [](const TiltSample& t) { return deg(t.surfaceSlope); });
    col("surface_angle_deg", [](const TiltSample& t) { return deg(t.surfaceAngle); });
    col("spilled_fraction", [](const TiltSample& t) { return num(t.spilledFraction); });
    col("spilled_mass_kg", [](const TiltSample& t) { return num(t.spilledMass); });
    col("particles", [](const TiltSample& t) { return nlohmann::json(t.particles); });
    col("hold_s", [](const TiltSample& t) { return num(t.hold); });
    curves.push_back(cj);
  }
  j["seeds"] = seedsJ;
  j["curves"] = curves;
  j["units"] = {{"com_along_m", "box frame, along the base from the pivot end; negative = downhill (towards the pivot end)"},
                {"com_normal_m", "box frame, normal to the base"},
                {"ke_max_window_rel", "largest mean kinetic energy per particle in the window / (m_mean g d_mean)"},
                {"moved_fraction", "mass fraction of the bed displaced more than move_displacement_d d_mean in the window"},
                {"surface_angle_deg", "fitted free surface to the horizontal"}};
  j["warnings"] = warnings;
  return j;
}

void writeTiltOutputs(const TiltResult& r, const std::string& dir) {
  fs::create_directories(dir);
  const fs::path d(dir);
  for (const auto& s : r.seeds) {
    std::ostringstream o;
    o << "angle_deg,time_s,com_along_m,com_normal_m,kinetic_energy_j,ke_max_window_rel,moved_fraction,"
         "in_motion_fraction,surface_slope_box_deg,surface_angle_deg,spilled_fraction,spilled_mass_kg,particles,hold_s,"
         "settled\n";
    for (const auto& t : s.curve)
      o << fmt(t.angle * kRadToDeg, "%.6f") << ',' << fmt(t.time) << ',' << fmt(t.comAlong) << ',' << fmt(t.comNormal)
        << ',' << fmt(t.kineticEnergy) << ',' << fmt(t.keMaxWindow) << ',' << fmt(t.movedFraction) << ','
        << fmt(t.inMotionFraction) << ',' << fmt(t.surfaceSlope * kRadToDeg) << ',' << fmt(t.surfaceAngle * kRadToDeg)
        << ',' << fmt(t.spilledFraction) << ',' << fmt(t.spilledMass) << ',' << t.particles << ',' << fmt(t.hold) << ','
        << (t.settled ? 1 : 0) << '\n';
    core::writeFileAtomic((d / ("curves_seed" + std::to_string(s.seed) + ".csv")).string(), o.str());
    std::ostringstream p;
    p << "angle_deg";
    for (double x : s.profileX) p << ",h_at_x_" << fmt(x, "%.5f");
    p << '\n';
    for (std::size_t k = 0; k < s.curve.size() && k < s.profiles.size(); ++k) {
      p << fmt(s.curve[k].angle * kRadToDeg, "%.6f");
      for (double h : s.profiles[k]) p << ',' << fmt(h);
      p << '\n';
    }
    core::writeFileAtomic((d / ("profile_seed" + std::to_string(s.seed) + ".csv")).string(), p.str());
    auto snapTitle = [&](const char* what, const TiltSnapshot& sn) {
      char b[160];
      std::snprintf(b, sizeof b, "%s, seed %llu, tilt %.2f deg", what, static_cast<unsigned long long>(s.seed),
                    sn.angle * kRadToDeg);
      return std::string(b);
    };
    if (s.heapSnapshot)
      core::writeFileAtomic((d / ("snapshot_heap_seed" + std::to_string(s.seed) + ".svg")).string(),
                            snapshotSvg(r, s, *s.heapSnapshot, snapTitle("Heap formation", *s.heapSnapshot)));
    if (s.reposeSnapshot)
      core::writeFileAtomic((d / ("snapshot_repose_seed" + std::to_string(s.seed) + ".svg")).string(),
                            snapshotSvg(r, s, *s.reposeSnapshot, snapTitle("Bulk sliding (angle of repose)", *s.reposeSnapshot)));
  }
  // CoM displacement against the tilt angle, all seeds (the seed paper's Fig. 2): the same
  // plot the GUI shows (tilt_session.hpp).
  const svg::LinePlot plot = tiltComPlot(r);
  core::writeFileAtomic((d / "com.svg").string(), plot.render());
  // result.json last: each file is replaced atomically, and a run killed while writing them
  // leaves the previous result.json (absent, or "complete": false after a cancel), never a
  // complete one beside older curves.
  core::writeFileAtomic((d / "result.json").string(),
                        r.toJson().dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace bulkshift::assess
