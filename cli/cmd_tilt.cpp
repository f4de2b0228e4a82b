// bulkshift tilt: the virtual IMSBC tilting-box test (assess::runTilt), with a progress
// line on stderr, Ctrl-C cancellation and a summary table on stdout.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "bulkshift/assess/rate_study.hpp"
#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/core/vec.hpp"
#include "cli_util.hpp"
#include "commands.hpp"
#include "signals.hpp"
#include "terminal_progress.hpp"

namespace bulkshift::cli {

void defineTilt(CommandOptions& opts) {
  opts.visible.add_options()
      ("out", po::value<std::string>()->value_name("DIR")->required(), "output folder (created if missing)")
      ("set", po::value<std::vector<std::string>>()->value_name("POINTER=VALUE")->composing(),
       "edit the case before it is read, e.g. --set /material/friction=0.3 (repeatable)")
      ("json", po::value<std::string>()->value_name("FILE"), "also write result.json to FILE")
      ("rate-study", po::value<std::string>()->value_name("R1,R2,..."),
       "run the continuous test at each rate (deg/s) instead of one test: rate_study.json/.csv, rate_com.svg, rate_angles.svg")
      ("rate-converge", po::bool_switch(),
       "halve the rate from --rate (default 8 deg/s) until both angles change by less than --tolerance")
      ("tolerance", po::value<double>()->value_name("DEG")->default_value(0.5), "rate convergence tolerance, deg")
      ("with-step", po::bool_switch(), "rate study: also run the step-and-relax protocol (the quasi-static limit)")
      ("resume", po::bool_switch(),
       "continue the run interrupted (Ctrl-C, SIGTERM) in --out from its checkpoint resume.bin: give the same case, "
       "--set edits and options (--threads may differ); the results are bit-identical to an uninterrupted run's");
  addTiltOverrideOptions(opts.visible);
  opts.hidden.add_options()("case", po::value<std::string>(), "case file");
  opts.positional.add("case", 1);
}

namespace {

void row(const char* name, const assess::AngleStats& a) {
  char ci[64] = "-";
  if (std::isfinite(a.ci95Low))
    std::snprintf(ci, sizeof ci, "[%.2f, %.2f]", a.ci95Low * core::kRadToDeg, a.ci95High * core::kRadToDeg);
  std::string per;
  for (const auto& v : a.perSeed) {
    if (!per.empty()) per.push_back(' ');
    per.append(v ? deg(*v) : std::string("none"));
  }
  std::printf("%-30s %8s %7s %-18s %s\n", name, deg(a.mean).c_str(), deg(a.stdev).c_str(), ci, per.c_str());
}
}  // namespace

namespace {
int runRateStudy(const po::variables_map& vm, const assess::TiltRequest& req, const assess::TiltOverrides& o) {
  assess::RateStudyRequest rs;
  rs.base = req;
  rs.outDir = req.outDir;
  rs.converge = vm["rate-converge"].as<bool>();
  rs.includeStep = vm["with-step"].as<bool>();
  rs.tolerance = checkNumber("tolerance", vm["tolerance"].as<double>(), {NumberRule::Kind::Positive}) * core::kDegToRad;
  if (vm.count("rate-study")) {
    if (rs.converge) throw UsageError("--rate-study and --rate-converge: give one of them");
    std::vector<std::string> items;
    std::string item;
    std::stringstream in(vm["rate-study"].as<std::string>());
    while (std::getline(in, item, ',')) items.push_back(item);
    for (double r : parseNumberList("rate-study", items))
      rs.rates.push_back(checkNumber("rate-study", r, {NumberRule::Kind::Positive}) * core::kDegToRad);
  } else {
    rs.rates = {o.rate ? *o.rate : 8.0 * core::kDegToRad};
  }
  assess::CancelToken cancel;
  assess::RateStudyResult r;
  {
    const SignalCancel signals(cancel);
    TerminalProgress progress;
    try {
      r = assess::runRateStudy(rs, progress, cancel);
    } catch (const assess::Cancelled&) {
      progress.finish();
      std::fprintf(stderr, "bulkshift: cancelled; the finished rates are in %s\n", req.outDir.c_str());
      return kExitCancelled;
    }
  }
  std::printf("rate study (%s), %zu seed(s)\n", rs.converge ? "convergence" : "list", req.seeds.size());
  std::printf("%16s %10s %10s %10s %10s %14s\n", "rate (deg/s)", "heap", "std", "repose", "std", "flow after (d)");
  for (const auto& p : r.points)
    std::printf("%16s %10s %10s %10s %10s %14.3g\n", p.rate > 0 ? deg(p.rate, "%g").c_str() : "step", deg(p.heap.mean).c_str(),
                deg(p.heap.stdev).c_str(), deg(p.repose.mean).c_str(), deg(p.repose.stdev).c_str(), p.flowMean);
  std::printf("%s\n", r.status.c_str());
  std::printf("result    %s\n", (std::filesystem::path(req.outDir) / "rate_study.json").string().c_str());
  if (vm.count("json")) writeJsonFile(vm["json"].as<std::string>(), r.toJson());
  return rs.converge && !r.converged ? kExitRunFailed : kExitOk;
}
}  // namespace

int runTilt(const po::variables_map& vm) {
  const CaseArgs args = caseArgs(vm);
  const std::string& casePath = args.casePath;
  const std::string& outDir = args.outDir;
  const std::vector<std::string>& sets = args.sets;
  const std::string& jsonPath = args.jsonPath;
  assess::TiltRequest req = assess::loadTiltCase(casePath, sets);
  const auto overrides = tiltOverrides(vm);
  assess::applyTiltOverrides(req, overrides);
  req.outDir = outDir;
  const bool resume = vm["resume"].as<bool>();
  if (vm.count("rate-study") || vm["rate-converge"].as<bool>()) {
    if (resume) throw UsageError("--resume: only for a single tilting test (not with --rate-study or --rate-converge)");
    return runRateStudy(vm, req, overrides);
  }
  const std::string checkpoint = resumeCheckpointPath(outDir);
  req.checkpointPath = checkpoint;
  if (resume) req.resumeFrom = checkpoint;
  else warnIfCheckpointLeft(checkpoint);

  assess::CancelToken cancel;
  assess::TiltResult r;
  {
    const SignalCancel signals(cancel);
    TerminalProgress terminal;
    SignalAtProgress progress(terminal);
    try {
      r = assess::runTilt(req, progress, cancel);
    } catch (const assess::Cancelled&) {
      terminal.finish();
      std::fprintf(stderr, "bulkshift: cancelled; what finished is kept in %s\n", outDir.c_str());
      printResumeHint(checkpoint);
      return kExitCancelled;
    }
  }

  const auto& p = r.protocol;
  if (p.kind == assess::TiltProtocolKind::Continuous)
    std::printf("tilting test: continuous at %s deg/s, %zu seed(s), %s\n", deg(p.rate, "%g").c_str(), r.seeds.size(),
                casePath.c_str());
  else
    std::printf("tilting test: step-and-relax, %s deg steps, %zu seed(s), %s\n", deg(p.stepAngle, "%g").c_str(),
                r.seeds.size(), casePath.c_str());
  std::printf("%-30s %8s %7s %-18s %s\n", "angle (deg)", "mean", "std", "95% interval", "per seed");
  row("heap formation", r.heapFormation);
  row("angle of repose (IMSBC)", r.repose);
  row("surface after failure", r.surfaceAfterFailure);
  if (r.repose.everySeed()) {
    std::printf("IMSBC angle of repose (mean, to half a degree): %.1f deg\n",
                std::round(2.0 * r.repose.mean * core::kRadToDeg) / 2.0);
    std::printf("shipboard-method equivalent %.1f deg: alpha_t = alpha_s + 3 deg is UNVERIFIED ([R], rules.md 1.8)\n",
                r.repose.mean * core::kRadToDeg - 3.0);
  } else if (!r.repose.perSeed.empty()) {
    const std::size_t n = r.repose.perSeed.size();
    std::printf("IMSBC angle of repose: not given; %s; lower bound %.1f deg\n",
                assess::reposeNotGivenText(n - static_cast<std::size_t>(r.repose.count), n, p.maxAngle).c_str(),
                r.repose.lowerBound(p.maxAngle) * core::kRadToDeg);
  }
  for (const auto& s : r.seeds)
    std::printf("seed %llu: %zu particles, tilted to %s deg%s, %llu steps, %.1f s; largest overlap %.3g %% of a diameter "
                "at %s deg; fastest approach %.3g m/s at %s deg, its contact %.3g steps\n",
                static_cast<unsigned long long>(s.seed), s.particles, s.curve.empty() ? "-" : deg(s.curve.back().angle).c_str(),
                s.stoppedEarly ? " (stopped after failure)" : "", static_cast<unsigned long long>(s.steps), s.wallSeconds,
                100.0 * s.maxOverlapRatio, deg(s.maxOverlapAngle).c_str(), s.maxApproachSpeed,
                deg(s.maxApproachAngle).c_str(), s.fastestContactSteps);
  std::printf("criteria: %s\n", assess::heapCriterionText(r.criteria).c_str());
  std::printf("          %s\n", assess::reposeCriterionText(r.criteria).c_str());
  std::printf("result    %s\n", (std::filesystem::path(outDir) / "result.json").string().c_str());
  std::fflush(stdout);
  // r.warnings were printed when the run started (the progress sink's warning lines).
  if (!jsonPath.empty()) writeJsonFile(jsonPath, r.toJson());
  return kExitOk;
}

}  // namespace bulkshift::cli
