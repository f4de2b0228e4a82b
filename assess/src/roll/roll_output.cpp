// Roll outputs: result.json, roll.csv, half_cycles.csv (granular), roll_history.svg, energy.svg
// (docs/roll.md, "Outputs").
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "bulkshift/assess/roll.hpp"
#include "bulkshift/core/checkpoint.hpp"
#include "bulkshift/rules/svg_plot.hpp"

namespace bulkshift::assess {

namespace fs = std::filesystem;
namespace svg = bulkshift::rules::svg;
using core::kRadToDeg;

namespace {
nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
nlohmann::json deg(double x) { return num(x * kRadToDeg); }
std::string cargoName(CargoMode m) { return m == CargoMode::Granular ? "granular" : "frozen"; }
}  // namespace

nlohmann::json RollResult::toJson() const {
  using nlohmann::json;
  const RollRequest& q = request;
  const RollSeries& s = series;
  const RollResponse& rr = response;
  json j;
  j["schema"] = "bulkshift.roll-result/1";
  j["case"] = q.caseFile;
  j["cargo"] = cargoName(q.cargo);
  j["frozen_model"] = q.cargo == CargoMode::Frozen ? json(q.frozenModel == FrozenModel::Block ? "block" : "packing") : json(nullptr);
  j["axis"] = q.axis == RollAxis::FixedAxis ? "fixed" : "free_floating";
  const PrescribedRoll& pr = q.run.prescribed;
  const bool driven = pr.active();
  j["motion"] = driven ? "prescribed" : "coupled";
  j["omega_rad_per_s"] = q.wave.omega;
  j["amplitude_m"] = driven ? json(nullptr) : json(q.wave.amplitude);  // the wave's; a prescribed roll uses none
  if (driven)
    j["prescribed_roll"] = {
        {"law", "phi = Phi(t) sin(w t); Phi rises from 0 to amplitude_deg over ramp_s (3u^2 - 2u^3), then by "
                "growth_deg_per_period each period"},
        {"amplitude_deg", deg(pr.amplitude)},
        {"ramp_s", q.prescribedRampTime()},
        {"growth_deg_per_period", deg(pr.growthPerPeriod)}};
  else
    j["prescribed_roll"] = nullptr;
  j["duration_s"] = s.samples.empty() ? 0.0 : s.samples.back().t;
  // The headline figures.
  j["max_abs_roll_deg"] = deg(s.maxAbsRoll);
  j["mean_roll_amplitude_deg"] = deg(rr.meanAmplitude);
  j["roll_bias_deg"] = deg(rr.bias);
  j["window_peak_deg"] = deg(rr.windowPeak);
  j["capsized"] = driven ? json(nullptr) : json(s.capsized);  // a driven hold cannot capsize: not asked
  j["capsize_time_s"] = s.capsized ? json(s.capsizeTime) : json(nullptr);
  j["capsize_angle_deg"] = s.capsized ? deg(s.capsizeAngle) : json(nullptr);
  json f = json::array(), fa = json::array();
  for (const auto& p : rr.peaks) {
    f.push_back(p.omega);
    fa.push_back(p.amplitude * kRadToDeg);
  }
  j["dominant_frequencies_rad_per_s"] = f;
  j["dominant_frequency_amplitudes_deg"] = fa;
  j["cargo_com_shift_m"] = {rr.comShift.x(), rr.comShift.y()};
  j["cargo_com_shift_window_s"] = {rr.comShiftFrom, rr.windowEnd};
  j["cargo_com_swing_m"] = {rr.comSwing.x(), rr.comSwing.y()};
  j["shift_heel_deg"] = residual.found ? deg(residual.heel) : json(nullptr);
  j["moving_fraction"] = rr.movingFraction;
  if (flow) {
    auto opt = [&](const std::optional<double>& v) { return v ? deg(*v) : json(nullptr); };
    j["cargo_flow"] = {
        {"criterion", "a half-cycle of roll (from one upright instant to the next) flows when the cargo CoM moves across "
                      "the hold by at least flow_shift_diameters x d_mean over it (the bed's elastic give is unloaded at "
                      "both ends)"},
        {"flow_shift_diameters", q.flowShiftDiameters},
        {"threshold_m", flow->threshold},
        {"half_cycles", flow->halfCycles},
        {"flowing_half_cycles", flow->flowing},
        {"onset_roll_deg", opt(flow->onsetRoll)},
        {"held_to_roll_deg", opt(flow->heldToRoll)},
        {"largest_half_cycle_shift_m", flow->largestShift},
        {"largest_shift_peak_deg", deg(flow->largestShiftPeak)}};
  } else {
    j["cargo_flow"] = nullptr;
  }
  j["energy_residual_fraction"] = s.energyResidualFraction;
  j["steady_state"] = {{"rule", "the last " + std::to_string(q.steady.periods) + " wave periods, at most " +
                                    std::to_string(q.steady.maxFraction) + " of the run"},
                       {"window_s", {rr.windowStart, rr.windowEnd}},
                       {"cycles", rr.cycles},
                       {"valid", rr.valid}};
  // Energy ledger at the end (J, vessel scale).
  if (!s.samples.empty()) {
    const auto& e = s.samples.back();
    j["energy_j"] = {{"input", s.energyInput},         {"wave_work", e.waveWork},
                     {"hull_energy_change", e.hullEnergy}, {"cargo_energy_change", e.cargoEnergy},
                     {"damping_dissipation", e.dampingDissipation}, {"contact_dissipation", e.contactDissipation},
                     {"residual", e.residual},          {"max_abs_residual", s.maxAbsResidual}};
  }
  // Margins.
  j["limit_angle_deg"] = limitAngle > 0 ? deg(limitAngle) : json(nullptr);
  j["limit"] = limitName;
  json m1;
  m1["found"] = residual.found;
  m1["heel_deg"] = deg(residual.heel);
  m1["area_to_deg"] = deg(residual.areaTo);
  m1["residual_area_m_rad"] = residual.residualArea;
  m1["required_area_m_rad"] = residual.requiredArea;
  m1["heel_limit_deg"] = deg(residual.heelLimit);
  m1["margin"] = residual.margin;
  m1["length_scale"] = q.lengthScale;
  j["m1_residual_stability"] = m1;
  j["m2_energy_margin"] = {{"min", num(s.minEnergyMargin)},
                           {"first_negative_s", s.energyMarginNegativeTime >= 0 ? json(s.energyMarginNegativeTime) : json(nullptr)}};
  if (critical) {
    json c;
    c["omega_rad_per_s"] = critical->omega;
    c["found"] = critical->found;
    c["critical_amplitude_m"] = critical->found ? json(critical->amplitude) : json(nullptr);
    c["safe_below_m"] = critical->lowerBound;
    c["runs"] = critical->runs;
    c["duration_s"] = q.critical.duration;
    json sc = json::array();
    for (const auto& [a, cap] : critical->scan) sc.push_back({{"amplitude_m", a}, {"capsized", cap}});
    c["runs_in_order"] = sc;
    j["m3_critical_amplitude"] = c;
  } else {
    j["m3_critical_amplitude"] = nullptr;
  }
  // The condition as run.
  j["vessel"] = {{"name", q.vessel.name},
                 {"file", q.vessel.source},
                 {"displacement_kg", displacement},
                 {"draft_m", draft},
                 {"kg_m", kgTotal},
                 {"gm_m", gm},
                 {"hull_inertia_about_o_kg_m2", hullInertia},
                 {"added_inertia_kg_m2", addedInertia},
                 {"b1_n_m_s_per_rad", b1},
                 {"b2_n_m_s2_per_rad2", b2},
                 {"wave_slope_coefficient", r},
                 {"natural_frequency_rad_per_s", naturalFrequency},
                 {"total_inertia_kg_m2", s.totalInertia}};
  j["cargo_body"] = {{"mass_kg", s.cargo.mass},
                     {"com_from_o_m", {s.cargo.com.x(), s.cargo.com.y()}},
                     {"inertia_about_o_kg_m2", s.cargo.inertia},
                     {"hold", q.vessel.holds.at(q.hold).name},
                     {"particles", particles},
                     {"slice_scale", sliceScale}};
  j["time_step_s"] = s.timeStep;
  j["max_overlap_ratio"] = s.granular ? json(s.maxOverlapRatio) : json(nullptr);
  j["max_overlap_time_s"] = s.granular ? json(s.maxOverlapTime) : json(nullptr);
  const bool approached = s.granular && s.maxApproachSpeed > 0.0;
  j["max_approach_speed_m_s"] = s.granular ? json(s.maxApproachSpeed) : json(nullptr);
  j["max_approach_time_s"] = approached ? json(s.maxApproachTime) : json(nullptr);
  j["fastest_contact_steps"] = approached ? json(s.fastestContactSteps) : json(nullptr);
  j["steps"] = s.steps;
  if (trial) {
    const TrialStep& t = *trial;
    j["trial_step"] = {{"impact_speed_m_s", t.impactSpeed},
                       {"time_step_s", t.timeStep},
                       {"min_contact_steps", t.contactSteps},
                       {"kept", t.kept},
                       {"steps", t.steps},
                       {"stopped_at_s", t.kept ? json(nullptr) : json(t.stoppedAt)},
                       {"approach_speed_m_s", t.kept ? json(nullptr) : json(t.approachSpeed)},
                       {"approach_contact_steps", t.kept ? json(nullptr) : json(t.approachSteps)}};
  } else {
    j["trial_step"] = nullptr;
  }
  j["wall_seconds"] = wallSeconds;
  j["warnings"] = warnings;
  j["case_document"] = q.document;
  j["input_files_digest"] = q.inputFiles;  // of the vessel and material files it names
  return j;
}

void writeRollOutputs(const RollResult& r, const std::string& dir) {
  const fs::path d(dir);
  fs::create_directories(d);
  const RollSeries& s = r.series;
  {
    std::ostringstream o;
    o << "t_s,phi_deg,rate_deg_per_s,wave_moment_n_m,damping_moment_n_m,restoring_moment_n_m,cargo_moment_n_m,"
         "cargo_weight_moment_n_m,cargo_impact_moment_n_m,cargo_com_x_m,cargo_com_y_m,moving_fraction,"
         "hull_energy_j,cargo_energy_j,wave_work_j,damping_dissipation_j,contact_dissipation_j,residual_j,energy_margin\n";
    const double every = r.request.csvInterval;
    double next = 0.0;
    char b[512];
    for (std::size_t k = 0; k < s.samples.size(); ++k) {
      const auto& q = s.samples[k];
      if (q.t + 1e-12 < next && k + 1 != s.samples.size()) continue;
      next = q.t + every;
      std::snprintf(b, sizeof b, "%.6f,%.6f,%.6f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.4f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                    q.t, q.phi * kRadToDeg, q.rate * kRadToDeg, q.waveMoment, q.dampingMoment, q.restoringMoment,
                    q.cargoMoment, q.cargoWeightMoment, q.cargoImpactMoment, q.cargoCom.x(), q.cargoCom.y(),
                    q.movingFraction, q.hullEnergy, q.cargoEnergy, q.waveWork, q.dampingDissipation,
                    q.contactDissipation, q.residual, q.energyMargin);
      o << b;
    }
    core::writeFileAtomic((d / "roll.csv").string(), o.str());
  }
  if (r.flow) {
    std::ostringstream o;
    o << "start_s,end_s,peak_deg,com_shift_x_m,net_com_shift_x_m,max_moving_fraction,flows\n";
    double net = 0.0;
    char b[256];
    for (const auto& h : r.halfCycles) {
      net += h.shift;
      std::snprintf(b, sizeof b, "%.6f,%.6f,%.6f,%.6g,%.6g,%.4f,%d\n", h.start, h.end, h.peak * kRadToDeg, h.shift, net,
                    h.movingFraction, flows(h, r.flow->threshold) ? 1 : 0);
      o << b;
    }
    core::writeFileAtomic((d / "half_cycles.csv").string(), o.str());
  }
  {
    svg::LinePlot p;
    char t[256];
    if (r.request.run.prescribed.active())
      std::snprintf(t, sizeof t, "Prescribed roll, %s cargo, w = %.3g rad/s, amplitude %.3g deg%s",
                    cargoName(r.request.cargo).c_str(), r.request.wave.omega, r.request.run.prescribed.amplitude * kRadToDeg,
                    r.request.run.prescribed.growthPerPeriod > 0 ? " (growing)" : "");
    else
      std::snprintf(t, sizeof t, "Roll, %s cargo, w = %.3g rad/s, A = %.3g m%s", cargoName(r.request.cargo).c_str(),
                    r.request.wave.omega, r.request.wave.amplitude, s.capsized ? " (capsized)" : "");
    p.title = t;
    p.xLabel = "time (s)";
    p.yLabel = "roll angle (deg)";
    svg::Series phi;
    phi.label = "phi";
    for (const auto& q : s.samples) {
      phi.x.push_back(q.t);
      phi.y.push_back(q.phi * kRadToDeg);
    }
    p.series.push_back(phi);
    if (r.limitAngle > 0) {
      for (double sign : {1.0, -1.0}) {
        svg::Series l;
        l.label = sign > 0 ? "limit (" + r.limitName + ")" : "";
        l.color = "#d62728";
        l.dashed = true;
        l.x = {0.0, s.samples.empty() ? 0.0 : s.samples.back().t};
        l.y = {sign * r.limitAngle * kRadToDeg, sign * r.limitAngle * kRadToDeg};
        p.series.push_back(l);
      }
    }
    p.markers.push_back({r.response.windowStart, "steady-state window", "#555555"});
    core::writeFileAtomic((d / "roll_history.svg").string(), p.render());
  }
  {
    svg::LinePlot p;
    p.title = "Energy ledger (J, relative to the start)";
    p.xLabel = "time (s)";
    p.yLabel = "energy (J)";
    svg::Series a, b2, c, dd, e, f;
    a.label = "wave work";
    b2.label = "hull energy";
    b2.color = "#ff7f0e";
    c.label = "cargo energy";
    c.color = "#2ca02c";
    dd.label = "damping dissipation";
    dd.color = "#9467bd";
    e.label = "contact dissipation";
    e.color = "#8c564b";
    f.label = "residual";
    f.color = "#d62728";
    for (const auto& q : s.samples) {
      for (auto* ser : {&a, &b2, &c, &dd, &e, &f}) ser->x.push_back(q.t);
      a.y.push_back(q.waveWork);
      b2.y.push_back(q.hullEnergy);
      c.y.push_back(q.cargoEnergy);
      dd.y.push_back(q.dampingDissipation);
      e.y.push_back(q.contactDissipation);
      f.y.push_back(q.residual);
    }
    p.series = {a, b2, c, dd, e, f};
    core::writeFileAtomic((d / "energy.svg").string(), p.render());
  }
  core::writeFileAtomic((d / "result.json").string(),
                        r.toJson().dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace bulkshift::assess
