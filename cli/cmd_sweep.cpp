// bulkshift sweep: independent roll cases over omega x amplitude x cargo (assess::runSweep),
// in parallel and resumable, with a progress line on stderr and Ctrl-C cancellation; under
// mpirun the cases are spread over the ranks (sweep_mpi.hpp, docs/mpi.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "bulkshift/assess/roll.hpp"
#include "bulkshift/assess/sweep.hpp"
#include "bulkshift/assess/sweep_grid.hpp"
#include "cli_util.hpp"
#include "commands.hpp"
#include "signals.hpp"
#include "sweep_mpi.hpp"
#include "terminal_progress.hpp"

namespace bulkshift::cli {

void defineSweep(CommandOptions& opts) {
  opts.visible.add_options()
      ("out", po::value<std::string>()->value_name("DIR")->required(), "output folder (created if missing; finished cases in it are kept)")
      ("omega", po::value<std::string>()->value_name("LO:HI:STEP|W,W,...")->required(), "wave frequencies, rad/s")
      ("amplitude", po::value<std::string>()->value_name("A,A,...")->required(), "wave amplitudes, m")
      ("cargo", po::value<std::string>()->value_name("frozen,granular")->default_value("frozen,granular"), "cargo models")
      ("duration", po::value<double>()->value_name("T"), "simulated time per case, s (overrides /roll/duration_s)")
      ("jobs", po::value<int>()->value_name("N")->default_value(1), "cases run at the same time (one thread each)")
      ("seeds", po::value<int>()->value_name("N")->default_value(1),
       "fills per case, seeds fill.seed, fill.seed+1, ... (granular cargo; frozen with frozen_model packing): "
       "an ensemble, with its statistics in DIR/ensemble.csv")
      ("critical-amplitude", po::bool_switch(), "also find the critical wave amplitude at every frequency (M3)")
      ("resume", po::bool_switch(), "continue an interrupted sweep in --out (a sweep always does: finished cases are read back, not rerun)")
      ("tabulate", po::bool_switch(), "run nothing: write the table and plots of the cases already finished in --out (the others are \"pending\")")
      ("set", po::value<std::vector<std::string>>()->value_name("POINTER=VALUE")->composing(),
       "edit the case before it is read (repeatable)")
      ("json", po::value<std::string>()->value_name("FILE"), "also write sweep.json to FILE");
  addCheckpointIntervalOption(opts.visible);
  opts.hidden.add_options()("case", po::value<std::string>(), "case file");
  opts.positional.add("case", 1);
}

namespace {
/// Under MPI every rank reports its own cases: "rank 1/2: frozen_A0.01_w4.2".
class RankProgress final : public assess::ProgressSink {
 public:
  RankProgress(assess::ProgressSink& out, int rank, int size)
      : m_out(out), m_prefix("rank " + std::to_string(rank) + "/" + std::to_string(size) + ": ") {}
  void progress(double fraction, std::string_view stage) override { m_out.progress(fraction, m_prefix + std::string(stage)); }
  void warning(std::string_view w) override { m_out.warning(m_prefix + std::string(w)); }

