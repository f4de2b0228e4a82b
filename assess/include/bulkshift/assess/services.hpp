#pragma once
/// \file services.hpp
/// The application layer used by both front ends: requests are plain structs, results
/// come back by value, progress and cancel go through ProgressSink and CancelToken. No
/// printing, no exit() here.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/assess/progress.hpp"
#include "bulkshift/core/collision.hpp"

namespace bulkshift::assess {

// ---- collide ---------------------------------------------------------------------------
struct CollideRequest {
  core::MaterialSpec material;           ///< particle material (also the wall's)
  core::NormalLaw law = core::NormalLaw::Hertz;
  double diameter = 3.0e-3;              ///< m
  std::vector<double> speeds{0.01, 0.1, 1.0};  ///< m/s
};
struct CollideResult {
  std::vector<core::CollisionResult> impacts, wallImpacts;
  double timeStep = 0.0;                 ///< s, as chosen for the collisions
  nlohmann::json toJson() const;         ///< {"impacts":[...],"wall_impacts":[...]}
};
CollideResult runCollide(const CollideRequest& req);

// ---- pour ------------------------------------------------------------------------------
struct PourResult {
  core::PackingResult packing;
  std::string checkpoint;   ///< path of the checkpoint written
  std::string summary;      ///< path of summary.json
  nlohmann::json toJson() const;
};
/// Builds and settles the packing of `c`, writing into outDir: checkpoint.bin,
/// frames/particles_*.vtp + walls.vtp + pour.pvd, pour.csv, summary.json.
PourResult runPour(const CaseSpec& c, const std::string& outDir, ProgressSink& progress, const CancelToken& cancel);

// ---- bench -----------------------------------------------------------------------------
/// The anchor benchmark (bench/README and docs/performance.md): a settled bed of N
/// particles, d uniform in 2.7-3.3 mm, rho 1310, sphere inertia, Hertz-Mindlin E 1e7,
/// nu 0.3, e 0.8, mu 0.5, dt 1e-5, box with bed height/width 0.36; timed: gravity tilting
/// at 0.3 deg/s in the box frame.
struct BenchRequest {
  int particles = 30000;
  int steps = 0;            ///< 0: 1e8 / N (about the LAMMPS anchor's count)
  int threads = 1;
  std::string bedFile;      ///< optional: start from this bed ("id x y radius" lines)
  std::uint64_t seed = 12345;
};
struct BenchResult {
  int particles = 0, steps = 0, threads = 0;
  double wallSeconds = 0.0;          ///< of the timed part
  double particleStepsPerSecond = 0.0;
  double contactsPerParticle = 0.0;
  double setupSeconds = 0.0;
  std::uint64_t rebuilds = 0;
  double bytesPerParticle = 0.0;     ///< State + Workspace memory / N
  core::Profile profile;             ///< per-stage times of the timed part
  nlohmann::json toJson() const;
};
BenchResult runBench(const BenchRequest& req, ProgressSink& progress);

}  // namespace bulkshift::assess
