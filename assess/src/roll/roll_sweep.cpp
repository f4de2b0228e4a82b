// Sweeps of independent roll cases: parallel, resumable, spread over the ranks of a
// SweepGroup, with a table and plots (roll.hpp, sweep.hpp).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/assess/output_dir.hpp"
#include "../resume_io.hpp"
#include "bulkshift/assess/roll.hpp"
#include "bulkshift/assess/stats.hpp"
#include "bulkshift/assess/sweep.hpp"
#include "bulkshift/core/checkpoint.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/rules/svg_plot.hpp"

namespace bulkshift::assess {

namespace fs = std::filesystem;
namespace svg = bulkshift::rules::svg;

namespace {

std::string cargoText(CargoMode c) { return c == CargoMode::Granular ? "granular" : "frozen"; }

/// A grid value as a case's folder names it: 5 significant digits.
std::string nameNum(double x) {
  char b[48];
  std::snprintf(b, sizeof b, "%.5g", x);
  return b;
}

/// The case's folder: "granular_A0.01_w4.4" for the case itself (fill 0), with "_seed<S>" for
/// the other fills of an ensemble.
std::string caseName(CargoMode c, double a, double w, int fill, std::uint64_t seed) {
  const std::string b = cargoText(c) + "_A" + nameNum(a) + "_w" + nameNum(w);
  return fill == 0 ? b : b + "_seed" + std::to_string(seed);
}

std::string num(double x) {
  char b[48];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

/// One thread-safe view of the caller's sink. The overall fraction is the weighted sum of the
/// finished cases and of the running cases' fractions of their roll, over all the weights, so
/// that a sweep of long cases moves while they run and its time left can be told
/// (TimeLeft). A case's weight is its cost: its roll's duration when its cargo is granular,
/// and nothing when it is frozen (a frozen roll takes well under 1e-3 of a granular one's
/// time), unless no case of the sweep is granular (then the frozen ones weigh their duration).
/// A running case's fraction never goes back: a trial step that stops is followed by the run
/// at the case's step, counted from where the trial got to. The stage text changes only when
/// a case finishes (a log gets a line then and every few seconds, not one per report).
class SharedProgress {
 public:
  SharedProgress(ProgressSink& out, std::vector<double> weights)
      : out_(out), weights_(std::move(weights)), running_(weights_.size(), 0.0) {
    for (double w : weights_) total_ += w;
  }
  void warning(std::string_view w) {
    std::lock_guard<std::mutex> l(m_);
    out_.warning(w);
  }
  /// Case i (of this rank's) reports: its roll's fraction counts, its fill does not.
  void caseProgress(std::size_t i, double f, std::string_view stage) {
    std::lock_guard<std::mutex> l(m_);
    if (stage.substr(0, 4) == "roll" && std::isfinite(f)) running_[i] = std::max(running_[i], std::clamp(f, 0.0, 1.0));
    out_.progress(fraction(), stageText());
  }
  void finished(std::size_t i, const std::string& name) {
    std::lock_guard<std::mutex> l(m_);
    running_[i] = 0.0;
    ++done_;
    doneWeight_ += weights_[i];
    last_ = name;
    out_.progress(done_ == weights_.size() ? 1.0 : fraction(), name);
  }
 private:
  /// Never below the last one reported (the sums' rounding may differ by a bit as a case
  /// moves from running to finished).
  double fraction() {
    double f = static_cast<double>(done_) / static_cast<double>(std::max<std::size_t>(1, weights_.size()));
    if (total_ > 0.0) {
      double sum = doneWeight_;
      for (std::size_t k = 0; k < running_.size(); ++k) sum += weights_[k] * running_[k];
      f = sum / total_;
    }
    reported_ = std::clamp(f, reported_, 1.0);
    return reported_;
  }
  std::string stageText() const {
    return "sweep: " + std::to_string(done_) + " of " + std::to_string(weights_.size()) + " cases done" +
           (last_.empty() ? std::string() : " (last: " + last_ + ")");
  }
  ProgressSink& out_;
  std::vector<double> weights_;
  double total_ = 0.0, doneWeight_ = 0.0, reported_ = 0.0;
  std::size_t done_ = 0;
  std::vector<double> running_;
  std::string last_;
  std::mutex m_;
};

/// The sink one running case reports to.
class CaseProgress final : public ProgressSink {
 public:
  CaseProgress(SharedProgress& shared, std::size_t i) : shared_(shared), i_(i) {}
  void progress(double f, std::string_view stage) override { shared_.caseProgress(i_, f, stage); }
  void warning(std::string_view w) override { shared_.warning(w); }
 private:
  SharedProgress& shared_;
  std::size_t i_;
};

std::vector<std::pair<double, double>> readHistory(const fs::path& csv) {
  std::vector<std::pair<double, double>> h;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    double t = 0, p = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf", &t, &p) == 2) h.emplace_back(t, p);
  }
  return h;
}

double field(const nlohmann::json& j, const char* k) {
  return j.contains(k) && j[k].is_number() ? j[k].get<double>() : std::nan("");
}

/// The first element of the array j[k], or NaN.
double first(const nlohmann::json& j, const char* k) {
  return j.contains(k) && j[k].is_array() && !j[k].empty() && j[k][0].is_number() ? j[k][0].get<double>() : std::nan("");
}

const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};

/// A CSV field: the number in `format`, or empty where there is none (NaN: not applicable, as
/// the capsize time of a roll that did not capsize, or a pending case).
std::string csvNum(double x, const char* format) {
  if (!std::isfinite(x)) return "";
  char b[48];
  std::snprintf(b, sizeof b, format, x);
  return b;
}

constexpr const char* kOmegaAxis = "wave frequency (rad/s)";
constexpr const char* kResponseKey = " (solid: mean amplitude, dashed: absolute peak)";

svg::LinePlot plot(std::string title, std::string xLabel, std::string yLabel) {
  svg::LinePlot p;
  p.title = std::move(title);
  p.xLabel = std::move(xLabel);
  p.yLabel = std::move(yLabel);
  return p;
}

/// The rows of one ensemble: [first, second) of consecutive rows with the same cargo,
/// amplitude and frequency (every fill of one case), in table order.
std::vector<std::pair<std::size_t, std::size_t>> ensembleGroups(const std::vector<SweepRow>& rows) {
  std::vector<std::pair<std::size_t, std::size_t>> g;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (!g.empty()) {
      const SweepRow& p = rows[g.back().first];
      if (p.cargo == rows[k].cargo && p.amplitude == rows[k].amplitude && p.omega == rows[k].omega) {
        g.back().second = k + 1;
        continue;
      }
    }
    g.emplace_back(k, k + 1);
  }
  return g;
}

