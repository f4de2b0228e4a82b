// The report of simulation results without rule evaluation (results_report.hpp).
#include "bulkshift/assess/results_report.hpp"

#include <cmath>
#include <cstdio>

#include "bulkshift/assess/tilt_session.hpp"
#include "bulkshift/core/vec.hpp"
#include "bulkshift/rules/hash.hpp"
#include "bulkshift/rules/svg_plot.hpp"
#include "num_text.hpp"

namespace bulkshift::assess {

namespace {

std::string fmt(double x, const char* f = "%.2f") { return detail::printNum(x, f, "-"); }

std::string numText(const nlohmann::json& v, const char* f = "%.3g") {
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number()) return fmt(v.get<double>(), f);
  if (v.is_string()) return v.get<std::string>();
  return "-";
}

const nlohmann::json& field(const nlohmann::json& j, const char* key) {
  static const nlohmann::json null;
  if (!j.is_object()) return null;
  auto it = j.find(key);
  return it == j.end() ? null : *it;
}

}  // namespace

std::string rollHistorySvg(const nlohmann::json& rollFrozen, const nlohmann::json& rollGranular) {
  rules::svg::LinePlot plot;
  plot.title = "Roll angle history";
  plot.xLabel = "time (s)";
  plot.yLabel = "roll angle (deg)";
  auto add = [&](const nlohmann::json& r, const char* label, const char* color) {
    const auto& h = field(r, "history");
    if (!h.is_object() || !h.contains("t_s") || !h.contains("phi_deg")) return;
    rules::svg::Series s;
    s.label = label;
    s.color = color;
    for (std::size_t k = 0; k < h["t_s"].size() && k < h["phi_deg"].size(); ++k) {
      s.x.push_back(h["t_s"][k].is_number() ? h["t_s"][k].get<double>() : NAN);
      s.y.push_back(h["phi_deg"][k].is_number() ? h["phi_deg"][k].get<double>() : NAN);
    }
    plot.series.push_back(std::move(s));
  };
  add(rollFrozen, "frozen cargo", "#1f77b4");
  add(rollGranular, "granular cargo (DEM)", "#d62728");
  return plot.series.empty() ? std::string() : plot.render();
}

