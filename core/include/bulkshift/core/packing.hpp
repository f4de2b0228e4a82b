#pragma once
/// \file packing.hpp
/// Seeded pour-and-settle into any container, to a target fill height or mass, with the
/// IMSBC strike-off, settled until the kinetic energy per particle is below a threshold.
#include <cstdint>
#include <functional>

#include "bulkshift/core/step.hpp"

namespace bulkshift::core {

struct PackingSpec {
  double fillHeight = 0.0;     ///< m above the lowest interior point (0: use fillMass)
  double fillMass = 0.0;       ///< kg (2D system) (0: use fillHeight)
  std::uint64_t seed = 1;
  double pourGap = 0.05;       ///< spacing of the poured lattice, fraction of dMax added
  double dropHeight = 0.0;     ///< m, lowest poured particle above the fill level (0: 2 dMax)
  bool strikeOff = true;       ///< remove particles whose centre stands above fillHeight
  /// Settled when mean kinetic energy per particle < keThreshold * m_mean g d_mean.
  double keThreshold = 1e-6;
  double dragTime = 0.05;      ///< s, settling drag during the pour (0: none)
  double maxTime = 20.0;       ///< s of simulated time before giving up (RunError)
  double freeTime = 0.05;      ///< s settled without drag at the end
};

struct PackingResult {
  std::size_t particles = 0;
  double bedHeight = 0.0;        ///< m: mean height of the free surface above the floor
  double packingFraction = 0.0;  ///< solid area / bed area below bedHeight (2D)
  Vec2 centreOfMass{0, 0};       ///< m, container frame
  double mass = 0.0;             ///< kg (2D system)
  double settleTime = 0.0;       ///< s simulated
  std::uint64_t steps = 0;
  double removedByStrikeOff = 0; ///< particles removed
  std::size_t fellOut = 0;       ///< particles that fell out of the container (removed)
};

/// Progress callback: fraction in [0,1], returns false to cancel.
using ProgressFn = std::function<bool(double fraction, const char* stage)>;

/// Builds and settles a packing in the model's container at rest (pose in `pose`).
PackingResult pourAndSettle(const Model& model, const PackingSpec& spec, State& state, Workspace& ws,
                            const ContainerPose& pose = {}, const ProgressFn& progress = {});

/// Steps until the mean kinetic energy per particle is below keThreshold * m g d (tested
/// every 200 steps, never before minTime s have passed), at most maxTime s. Returns false
/// when maxTime ran out or progress asked to stop.
bool settle(const Model& model, State& state, Workspace& ws, const StepInputs& in, double keThreshold,
            double maxTime, const ProgressFn& progress = {}, double minTime = 0.0);

/// Free-surface height profile: `bins` columns across the interior (container frame),
/// the top of the highest particle in each column, m (NaN for an empty column).
std::vector<double> surfaceProfile(const Model& model, const State& s, int bins);

}  // namespace bulkshift::core