/// The quantities an ensemble summarises, by their name in the table and how each is read
/// from a case's result.json (NaN where a case has none, or is pending).
struct EnsembleQuantity {
  const char* name;
  const char* csvFormat;
  double (*read)(const nlohmann::json&);
};
const EnsembleQuantity kEnsembleQuantities[] = {
    {"max_abs_roll_deg", "%.4f", [](const nlohmann::json& j) { return field(j, "max_abs_roll_deg"); }},
    {"mean_roll_amplitude_deg", "%.4f", [](const nlohmann::json& j) { return field(j, "mean_roll_amplitude_deg"); }},
    {"roll_bias_deg", "%.4f", [](const nlohmann::json& j) { return field(j, "roll_bias_deg"); }},
    {"cargo_com_shift_x_m", "%.6g", [](const nlohmann::json& j) { return first(j, "cargo_com_shift_m"); }},
};

SampleStats groupStats(const std::vector<SweepRow>& rows, std::pair<std::size_t, std::size_t> g, const EnsembleQuantity& q) {
  std::vector<std::optional<double>> v;
  for (std::size_t k = g.first; k < g.second; ++k)
    if (rows[k].done()) v.push_back(q.read(rows[k].result));
  return sampleStats(v);
}

/// Of one ensemble's fills: how many are finished, and how many of those capsized.
std::pair<int, int> finishedAndCapsized(const std::vector<SweepRow>& rows, std::pair<std::size_t, std::size_t> g) {
  int finished = 0, capsized = 0;
  for (std::size_t k = g.first; k < g.second; ++k) {
    finished += rows[k].done();
    capsized += rows[k].done() && rows[k].result.value("capsized", false);
  }
  return {finished, capsized};
}