rules::Report resultsReport(const ResultsReportInput& in) {
  using core::kRadToDeg;
  rules::Report rep;
  rep.header.title = in.title;
  rep.header.date = in.date;
  rep.header.toolVersion = in.toolVersion;
  rep.header.inputFile = in.inputFile;
  rep.header.inputHash = in.document.is_null() ? std::string() : rules::hex64(rules::fnv1a64(in.document.dump()));
  if (in.document.is_object()) {
    if (auto v = in.document.find("description"); v != in.document.end() && v->is_string()) rep.header.condition = v->get<std::string>();
    if (auto v = in.document.find("vessel"); v != in.document.end() && v->is_string()) rep.header.ship = v->get<std::string>();
    if (auto v = in.document.find("name"); v != in.document.end() && v->is_string()) rep.header.ship = v->get<std::string>();
  }
  if (!in.tilt.is_null()) {
    const TiltResult t = tiltResultFromJson(in.tilt);
    rules::ReportSection sec;
    sec.title = "Virtual tilting-box test (IMSBC App. 2, 2.1)";
    sec.paragraphs.push_back(std::string(t.complete ? "Complete run" : "Incomplete run (cancelled)") + ", " +
                             std::to_string(t.seeds.size()) + " seed(s), protocol " +
                             (t.protocol.kind == TiltProtocolKind::Continuous ? "continuous at " + fmt(t.protocol.rate * kRadToDeg, "%g") + " deg/s"
                                                                              : "step-and-relax, " + fmt(t.protocol.stepAngle * kRadToDeg, "%g") + " deg steps") +
                             ".");
    rules::ReportTable tab;
    tab.title = "Critical angles (deg)";
    tab.columns = {"seed", "particles", "heap formation", "angle of repose", "surface after failure"};
    auto a = [&](const AngleEstimate& e) { return e.found ? fmt(e.angle * kRadToDeg) : std::string("not found"); };
    for (const auto& s : t.seeds) {
      rep.header.seeds.push_back(s.seed);
      tab.rows.push_back({std::to_string(s.seed), std::to_string(s.particles), a(s.angles.heapFormation), a(s.angles.repose),
                          a(s.angles.surfaceAfterFailure)});
    }
    auto stat = [&](const AngleStats& st) {
      if (!st.count) return std::string("-");
      std::string v = fmt(st.mean * kRadToDeg) + (std::isfinite(st.ci95Half) ? " +/- " + fmt(st.ci95Half * kRadToDeg) : std::string());
      if (!st.everySeed()) v += " (" + std::to_string(st.count) + " of " + std::to_string(st.perSeed.size()) + " seeds)";
      return v;
    };
    tab.rows.push_back({"mean (95 %)", "", stat(t.heapFormation), stat(t.repose), stat(t.surfaceAfterFailure)});
    sec.tables.push_back(std::move(tab));
    if (t.repose.everySeed())
      sec.paragraphs.push_back("IMSBC angle of repose (mean, to half a degree): " +
                               fmt(std::round(2.0 * t.repose.mean * kRadToDeg) / 2.0, "%.1f") + " deg. Criterion: " +
                               t.repose.criterion);
    else if (!t.repose.perSeed.empty())
      sec.paragraphs.push_back("IMSBC angle of repose: not given; " +
                               reposeNotGivenText(t.repose.perSeed.size() - static_cast<std::size_t>(t.repose.count),
                                                  t.repose.perSeed.size(), t.protocol.maxAngle) +
                               "; lower bound " + fmt(t.repose.lowerBound(t.protocol.maxAngle) * kRadToDeg, "%.1f") +
                               " deg. Criterion: " + t.repose.criterion);
    sec.figures.push_back({"Centre-of-mass displacement against tilt",
                           "Downhill along the base (solid) and normal to it (dashed), per seed.", tiltComPlot(t).render()});
    rep.sections.push_back(std::move(sec));
  }
  if (!in.rollFrozen.is_null() || !in.rollGranular.is_null()) {
    rules::ReportSection sec;
    sec.title = "Coupled roll in regular beam seas";
    rules::ReportTable tab;
    tab.title = "Response";
    tab.columns = {"quantity"};
    std::vector<const nlohmann::json*> rs;
    if (!in.rollFrozen.is_null()) {
      tab.columns.push_back("frozen cargo");
      rs.push_back(&in.rollFrozen);
    }
    if (!in.rollGranular.is_null()) {
      tab.columns.push_back("granular cargo");
      rs.push_back(&in.rollGranular);
    }
    const std::vector<std::pair<const char*, const char*>> rows{
        {"omega_rad_per_s", "wave frequency (rad/s)"},     {"amplitude_m", "wave amplitude (m)"},
        {"duration_s", "simulated time (s)"},              {"mean_roll_amplitude_deg", "mean roll amplitude (deg)"},
        {"max_abs_roll_deg", "largest roll (deg)"},        {"roll_bias_deg", "mean heel (deg)"},
        {"shift_heel_deg", "heel left by the shift (deg)"}, {"moving_fraction", "cargo fraction moving"},
        {"limit_angle_deg", "limit angle (deg)"},          {"capsized", "capsized"},
        {"capsize_time_s", "capsize time (s)"}};
    for (const auto& [key, label] : rows) {
      std::vector<std::string> row{label};
      for (const auto* r : rs) row.push_back(numText(field(*r, key)));
      tab.rows.push_back(std::move(row));
    }
    sec.tables.push_back(std::move(tab));
    const std::string svg = rollHistorySvg(in.rollFrozen, in.rollGranular);
    if (!svg.empty()) sec.figures.push_back({"Roll angle history", "Both cargo models overlaid.", svg});
    rep.sections.push_back(std::move(sec));
  }
  if (rep.sections.empty()) {
    rules::ReportSection sec;
    sec.title = "No results yet";
    sec.paragraphs.push_back("Run the tilting-box test or a roll case; their results appear here.");
    rep.sections.push_back(std::move(sec));
  }
  if (in.catalogue)
    for (const auto& rs : in.catalogue->rulesets()) {
      rep.rulesets.push_back({rs.id, rs.code, rs.edition, rs.amendment, rs.hash, rs.files});
      rep.notChecked.push_back({rs.id, "", rs.title, "not evaluated",
                                "rule evaluation needs the assessment service (bulkshift assess), not available yet"});
    }
  rep.overall = rules::OverallVerdict::Incomplete;
  rep.risk = rules::RiskLevel::Unknown;
  rep.riskReasons.push_back("no rule was evaluated: this report lists simulation results only");
  return rep;
}

}  // namespace bulkshift::assess
