// bulkshift tilt: the virtual IMSBC tilting-box test (assess::runTilt), with a progress
// line on stderr, Ctrl-C cancellation and a summary table on stdout.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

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
      ("rate", po::value<double>()->value_name("DEG_PER_S"),
       "tilt rate, deg/s (overrides /tilt/rate_deg_per_s; without --protocol it selects the continuous protocol)")
      ("protocol", po::value<std::string>()->value_name("continuous|step"), "tilting protocol (overrides /tilt/protocol)")
      ("seeds", po::value<int>()->value_name("N"), "number of repeats with seeds fill.seed, fill.seed+1, ... (overrides /tilt/seeds)")
      ("threads", po::value<int>()->value_name("N"), "threads (overrides /solver/threads)")
      ("set", po::value<std::vector<std::string>>()->value_name("POINTER=VALUE")->composing(),
       "edit the case before it is read, e.g. --set /material/friction=0.3 (repeatable)")
      ("json", po::value<std::string>()->value_name("FILE"), "also write result.json to FILE");
  opts.hidden.add_options()("case", po::value<std::string>(), "case file");
  opts.positional.add("case", 1);
}

namespace {
std::string deg(double rad, const char* f = "%.2f") {
  if (!std::isfinite(rad)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, f, rad * core::kRadToDeg);
  return b;
}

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

int runTilt(const po::variables_map& vm) {
  const CaseArgs args = caseArgs(vm);
  const std::string& casePath = args.casePath;
  const std::string& outDir = args.outDir;
  const std::vector<std::string>& sets = args.sets;
  const std::string& jsonPath = args.jsonPath;
  std::string protocol;
  if (vm.count("protocol")) {
    protocol = vm["protocol"].as<std::string>();
    if (protocol != "continuous" && protocol != "step")
      throw UsageError("--protocol: expected one of continuous|step, got \"" + protocol + "\"");
  }
  double rate = 0.0;
  if (vm.count("rate")) rate = checkNumber("rate", vm["rate"].as<double>(), {NumberRule::Kind::Positive});
  int seeds = 0;
  if (vm.count("seeds")) seeds = checkInteger("seeds", vm["seeds"].as<int>(), 1);
  int threads = 0;
  if (vm.count("threads")) threads = checkInteger("threads", vm["threads"].as<int>(), 1);

  assess::TiltRequest req = assess::loadTiltCase(casePath, sets);
  if (!protocol.empty())
    req.protocol.kind = protocol == "step" ? assess::TiltProtocolKind::StepRelax : assess::TiltProtocolKind::Continuous;
  else if (rate > 0.0)
    req.protocol.kind = assess::TiltProtocolKind::Continuous;
  if (rate > 0.0) req.protocol.rate = rate * core::kDegToRad;
  if (seeds > 0) {
    const std::uint64_t base = req.base.packing.seed;
    req.seeds.clear();
    for (int k = 0; k < seeds; ++k) req.seeds.push_back(base + static_cast<std::uint64_t>(k));
  }
  if (threads > 0) {
    req.base.world.solver.threads = threads;
    if (req.base.document.is_object()) req.base.document["solver"]["threads"] = threads;
  }
  req.outDir = outDir;

  assess::CancelToken cancel;
  assess::TiltResult r;
  {
    const SignalCancel signals(cancel);
    TerminalProgress progress;
    try {
      r = assess::runTilt(req, progress, cancel);
    } catch (const assess::Cancelled&) {
      progress.finish();
      std::fprintf(stderr, "bulkshift: cancelled; what finished is kept in %s\n", outDir.c_str());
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
  if (r.repose.count) {
    std::printf("IMSBC angle of repose (mean, to half a degree): %.1f deg\n",
                std::round(2.0 * r.repose.mean * core::kRadToDeg) / 2.0);
    std::printf("shipboard-method equivalent %.1f deg: alpha_t = alpha_s + 3 deg is UNVERIFIED ([R], rules.md 1.8)\n",
                r.repose.mean * core::kRadToDeg - 3.0);
  }
  for (const auto& s : r.seeds)
    std::printf("seed %llu: %zu particles, tilted to %s deg%s, %llu steps, %.1f s\n",
                static_cast<unsigned long long>(s.seed), s.particles, s.curve.empty() ? "-" : deg(s.curve.back().angle).c_str(),
                s.stoppedEarly ? " (stopped after failure)" : "", static_cast<unsigned long long>(s.steps), s.wallSeconds);
  std::printf("criteria: %s\n", assess::heapCriterionText(r.criteria).c_str());
  std::printf("          %s\n", assess::reposeCriterionText(r.criteria).c_str());
  std::printf("result    %s\n", (std::filesystem::path(outDir) / "result.json").string().c_str());
  std::fflush(stdout);
  for (const auto& w : r.warnings) std::fprintf(stderr, "bulkshift: warning: %s\n", w.c_str());
  if (!jsonPath.empty()) writeJsonFile(jsonPath, r.toJson());
  return kExitOk;
}

}  // namespace bulkshift::cli