/// Adds to `p` the mean amplitude (solid) and the absolute peak (dashed) against w of one
/// cargo at one amplitude, in `color`, labelled `label`, with a marker at each case (a pending
/// case is a gap). With fills, the lines are the means over each case's finished fills, and
/// every fill gets a dot of its own (no line).
void addResponse(svg::LinePlot& p, const std::vector<SweepRow>& rows, CargoMode c, double a, const std::string& label,
                 const std::string& color) {
  svg::Series mean, peak, fillsMean, fillsPeak;
  mean.label = label;
  peak.dashed = true;
  mean.points = peak.points = fillsMean.points = fillsPeak.points = true;
  mean.color = peak.color = fillsMean.color = fillsPeak.color = color;
  for (const auto& g : ensembleGroups(rows)) {
    const SweepRow& r = rows[g.first];
    if (r.cargo != c || r.amplitude != a) continue;
    mean.x.push_back(r.omega);
    peak.x.push_back(r.omega);
    mean.y.push_back(groupStats(rows, g, kEnsembleQuantities[1]).mean);
    peak.y.push_back(groupStats(rows, g, kEnsembleQuantities[0]).mean);
    if (g.second - g.first < 2) continue;
    for (std::size_t k = g.first; k < g.second; ++k) {
      // each dot alone: a NaN after it breaks the line
      for (svg::Series* f : {&fillsMean, &fillsPeak}) f->x.insert(f->x.end(), {rows[k].omega, std::nan("")});
      fillsMean.y.insert(fillsMean.y.end(), {field(rows[k].result, "mean_roll_amplitude_deg"), std::nan("")});
      fillsPeak.y.insert(fillsPeak.y.end(), {field(rows[k].result, "max_abs_roll_deg"), std::nan("")});
    }
  }
  p.series.push_back(mean);
  p.series.push_back(peak);
  if (!fillsMean.x.empty()) p.series.insert(p.series.end(), {fillsMean, fillsPeak});
}

/// The JSON number x, or null for NaN.
nlohmann::json jnum(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

}  // namespace

int SweepResult::pending() const {
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), [](const SweepRow& r) { return !r.done(); }));
}

nlohmann::json SweepResult::toJson() const {
  // Results only: how many cases this invocation ran or read back (ran, resumed) is not part
  // of the table, so that a resumed or distributed sweep writes the same bytes as one
  // uninterrupted local run.
  nlohmann::json j;
  j["schema"] = "bulkshift.sweep-result/1";
  j["complete"] = complete();
  j["pending_cases"] = pending();
  j["fills_per_case"] = fills;
  auto& rs = j["cases"] = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json c;
    c["cargo"] = cargoText(r.cargo);
    c["omega_rad_per_s"] = r.omega;
    c["amplitude_m"] = r.amplitude;
    c["fill_seed"] = r.fillSeed ? nlohmann::json(*r.fillSeed) : nlohmann::json(nullptr);
    c["folder"] = "cases/" + r.name;
    c["status"] = r.done() ? "done" : "pending";
    for (const char* k : {"max_abs_roll_deg", "mean_roll_amplitude_deg", "roll_bias_deg", "capsized", "capsize_time_s",
                          "dominant_frequencies_rad_per_s", "cargo_com_shift_m", "energy_residual_fraction",
                          "m3_critical_amplitude", "cargo_flow", "max_overlap_ratio", "max_overlap_time_s",
                          "max_approach_speed_m_s", "fastest_contact_steps", "time_step_s", "trial_step"})
      c[k] = r.done() && r.result.contains(k) ? r.result[k] : nullptr;
    rs.push_back(c);
  }
  if (fills > 1) {
    auto& es = j["ensembles"] = nlohmann::json::array();
    for (const auto& g : ensembleGroups(rows)) {
      const SweepRow& r0 = rows[g.first];
      nlohmann::json e;
      e["cargo"] = cargoText(r0.cargo);
      e["omega_rad_per_s"] = r0.omega;
      e["amplitude_m"] = r0.amplitude;
      e["fills"] = g.second - g.first;
      const auto [finished, capsized] = finishedAndCapsized(rows, g);
      nlohmann::json seeds = nlohmann::json::array(), folders = nlohmann::json::array();
      for (std::size_t k = g.first; k < g.second; ++k) {
        seeds.push_back(rows[k].fillSeed ? nlohmann::json(*rows[k].fillSeed) : nlohmann::json(nullptr));
        folders.push_back("cases/" + rows[k].name);
      }
      e["finished"] = finished;
      e["capsized"] = capsized;
      e["fill_seeds"] = seeds;
      e["folders"] = folders;
      for (const auto& q : kEnsembleQuantities) {
        const SampleStats st = groupStats(rows, g, q);
        nlohmann::json per = nlohmann::json::array();
        for (std::size_t k = g.first; k < g.second; ++k) per.push_back(rows[k].done() ? jnum(q.read(rows[k].result)) : nullptr);
        e[q.name] = {{"mean", jnum(st.mean)},       {"std", jnum(st.stdev)}, {"ci95_half_width", jnum(st.ci95Half)},
                     {"min", jnum(st.min)},         {"max", jnum(st.max)},   {"count", st.count},
                     {"per_fill", per}};
      }
      es.push_back(e);
    }
  }
  return j;
}

