// bulkshift pour: pour and settle a case (assess::runPour), with a progress line and
// Ctrl-C cancellation.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/assess/services.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "cli_util.hpp"
#include "commands.hpp"
#include "signals.hpp"
#include "terminal_progress.hpp"

namespace bulkshift::cli {

void definePour(CommandOptions& opts) {
  opts.visible.add_options()
      ("out", po::value<std::string>()->value_name("DIR")->required(), "output folder (created if missing)")
      ("set", po::value<std::vector<std::string>>()->value_name("POINTER=VALUE")->composing(),
       "edit the case before it is read, e.g. --set /material/friction=0.3 (repeatable)")
      ("threads", po::value<int>()->value_name("N"), "threads (overrides /solver/threads)")
      ("json", po::value<std::string>()->value_name("FILE"), "also write the summary as JSON");
  opts.hidden.add_options()("case", po::value<std::string>(), "case file");
  opts.positional.add("case", 1);
}

int runPour(const po::variables_map& vm) {
  const CaseArgs args = caseArgs(vm);
  const std::string& casePath = args.casePath;
  const std::string& outDir = args.outDir;
  const std::vector<std::string>& sets = args.sets;
  const std::string& jsonPath = args.jsonPath;

  assess::CaseSpec c = assess::loadCase(casePath, sets);
  if (vm.count("threads")) {
    const int threads = checkInteger("threads", vm["threads"].as<int>(), 1);
    c.world.solver.threads = threads;
    if (c.document.is_object()) c.document["solver"]["threads"] = threads;
  }

  assess::CancelToken cancel;
  assess::PourResult r;
  {
    const SignalCancel signals(cancel);
    TerminalProgress progress;
    try {
      r = assess::runPour(c, outDir, progress, cancel);
    } catch (const assess::Cancelled&) {
      progress.finish();
      std::fprintf(stderr, "bulkshift: cancelled; what finished is kept in %s\n", outDir.c_str());
      return kExitCancelled;
    }
  }

  const auto& p = r.packing;
  std::printf("particles              %zu\n", p.particles);
  std::printf("removed_by_strike_off  %g\n", p.removedByStrikeOff);
  std::printf("bed_height_m           %.6g\n", p.bedHeight);
  std::printf("packing_fraction       %.6g\n", p.packingFraction);
  std::printf("centre_of_mass_m       %.6g %.6g\n", p.centreOfMass.x(), p.centreOfMass.y());
  std::printf("mass_kg                %.6g\n", p.mass);
  std::printf("settle_time_s          %.6g\n", p.settleTime);
  std::printf("steps                  %llu\n", static_cast<unsigned long long>(p.steps));
  std::printf("checkpoint             %s\n", r.checkpoint.c_str());
  std::printf("summary                %s\n", r.summary.c_str());
  std::fflush(stdout);
  if (!jsonPath.empty()) writeJsonFile(jsonPath, r.toJson());
  return kExitOk;
}

}  // namespace bulkshift::cli