 private:
  assess::ProgressSink& m_out;
  std::string m_prefix;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t a = 0;
  for (;;) {
    const std::size_t b = s.find(sep, a);
    out.push_back(s.substr(a, b - a));
    if (b == std::string::npos) return out;
    a = b + 1;
  }
}
}  // namespace

int runSweep(const po::variables_map& vm) {
  const CaseArgs args = caseArgs(vm);
  assess::SweepRequest req;
  req.casePath = args.casePath;
  req.sets = args.sets;
  req.outDir = args.outDir;
  req.omegas = assess::parseSweepGrid("omega", vm["omega"].as<std::string>(), false);
  req.amplitudes = assess::parseSweepGrid("amplitude", vm["amplitude"].as<std::string>(), true);
  req.cargoes.clear();
  for (const auto& c : split(vm["cargo"].as<std::string>(), ',')) {
    if (c == "frozen") req.cargoes.push_back(assess::CargoMode::Frozen);
    else if (c == "granular") req.cargoes.push_back(assess::CargoMode::Granular);
    else throw UsageError("--cargo: expected frozen, granular or frozen,granular, got \"" + vm["cargo"].as<std::string>() + "\"");
  }
  if (vm.count("duration")) req.duration = checkNumber("duration", vm["duration"].as<double>(), {NumberRule::Kind::Positive});
  req.jobs = checkInteger("jobs", vm["jobs"].as<int>(), 1);
  req.fills = checkInteger("seeds", vm["seeds"].as<int>(), 1, 1000);
  req.criticalAmplitude = vm["critical-amplitude"].as<bool>();
  req.checkpointInterval = checkpointInterval(vm);
  req.tabulateOnly = vm["tabulate"].as<bool>();
  if (req.tabulateOnly && vm["resume"].as<bool>()) throw UsageError("--tabulate runs nothing: it cannot be given with --resume");

  // One process alone, or (started by mpirun/srun in an MPI build) one rank of several: the
  // service spreads the cases and rank 0 writes the table; the other ranks print nothing.
  MpiSweepSession mpi;
  assess::SweepGroup& group = mpi.group();
  assess::CancelToken cancel;
  assess::SweepResult r;
  {
    const SignalCancel signals(cancel);
    TerminalProgress terminal;
    RankProgress ranked(terminal, group.rank(), group.size());
    assess::ProgressSink& progress = group.size() > 1 ? static_cast<assess::ProgressSink&>(ranked) : terminal;
    try {
      r = assess::runSweep(req, progress, cancel, group);
    } catch (const assess::Cancelled&) {
      terminal.finish();
      if (group.rank() == 0)
        std::fprintf(stderr, "bulkshift: cancelled; the finished cases are kept in %s/cases (run again to resume)\n",
                     args.outDir.c_str());
      return kExitCancelled;
    }
  }
  if (group.rank() != 0) return kExitOk;
  if (req.tabulateOnly)
    std::printf("sweep: %zu cases (%d finished, %d pending; tabulated, none run)", r.rows.size(), r.resumed, r.pending());
  else
    std::printf("sweep: %zu cases (%d run, %d resumed)", r.rows.size(), r.ran, r.resumed);
  if (r.continued > 0) std::printf(", %d of those run continued from a checkpoint", r.continued);
  if (r.poured > 0) std::printf(", %d packing%s poured", r.poured, r.poured == 1 ? "" : "s");
  if (group.size() > 1) std::printf(" on %d MPI ranks", group.size());
  std::printf(", %s\n", args.casePath.c_str());
  const bool fills = req.fills > 1;
  std::printf("%-9s %8s %9s%s %10s %10s %9s %s\n", "cargo", "w", "A", fills ? "   seed" : "", "peak", "mean amp", "bias",
              "capsize");
  for (const auto& row : r.rows) {
    const auto& j = row.result;
    const char* cargo = row.cargo == assess::CargoMode::Granular ? "granular" : "frozen";
    char seed[32] = "";
    if (fills) std::snprintf(seed, sizeof seed, " %6s", row.fillSeed ? std::to_string(*row.fillSeed).c_str() : "-");
    if (!row.done()) {
      std::printf("%-9s %8.4g %9.4g%s %10s %10s %9s %s\n", cargo, row.omega, row.amplitude, seed, "-", "-", "-",
                  "pending");
      continue;
    }
    auto d = [&](const char* k) { return j.contains(k) && j[k].is_number() ? j[k].get<double>() : std::nan(""); };
    std::printf("%-9s %8.4g %9.4g%s %10.2f %10.2f %9.2f %s\n", cargo, row.omega, row.amplitude, seed,
                d("max_abs_roll_deg"), d("mean_roll_amplitude_deg"), d("roll_bias_deg"),
                j.value("capsized", false) ? ("at " + std::to_string(d("capsize_time_s")) + " s").c_str() : "no");
  }
  if (fills) {
    // Over each case's finished fills: mean +/- the 95 % half-width of the mean (Student's t),
    // and the worst fill's peak (assess::ensembleTable, as the GUI shows it).
    std::printf("ensembles over %d fills (mean +/- 95 %% half-width of the mean; worst: the largest peak of a fill)\n", req.fills);
    std::printf("%-9s %8s %9s %5s %16s %7s %16s %16s %16s %s\n", "cargo", "w", "A", "n", "peak", "worst", "mean amp", "bias",
                "shift x (mm)", "capsized");
    for (const auto& e : assess::ensembleTable(r.toJson()))
      std::printf("%-9s %8.4g %9.4g %5d %16s %7s %16s %16s %16s %d\n", e.cargo.c_str(), e.omega, e.amplitude, e.finished,
                  e.peak.c_str(), e.worstPeak.c_str(), e.meanAmplitude.c_str(), e.bias.c_str(), e.shiftX.c_str(), e.capsized);
  }
  std::printf("table     %s\n", (std::filesystem::path(args.outDir) / "sweep.csv").string().c_str());
  if (fills) std::printf("ensembles %s\n", (std::filesystem::path(args.outDir) / "ensemble.csv").string().c_str());
  std::fflush(stdout);
  if (!args.jsonPath.empty()) writeJsonFile(args.jsonPath, r.toJson());
  return kExitOk;
}

}  // namespace bulkshift::cli