namespace {

/// "mean +/- half-width" of an ensemble quantity (sweep.json), times `scale`; "-" without a mean.
std::string meanCell(const nlohmann::json& q, double scale) {
  if (!q.is_object() || !q.contains("mean") || !q["mean"].is_number()) return "-";
  char b[64];
  if (q.contains("ci95_half_width") && q["ci95_half_width"].is_number())
    std::snprintf(b, sizeof b, "%.2f +/- %.2f", scale * q["mean"].get<double>(), scale * q["ci95_half_width"].get<double>());
  else
    std::snprintf(b, sizeof b, "%.2f", scale * q["mean"].get<double>());
  return b;
}

}  // namespace

std::vector<EnsembleRow> ensembleTable(const nlohmann::json& sweep) {
  std::vector<EnsembleRow> out;
  if (!sweep.is_object() || !sweep.contains("ensembles") || !sweep["ensembles"].is_array()) return out;
  auto count = [](const nlohmann::json& e, const char* k) { return e.contains(k) && e[k].is_number_integer() ? e[k].get<int>() : 0; };
  for (const auto& e : sweep["ensembles"]) {
    if (!e.is_object()) continue;
    EnsembleRow r;
    r.cargo = e.value("cargo", std::string());
    r.omega = field(e, "omega_rad_per_s");
    r.amplitude = field(e, "amplitude_m");
    r.fills = count(e, "fills");
    r.finished = count(e, "finished");
    r.capsized = count(e, "capsized");
    const nlohmann::json none;
    auto q = [&](const char* k) -> const nlohmann::json& { return e.contains(k) ? e[k] : none; };
    r.peak = meanCell(q("max_abs_roll_deg"), 1.0);
    const nlohmann::json& p = q("max_abs_roll_deg");
    if (p.is_object() && p.contains("max") && p["max"].is_number()) {
      char b[32];
      std::snprintf(b, sizeof b, "%.2f", p["max"].get<double>());
      r.worstPeak = b;
    } else {
      r.worstPeak = "-";
    }
    r.meanAmplitude = meanCell(q("mean_roll_amplitude_deg"), 1.0);
    r.bias = meanCell(q("roll_bias_deg"), 1.0);
    r.shiftX = meanCell(q("cargo_com_shift_x_m"), 1000.0);
    out.push_back(std::move(r));
  }
  return out;
}

namespace {

/// A finished case's result.json, or null when it is missing or unreadable.
nlohmann::json readResult(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return nullptr;
  try {
    std::ifstream in(file, std::ios::binary);
    nlohmann::json j = nlohmann::json::parse(in);
    return j.is_object() ? j : nlohmann::json(nullptr);
  } catch (const std::exception&) {
    return nullptr;  // a damaged result: run again
  }
}

/// Whether a case's result (readResult) was made from this case document and the same files
/// it names (vessel, materials: RollRequest::inputFiles): the test for reusing a finished
/// case rather than running it.
bool madeFrom(const nlohmann::json& result, const RollRequest& q) {
  return result.is_object() && result.contains("case_document") && result["case_document"] == q.document &&
         (result.contains("input_files_digest") && result["input_files_digest"].is_string()
              ? result["input_files_digest"].get<std::string>()
              : std::string()) == q.inputFiles;
}

}  // namespace

SweepResult runSweep(const SweepRequest& req, ProgressSink& progress, const CancelToken& cancel) {
  LocalSweepGroup alone;
  return runSweep(req, progress, cancel, alone);
}

