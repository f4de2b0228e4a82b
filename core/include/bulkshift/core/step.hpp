#pragma once
/// \file step.hpp
/// One DEM step as a fixed list of named stages (Box2D/MuJoCo style), each a free
/// function (const Model&, State&, Workspace&), timed into Profile. step() reads as:
///   applyKinematics -> halfKickAndDrift -> updateNeighbours -> computeContactForces
///   -> accumulateForces -> halfKick -> observe
/// (docs/architecture.md). Forces are computed per contact into a contact array and
/// gathered per particle in the sorted contact order, so results are bit-identical for
/// any thread count.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bulkshift/core/model.hpp"
#include "bulkshift/core/state.hpp"

namespace bulkshift::core {

/// What drives the step: the container pose and the gravity at the end of the step.
struct StepInputs {
  ContainerPose pose;          ///< pose at time + dt
  Vec2 gravity{0.0, -9.81};    ///< m/s^2 at time + dt (world frame)
  double dragTime = 0.0;       ///< s, settling drag time constant (0: off)
};

/// Per-stage wall-clock timings (s, accumulated) and counters.
struct Profile {
  double kinematics = 0, kickDrift = 0, neighbours = 0, forces = 0, accumulate = 0, kick = 0, observe = 0;
  std::uint64_t steps = 0, rebuilds = 0, sorts = 0;
  double total() const { return kinematics + kickDrift + neighbours + forces + accumulate + kick + observe; }
};

/// Observations of the last step (cleared each step).
struct StepEvents {
  double maxOverlapRatio = 0.0;  ///< max overlap / diameter over all contacts
  /// m/s: the fastest normal approach (-v_n, relative, at the contact point for a wall) of
  /// a touching contact, particle-particle or particle-wall; 0 when none approaches. A
  /// fresh impact shows its impact speed here, so a run's maximum is the speed to compare
  /// with solver.impactSpeed, the speed the step's contact time t_c was set at.
  double maxApproachSpeed = 0.0;
  std::uint32_t contacts = 0;    ///< touching particle-particle contacts
  std::uint32_t wallContacts = 0;
  bool overlapWarning = false;
  /// Particles farther from the pivot than the farthest wall point plus half of that
  /// distance: they have left the container (spilled, or thrown out).
  std::uint32_t escaped = 0;
  std::uint32_t firstEscapedId = 0;
};

/// Total force and moment the particles exert on the container (world frame), per segment
/// and in all, about the container's pivot. Filled every step.
struct WallLoads {
  std::vector<Vec2> force;      ///< N (per unit slice), per segment
  std::vector<double> moment;   ///< N m about the pivot, per segment
  Vec2 totalForce{0, 0};
  double totalMoment = 0.0;
};

struct Workspace;
struct WorkspaceDeleter { void operator()(Workspace*) const; };
using WorkspacePtr = std::unique_ptr<Workspace, WorkspaceDeleter>;
/// Scratch for one runner: the cell grid, the gather lists, the per-contact forces.
WorkspacePtr makeWorkspace(const Model& model);
/// A copy of `ws` (its lists, predictions and last results): a state with the copy of the
/// workspace it was stepped with goes on exactly as the original would.
WorkspacePtr copyWorkspace(const Workspace& ws);
/// Forces a neighbour rebuild at the next step (after particles were added or moved).
void invalidate(Workspace& ws);
const WallLoads& wallLoads(const Workspace& ws);
/// Per-particle count of touching contacts (pairs and walls) at the last force pass.
const std::vector<std::uint16_t>& coordination(const Workspace& ws);

/// Advances the state by one time step. Throws RunError on a non-finite value or an
/// overlap above half a diameter, naming the step and the particle id.
void step(const Model& model, State& state, Workspace& ws, const StepInputs& in,
          Profile* profile = nullptr, StepEvents* events = nullptr);

/// Computes the forces at the current positions without moving anything (after building
/// a state by hand or loading one). Contact history is not advanced.
void prepare(const Model& model, State& state, Workspace& ws, const StepInputs& in);

/// Energies of the current state, J (2D system).
struct Energies {
  double kinetic = 0.0;        ///< translational + rotational
  double potential = 0.0;      ///< -m g . x relative to the world origin
  double elastic = 0.0;        ///< stored in the contacts (normal, tangential, rolling springs)
  double dissipated = 0.0;     ///< accumulated
  double workIn = 0.0;         ///< gravity + walls + drag, accumulated
  double residual = 0.0;       ///< (kinetic + elastic + dissipated) - (initial + workIn)
};
Energies energies(const Model& model, const State& state, const Workspace& ws);
/// Sets the energy ledger's reference to now (for a fresh measurement phase).
void resetEnergyLedger(const Model& model, State& state, const Workspace& ws);

/// Helpers for observables.
double kineticEnergy(const State& s);
Vec2 centreOfMass(const State& s);
double totalMass(const State& s);

}  // namespace bulkshift::core

namespace bulkshift::core {
/// Bytes held by a state and its workspace (vector capacities), for the memory figures.
std::size_t memoryBytes(const State& s, const Workspace& ws);
/// Neighbour-list rebuilds and spatial sorts done by this workspace.
std::uint64_t rebuildCount(const Workspace& ws);
/// The observations of the last step (what step() fills into StepEvents).
StepEvents lastStepEvents(const Model& model, const Workspace& ws);
}  // namespace bulkshift::core
