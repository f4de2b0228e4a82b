// The anchor benchmark as a Google Benchmark: a settled bed of N particles (the anchor
// problem of docs/performance.md), timed while gravity tilts at 0.3 deg/s in the box
// frame. Counters: particle_steps_per_s, contacts_per_particle, bytes_per_particle.
//   build/bin/bulkshift_bench [--benchmark_filter=...]
// Beds: BULKSHIFT_BEDS=DIR with bed_N.txt files ("xlo xhi ylo yhi", then "id x y r"),
// e.g. the LAMMPS anchor beds (bench/lammps_anchor.sh); otherwise the bed is poured.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "bulkshift/assess/services.hpp"

namespace {
using namespace bulkshift;

void BM_AnchorTilt(benchmark::State& st) {
  assess::BenchRequest req;
  req.particles = static_cast<int>(st.range(0));
  req.threads = static_cast<int>(st.range(1));
  req.steps = static_cast<int>(std::max<long>(200, 10'000'000L / st.range(0)));
  if (const char* dir = std::getenv("BULKSHIFT_BEDS")) {
    const auto f = std::filesystem::path(dir) / ("bed_" + std::to_string(req.particles) + ".txt");
    if (std::filesystem::exists(f)) req.bedFile = f.string();
  }
  assess::NullProgress quiet;
  assess::BenchResult r;
  for (auto _ : st) {
    r = assess::runBench(req, quiet);
    st.SetIterationTime(r.wallSeconds);
  }
  st.counters["particle_steps_per_s"] = r.particleStepsPerSecond;
  st.counters["contacts_per_particle"] = r.contactsPerParticle;
  st.counters["bytes_per_particle"] = r.bytesPerParticle;
  st.counters["rebuilds"] = static_cast<double>(r.rebuilds);
}
BENCHMARK(BM_AnchorTilt)
    ->ArgsProduct({{3000, 30000, 100000}, {1, 2}})
    ->ArgNames({"N", "threads"})
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// Time to result: the quick start's main job (pour and settle the default example).
void BM_PourDefaultExample(benchmark::State& st) {
  const char* src = std::getenv("BULKSHIFT_SOURCE_DIR");
  const std::filesystem::path root = src ? src : BULKSHIFT_SOURCE_DIR_DEFAULT;
  auto c = assess::loadCase((root / "examples" / "default-pour.json").string());
  c.world.solver.threads = static_cast<int>(st.range(0));
  const auto out = std::filesystem::temp_directory_path() / "bulkshift_bench_pour";
  assess::NullProgress quiet;
  assess::CancelToken cancel;
  for (auto _ : st) {
    const auto r = assess::runPour(c, out.string(), quiet, cancel);
    st.counters["particles"] = static_cast<double>(r.packing.particles);
    st.counters["simulated_s"] = r.packing.settleTime;
  }
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_PourDefaultExample)->Arg(1)->Arg(2)->ArgName("threads")->Iterations(1)->Unit(benchmark::kSecond);
}  // namespace

BENCHMARK_MAIN();
