// bulkshift bench: the anchor benchmark (assess::runBench).
#include <cstdio>
#include <string>

#include "bulkshift/assess/services.hpp"
#include "cli_util.hpp"
#include "commands.hpp"
#include "terminal_progress.hpp"

namespace bulkshift::cli {

void defineBench(CommandOptions& opts) {
  opts.visible.add_options()
      ("particles", po::value<int>()->value_name("N"), "particles in the bed (default 30000)")
      ("steps", po::value<int>()->value_name("S"), "timed steps (default 0: 1e8 / N)")
      ("threads", po::value<int>()->value_name("T"), "threads (default 1)")
      ("seed", po::value<std::uint64_t>()->value_name("SEED"), "seed of the bed (default 12345)")
      ("bed", po::value<std::string>()->value_name("FILE"), "start from this bed (\"id x y radius\" lines)")
      ("json", po::value<std::string>()->value_name("FILE"), "also write the figures as JSON");
}

int runBench(const po::variables_map& vm) {
  assess::BenchRequest req;
  if (vm.count("particles")) req.particles = checkInteger("particles", vm["particles"].as<int>(), 1);
  if (vm.count("steps")) req.steps = checkInteger("steps", vm["steps"].as<int>(), 0);
  if (vm.count("threads")) req.threads = checkInteger("threads", vm["threads"].as<int>(), 1);
  if (vm.count("seed")) req.seed = vm["seed"].as<std::uint64_t>();
  if (vm.count("bed")) req.bedFile = vm["bed"].as<std::string>();
  std::string jsonPath;
  if (vm.count("json")) {
    jsonPath = vm["json"].as<std::string>();
    checkOutputFile("json", jsonPath);
  }

  assess::BenchResult r;
  {
    TerminalProgress progress;
    r = assess::runBench(req, progress);
  }
  std::printf("particles %d\n", r.particles);
  std::printf("steps %d\n", r.steps);
  std::printf("threads %d\n", r.threads);
  std::printf("setup_s %.6g\n", r.setupSeconds);
  std::printf("wall_s %.6g\n", r.wallSeconds);
  std::printf("particle_steps_per_s %.6g\n", r.particleStepsPerSecond);
  std::printf("contacts_per_particle %.6g\n", r.contactsPerParticle);
  std::printf("rebuilds %llu\n", static_cast<unsigned long long>(r.rebuilds));
  std::printf("bytes_per_particle %.6g\n", r.bytesPerParticle);
  std::fflush(stdout);
  if (!jsonPath.empty()) writeJsonFile(jsonPath, r.toJson());
  return kExitOk;
}

}  // namespace bulkshift::cli