SweepResult runSweep(const SweepRequest& req, ProgressSink& progress, const CancelToken& cancel, SweepGroup& group) {
  if (req.omegas.empty() || req.amplitudes.empty() || req.cargoes.empty()) {
    core::Diagnostics d;
    d.error("sweep", "expected at least one frequency, one amplitude and one cargo");
    throw core::InputError(d);
  }
  if (req.fills < 1 || req.fills > 1000) {
    core::Diagnostics d;
    d.error("sweep: fills", "expected a number of fills per case from 1 to 1000, got " + std::to_string(req.fills));
    throw core::InputError(d);
  }
  // Each case has its own folder, named by its values to 5 significant digits (caseName): two
  // values of a list that give one name (one given twice, or 4.4 and 4.400001) would run into
  // one folder. Refused before anything is written.
  for (const auto& [option, values] : {std::pair<const char*, const std::vector<double>*>{"--omega", &req.omegas},
                                       {"--amplitude", &req.amplitudes}}) {
    std::map<std::string, double> seen;
    for (double x : *values) {
      const auto [it, fresh] = seen.emplace(nameNum(x), x);
      if (fresh) continue;
      core::Diagnostics d;
      d.error(option, "expected values distinct to 5 significant digits (they name each case's folder), got " +
                          (it->second == x ? num(x) + " twice" : num(it->second) + " and " + num(x)));
      throw core::InputError(d);
    }
  }
  // A cargo given twice would run its cases twice, into the same folders at once.
  for (std::size_t i = 0; i < req.cargoes.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (req.cargoes[k] == req.cargoes[i]) {
        core::Diagnostics d;
        d.error("--cargo", std::string("expected each cargo once (frozen, granular), got ") +
                               (req.cargoes[i] == CargoMode::Frozen ? "frozen" : "granular") + " twice");
        throw core::InputError(d);
      }
  const int rank = group.rank(), ranks = std::max(1, group.size());
  // The case is read (and every problem reported) before any run; every rank does the same,
  // so a bad case stops them all alike before the collective below.
  std::vector<std::string> sets = req.sets;
  if (req.duration > 0) sets.push_back("+/roll/duration_s=" + num(req.duration));
  sets.push_back("+/solver/threads=1");
  if (loadRollCase(req.casePath, sets).run.prescribed.active()) {
    core::Diagnostics d;
    d.error(req.casePath + ": /roll/prescribed",
            "expected nothing (a sweep varies the wave; run a prescribed roll with bulkshift roll), got a prescribed roll");
    throw core::InputError(d);
  }
  const fs::path dir(req.outDir);
  if (req.tabulateOnly) {
    std::error_code ec;
    if (!fs::is_directory(dir / "cases", ec)) {
      core::Diagnostics d;
      d.error("--out", req.outDir + ": no cases/ folder there, nothing to tabulate (expected the folder of an earlier "
                       "sweep, holding its cases/<name>/result.json)");
      throw core::InputError(d);
    }
  }
  // Only rank 0 writes into the sweep folder itself (the table and plots); each case folder
  // is its rank's, made ready by runRoll.
  if (rank == 0) prepareOutputDir(dir, progress);
  fs::create_directories(dir / "cases");

  // The grid in table order; case k belongs to rank k mod ranks. A case of this rank is
  // resumed when its result.json exists and was made from the same case document (so a
  // changed --duration or --set reruns it rather than mixing two sweeps).
  // With fills, each fill-dependent case is followed by its other fills (seeds after the
  // case's own); a cargo that is not poured (frozen block) has one.
  SweepResult out;
  out.fills = req.fills;
  std::vector<RollRequest> requests;
  std::vector<std::size_t> mine;
  for (CargoMode c : req.cargoes)
    for (double a : req.amplitudes)
      for (double w : req.omegas)
        for (int fill = 0, fills = 1; fill < fills; ++fill) {
          const std::size_t k = out.rows.size();
          SweepRow r;
          r.cargo = c;
          r.amplitude = a;
          r.omega = w;
          r.fill = fill;
          std::vector<std::string> s = sets;
          s.push_back("+/cargo/mode=\"" + cargoText(c) + "\"");
          s.push_back("+/wave/omega_rad_per_s=" + num(w));
          s.push_back("+/wave/amplitude_m=" + num(a));
          // The critical amplitude of the case itself only (every fill's would multiply its runs).
          if (req.criticalAmplitude && a == req.amplitudes.front() && fill == 0)
            s.push_back("+/margins/critical_amplitude/enabled=true");
          if (fill > 0) {  // the seed after the case's own (fill 0, k - fill rows back)
            const SweepRow& own = out.rows[k - static_cast<std::size_t>(fill)];
            s.push_back("+/fill/seed=" + std::to_string(own.fillSeed.value() + static_cast<std::uint64_t>(fill)));
          }
          // Every rank reads every case, so that a case the parser rejects stops all of them
          // here, before the collective below.
          RollRequest q = loadRollCase(req.casePath, s);
          const bool poured = c == CargoMode::Granular || q.frozenModel == FrozenModel::Packing;
          if (poured) r.fillSeed = q.packing.seed;
          if (fill == 0 && poured) fills = req.fills;
          r.name = caseName(c, a, w, fill, q.packing.seed);
          q.outDir = (dir / "cases" / r.name).string();
          if (!req.tabulateOnly && static_cast<int>(k % static_cast<std::size_t>(ranks)) == rank) {
            r.resumed = madeFrom(readResult(dir / "cases" / r.name / "result.json"), q);
            // An unfinished case: a cancel leaves its checkpoint in its folder, and a case
            // interrupted so continues from there (bit-identical to an uninterrupted run). A
            // checkpoint of another case document (a changed --duration or --set) or a damaged
            // one is removed and the case runs from the start.
            const fs::path ck = dir / "cases" / r.name / resume::kFileName;
            if (!r.resumed) {
              q.checkpointPath = ck.string();
              q.checkpointInterval = req.checkpointInterval;
              std::error_code ec;
              if (fs::exists(ck, ec)) {
                if (resume::readable(ck.string(), "roll", resume::fingerprint(q.document, "roll" + q.inputFiles))) {
                  q.resumeFrom = ck.string();
                  r.continued = true;
                } else {
                  fs::remove(ck, ec);
                }
              }
            }
            mine.push_back(k);
          }
          requests.push_back(std::move(q));
          out.rows.push_back(std::move(r));
        }

  // The cases to run here that pour share their packings (PackingCache): a sweep over w and A
  // pours each fill once.
  const auto cache = std::make_shared<PackingCache>();
  if (!req.tabulateOnly) {
    for (std::size_t k : mine) {
      RollRequest& q = requests[k];
      if (out.rows[k].resumed || !(q.cargo == CargoMode::Granular || q.frozenModel == FrozenModel::Packing)) continue;
      q.packingCache = cache;
      cache->expect(packingKey(q.document));
    }
  }
  std::vector<double> weights;
  const bool anyGranular = std::any_of(mine.begin(), mine.end(), [&](std::size_t k) { return out.rows[k].cargo == CargoMode::Granular; });
  for (std::size_t k : mine)
    weights.push_back(out.rows[k].cargo == CargoMode::Granular || !anyGranular ? requests[k].run.duration : 0.0);
  SharedProgress shared(progress, std::move(weights));
  std::atomic<std::size_t> next{0};
  std::mutex errM;
  std::exception_ptr error;
  bool cancelled = false;
  int ranHere = 0, continuedHere = 0;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= mine.size()) return;
      SweepRow& r = out.rows[mine[i]];
      if (r.resumed) {
        shared.finished(i, r.name + " (resumed)");
        continue;
      }
      {
        std::lock_guard<std::mutex> l(errM);
        if (error || cancelled) return;
      }
      try {
        CaseProgress caseSink(shared, i);
        RollRequest& q = requests[mine[i]];
        try {
          (void)runRoll(q, caseSink, cancel);
        } catch (const core::InputError& e) {
          // A checkpoint whose envelope was whole (the check above) but whose contents the run
          // refuses is one case's loss, not the sweep's: the case runs again from its start.
          if (!r.continued) throw;
          std::error_code ec;
          fs::remove(q.resumeFrom, ec);
          std::string why = e.what();
          if (why.rfind("error: ", 0) == 0) why.erase(0, 7);
          shared.warning(why + " (refused after its envelope checks passed): the checkpoint is removed and " + r.name +
                         " runs from its start");
          q.resumeFrom.clear();
          r.continued = false;
          (void)runRoll(q, caseSink, cancel);
        }
        {
          std::lock_guard<std::mutex> l(errM);
          ++ranHere;
          if (r.continued) ++continuedHere;
        }
        shared.finished(i, r.name + (r.continued ? " (continued from its checkpoint)" : ""));
      } catch (const Cancelled&) {
        std::lock_guard<std::mutex> l(errM);
        cancelled = true;
        return;
      } catch (...) {
        std::lock_guard<std::mutex> l(errM);
        if (!error) error = std::current_exception();
        return;
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(req.jobs, static_cast<int>(std::max<std::size_t>(1, mine.size()))));
  {
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  // Every rank has finished (or stopped) its cases: agree on the outcome. 2 a case failed,
  // 1 cancelled, 0 done. (Tabulating runs nothing and needs no agreement: rank 0 reads.)
  if (req.tabulateOnly) {
    if (rank != 0) return out;
  } else {
    if (cancel.cancelled()) cancelled = true;
    const int status = group.maxOver(error ? 2 : cancelled ? 1 : 0);
    const int ranAll = group.sumOver(ranHere);
    const int continuedAll = group.sumOver(continuedHere);
    const int pouredAll = group.sumOver(cache->pours());
    if (error) std::rethrow_exception(error);
    if (status == 2) throw core::RunError("sweep: a case failed on another rank (its message is on that rank's output)");
    if (status == 1) throw Cancelled{};
    out.ran = ranAll;
    out.continued = continuedAll;
    out.poured = pouredAll;
  }
  if (rank != 0) {
    for (std::size_t k : mine) out.rows[k].result = readResult(dir / "cases" / out.rows[k].name / "result.json");
    return out;
  }

  // Rank 0: every result from its result.json, whoever ran it and whenever (this run, an
  // earlier interrupted one, another rank), so that the table is built from the same bytes
  // in every case. Another rank's file may take a moment to show on a network filesystem.
  // Tabulating, a case is done when its result.json is there and from this case document
  // (as a sweep would resume it); any other is pending.
  for (std::size_t k = 0; k < out.rows.size(); ++k) {
    SweepRow& r = out.rows[k];
    const fs::path file = dir / "cases" / r.name / "result.json";
    r.result = readResult(file);
    if (req.tabulateOnly) {
      if (!madeFrom(r.result, requests[k])) r.result = nullptr;
      continue;
    }
    for (int waited = 0; !r.result.is_object() && ranks > 1 && waited < 300; ++waited) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      r.result = readResult(file);
    }
    if (!r.result.is_object())
      throw core::RunError(file.string() + ": missing or unreadable after the sweep" +
                           (ranks > 1 ? std::string(" (is the output folder on a filesystem every rank shares?)") : ""));
  }
  out.resumed = static_cast<int>(out.rows.size()) - out.ran - out.pending();

  // The table.
  {
    std::ostringstream o;
    o << "cargo,omega_rad_per_s,amplitude_m,fill_seed,status,max_abs_roll_deg,mean_roll_amplitude_deg,roll_bias_deg,capsized,"
         "capsize_time_s,dominant_frequency_rad_per_s,cargo_com_shift_x_m,energy_residual_fraction,critical_amplitude_m,"
         "flow_onset_roll_deg,max_overlap_ratio,max_approach_speed_m_s,fastest_contact_steps,time_step_s,trial_step_kept\n";
    for (const auto& r : out.rows) {
      const auto& j = r.result;
      char head[192];
      std::snprintf(head, sizeof head, "%s,%.6g,%.6g,%s,%s", cargoText(r.cargo).c_str(), r.omega, r.amplitude,
                    r.fillSeed ? std::to_string(*r.fillSeed).c_str() : "", r.done() ? "done" : "pending");
      if (!r.done()) {
        o << head << ",,,,,,,,,,,,,,,\n";
        continue;
      }
      // A NaN is written to result.json as null: read back, it is NaN again.
      const double f = first(j, "dominant_frequencies_rad_per_s");
      const double sx = first(j, "cargo_com_shift_m");
      double ac = std::nan("");
      if (j.contains("m3_critical_amplitude") && j["m3_critical_amplitude"].is_object() &&
          j["m3_critical_amplitude"]["critical_amplitude_m"].is_number())
        ac = j["m3_critical_amplitude"]["critical_amplitude_m"].get<double>();
      // The roll the cargo flows from: empty for a frozen cargo, one that never flowed, or a
      // case finished before the table had it.
      const double onset = j.contains("cargo_flow") && j["cargo_flow"].is_object() ? field(j["cargo_flow"], "onset_roll_deg")
                                                                                   : std::nan("");
      o << head << ',' << csvNum(field(j, "max_abs_roll_deg"), "%.4f") << ','
        << csvNum(field(j, "mean_roll_amplitude_deg"), "%.4f") << ',' << csvNum(field(j, "roll_bias_deg"), "%.4f") << ','
        << (j.value("capsized", false) ? 1 : 0) << ',' << csvNum(field(j, "capsize_time_s"), "%.4f") << ','
        << csvNum(f, "%.4f") << ',' << csvNum(sx, "%.6g") << ',' << csvNum(field(j, "energy_residual_fraction"), "%.3g")
        << ',' << csvNum(ac, "%.6g") << ',' << csvNum(onset, "%.4f") << ','
        << csvNum(field(j, "max_overlap_ratio"), "%.4g") << ',' << csvNum(field(j, "max_approach_speed_m_s"), "%.4g")
        << ',' << csvNum(field(j, "fastest_contact_steps"), "%.4g") << ',' << csvNum(field(j, "time_step_s"), "%.6g") << ','
        << (j.contains("trial_step") && j["trial_step"].is_object() ? (j["trial_step"].value("kept", false) ? "1" : "0") : "")
        << '\n';
    }
    core::writeFileAtomic((dir / "sweep.csv").string(), o.str());
    core::writeFileAtomic((dir / "sweep.json").string(), out.toJson().dump(2) + "\n");
  }
  // The ensembles: one row per (cargo, A, w), statistics over its finished fills.
  if (req.fills > 1) {
    std::ostringstream o;
    o << "cargo,omega_rad_per_s,amplitude_m,fills,finished,capsized";
    for (const auto& q : kEnsembleQuantities)
      for (const char* st : {"mean", "std", "ci95_half_width", "min", "max"}) o << ',' << q.name << '_' << st;
    o << '\n';
    for (const auto& g : ensembleGroups(out.rows)) {
      const SweepRow& r0 = out.rows[g.first];
      const auto [finished, capsized] = finishedAndCapsized(out.rows, g);
      char head[160];
      std::snprintf(head, sizeof head, "%s,%.6g,%.6g,%zu,%d,%d", cargoText(r0.cargo).c_str(), r0.omega, r0.amplitude,
                    g.second - g.first, finished, capsized);
      o << head;
      for (const auto& q : kEnsembleQuantities) {
        const SampleStats st = groupStats(out.rows, g, q);
        for (double x : {st.mean, st.stdev, st.ci95Half, st.min, st.max}) o << ',' << csvNum(x, q.csvFormat);
      }
      o << '\n';
    }
    core::writeFileAtomic((dir / "ensemble.csv").string(), o.str());
  }
  // Response against w per cargo (the seed's Fig. 5), one colour per amplitude.
  const std::string key = req.fills > 1 ? " (" + std::to_string(req.fills) + "-fill mean: solid mean amplitude, dashed peak; dots: fills)"
                                        : std::string(kResponseKey);
  for (CargoMode c : req.cargoes) {
    svg::LinePlot p = plot("Roll response, " + cargoText(c) + " cargo" + key, kOmegaAxis, "roll (deg)");
    int ci = 0;
    for (double a : req.amplitudes) {
      char lab[64];
      std::snprintf(lab, sizeof lab, "A = %.4g m", a);
      addResponse(p, out.rows, c, a, lab, kColours[ci++ % 8]);
    }
    core::writeFileAtomic((dir / ("response_" + cargoText(c) + ".svg")).string(), p.render());
  }
  // The cargoes side by side, per amplitude (the seed's Fig. 5: frozen against granular).
  for (double a : req.amplitudes) {
    char t[96];
    std::snprintf(t, sizeof t, "Roll response, A = %.4g m", a);
    svg::LinePlot p = plot(t + key, kOmegaAxis, "roll (deg)");
    int ci = 0;
    for (CargoMode c : req.cargoes) addResponse(p, out.rows, c, a, cargoText(c) + " cargo", kColours[ci++ % 8]);
    std::snprintf(t, sizeof t, "response_A%.5g.svg", a);
    core::writeFileAtomic((dir / t).string(), p.render());
  }
  // Histories (the seed's Fig. 4): per amplitude, every cargo and frequency.
  for (double a : req.amplitudes) {
    char t[96];
    std::snprintf(t, sizeof t, "Roll histories, A = %.4g m", a);
    svg::LinePlot p = plot(t, "time (s)", "roll angle (deg)");
    int ci = 0;
    for (const auto& r : out.rows) {
      if (r.amplitude != a || !r.done() || r.fill != 0) continue;  // with fills, the case's own fill
      svg::Series s;
      char lab[96];
      std::snprintf(lab, sizeof lab, "%s, w = %.4g", cargoText(r.cargo).c_str(), r.omega);
      s.label = lab;
      s.color = kColours[ci++ % 8];
      s.dashed = r.cargo == CargoMode::Granular;
      for (const auto& [tt, ph] : readHistory(dir / "cases" / r.name / "roll.csv")) {
        s.x.push_back(tt);
        s.y.push_back(ph);
      }
      p.series.push_back(s);
    }
    std::snprintf(t, sizeof t, "histories_A%.5g.svg", a);
    core::writeFileAtomic((dir / t).string(), p.render());
  }
  if (req.criticalAmplitude) {
    svg::LinePlot p = plot("Critical wave amplitude (M3)", kOmegaAxis, "A_crit (m)");
    int ci = 0;
    for (CargoMode c : req.cargoes) {
      std::map<double, double> best;
      for (const auto& r : out.rows) {
        if (r.cargo != c || !r.result.contains("m3_critical_amplitude") || !r.result["m3_critical_amplitude"].is_object())
          continue;
        const auto& m = r.result["m3_critical_amplitude"];
        if (m["critical_amplitude_m"].is_number()) best[r.omega] = m["critical_amplitude_m"].get<double>();
      }
      svg::Series s;
      s.label = cargoText(c);
      s.color = kColours[ci++ % 8];
      for (const auto& [w, ac] : best) {
        s.x.push_back(w);
        s.y.push_back(ac);
      }
      p.series.push_back(s);
    }
    core::writeFileAtomic((dir / "critical_amplitude.svg").string(), p.render());
  }
  return out;
}

}  // namespace bulkshift::assess
