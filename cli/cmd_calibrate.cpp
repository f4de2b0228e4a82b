// bulkshift calibrate: fit mu / mu_r / e so that the virtual tilting-box test reproduces a
// measured angle of repose (assess::runCalibration), with a progress line on stderr.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "bulkshift/assess/calibrate.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/core/vec.hpp"
#include "cli_util.hpp"
#include "commands.hpp"
#include "signals.hpp"
#include "terminal_progress.hpp"

namespace bulkshift::cli {

void defineCalibrate(CommandOptions& opts) {
  opts.visible.add_options()
      ("out", po::value<std::string>()->value_name("DIR")->required(),
       "output folder: calibrated-material.json, calibration.json, final/ (the test at the calibrated values)")
      ("target-repose", po::value<double>()->value_name("DEG")->required(), "measured angle of repose, deg")
      ("method", po::value<std::string>()->value_name("tilting_box|shipboard")->default_value("tilting_box"),
       "how it was measured; shipboard (cone) values are converted by +3 deg (UNVERIFIED, rules.md 1.8)")
      ("target-heap", po::value<double>()->value_name("DEG"), "also match this heap-formation angle, deg (needs two --vary)")
      ("vary", po::value<std::string>()->value_name("P[,P]"),
       "parameters to fit: friction, rolling_friction, restitution (default rolling_friction; with --target-heap "
       "friction,rolling_friction)")
      ("bounds", po::value<std::vector<std::string>>()->value_name("P=LO:HI")->composing(),
       "search bounds (defaults: friction 0.05:1.5, rolling_friction 0:0.5, restitution 0.1:0.95; repeatable)")
      ("tolerance", po::value<double>()->value_name("DEG")->default_value(0.5), "accept when every seed-mean angle is this close, deg")
      ("max-evaluations", po::value<int>()->value_name("N")->default_value(12), "tilt tests at most (each over all seeds)")
      ("set", po::value<std::vector<std::string>>()->value_name("POINTER=VALUE")->composing(),
       "edit the case before it is read (repeatable)")
      ("json", po::value<std::string>()->value_name("FILE"), "also write calibration.json to FILE");
  addTiltOverrideOptions(opts.visible);
  opts.hidden.add_options()("case", po::value<std::string>(), "case file");
  opts.positional.add("case", 1);
}

namespace {

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

assess::CalibrationParameter parameterOption(const char* option, const std::string& name) {
  const auto p = assess::parseCalibrationParameter(name);
  if (!p) throw UsageError(std::string("--") + option + ": expected friction, rolling_friction or restitution, got \"" + name + "\"");
  return *p;
}

void defaultBounds(assess::CalibrationVariable& v) {
  switch (v.parameter) {
    case assess::CalibrationParameter::Friction: v.lo = 0.05; v.hi = 1.5; break;
    case assess::CalibrationParameter::RollingFriction: v.lo = 0.0; v.hi = 0.5; break;
    case assess::CalibrationParameter::Restitution: v.lo = 0.1; v.hi = 0.95; break;
  }
}


}  // namespace

int runCalibrate(const po::variables_map& vm) {
  const CaseArgs args = caseArgs(vm);
  assess::CalibrationRequest req;
  req.measuredRepose = checkNumber("target-repose", vm["target-repose"].as<double>(), {NumberRule::Kind::Positive}) * core::kDegToRad;
  const std::string method = vm["method"].as<std::string>();
  if (method == "shipboard") req.method = assess::ReposeMethod::Shipboard;
  else if (method != "tilting_box") throw UsageError("--method: expected tilting_box or shipboard, got \"" + method + "\"");
  if (vm.count("target-heap"))
    req.targetHeap = checkNumber("target-heap", vm["target-heap"].as<double>(), {NumberRule::Kind::Positive}) * core::kDegToRad;
  std::vector<std::string> names = vm.count("vary") ? splitList(vm["vary"].as<std::string>())
                                   : req.targetHeap ? std::vector<std::string>{"friction", "rolling_friction"}
                                                    : std::vector<std::string>{"rolling_friction"};
  for (const auto& n : names) {
    assess::CalibrationVariable v;
    v.parameter = parameterOption("vary", n);
    defaultBounds(v);
    req.vary.push_back(v);
  }
  if (vm.count("bounds"))
    for (const auto& b : vm["bounds"].as<std::vector<std::string>>()) {
      const auto eq = b.find('='), colon = b.find(':');
      if (eq == std::string::npos || colon == std::string::npos || colon < eq)
        throw UsageError("--bounds: expected P=LO:HI (e.g. rolling_friction=0:0.3), got \"" + b + "\"");
      const auto p = parameterOption("bounds", b.substr(0, eq));
      double lo = 0, hi = 0;
      try {
        lo = std::stod(b.substr(eq + 1, colon - eq - 1));
        hi = std::stod(b.substr(colon + 1));
      } catch (const std::exception&) {
        throw UsageError("--bounds: expected numbers in P=LO:HI, got \"" + b + "\"");
      }
      bool found = false;
      for (auto& v : req.vary)
        if (v.parameter == p) { v.lo = lo; v.hi = hi; found = true; }
      if (!found) throw UsageError("--bounds: " + b.substr(0, eq) + " is not one of the --vary parameters");
    }
  req.tolerance = checkNumber("tolerance", vm["tolerance"].as<double>(), {NumberRule::Kind::Positive}) * core::kDegToRad;
  req.maxEvaluations = checkInteger("max-evaluations", vm["max-evaluations"].as<int>(), 2);
  req.tilt = assess::loadTiltCase(args.casePath, args.sets);
  assess::applyTiltOverrides(req.tilt, tiltOverrides(vm));
  req.outDir = args.outDir;

  assess::CancelToken cancel;
  assess::CalibrationResult r;
  {
    const SignalCancel signals(cancel);
    TerminalProgress progress;
    try {
      r = assess::runCalibration(req, progress, cancel);
    } catch (const assess::Cancelled&) {
      progress.finish();
      std::fprintf(stderr, "bulkshift: cancelled; the evaluations so far are in %s/calibration.json\n", args.outDir.c_str());
      return kExitCancelled;
    }
  }
  std::printf("calibration of %s: target angle of repose %s deg (%s%s)%s\n", args.casePath.c_str(), deg(r.targetRepose).c_str(),
              method.c_str(), req.method == assess::ReposeMethod::Shipboard ? " + 3 deg, UNVERIFIED conversion" : "",
              req.targetHeap ? (", heap formation " + deg(*req.targetHeap) + " deg").c_str() : "");
  std::printf("%4s", "eval");
  for (const auto& v : req.vary) std::printf(" %16s", assess::calibrationParameterName(v.parameter).c_str());
  std::printf(" %10s %8s %10s\n", "repose", "std", "heap");
  for (std::size_t k = 0; k < r.evaluations.size(); ++k) {
    const auto& e = r.evaluations[k];
    std::printf("%3zu%s", k + 1, k == r.best ? "*" : " ");
    for (double x : e.values) std::printf(" %16.5g", x);
    std::printf(" %10s %8s %10s\n", e.repose.count ? deg(e.repose.mean).c_str() : "none", deg(e.repose.stdev).c_str(),
                e.heap.count ? deg(e.heap.mean).c_str() : "none");
  }
  if (!r.evaluations.empty()) {
    const auto& b = r.evaluations[r.best];
    std::printf("%s: repose residual %s deg (95 %% half-width %s deg)", r.converged ? "converged" : "NOT converged",
                deg(b.reposeResidual).c_str(), deg(r.reposeUncertainty).c_str());
    if (req.targetHeap) std::printf(", heap residual %s deg", deg(b.heapResidual).c_str());
    std::printf("\n");
  }
  if (!r.converged) std::printf("status: %s\n", r.status.c_str());
  std::printf("material  %s\n", (std::filesystem::path(args.outDir) / "calibrated-material.json").string().c_str());
  std::fflush(stdout);
  if (!args.jsonPath.empty()) writeJsonFile(args.jsonPath, r.toJson());
  return r.converged ? kExitOk : kExitRunFailed;
}

}  // namespace bulkshift::cli
