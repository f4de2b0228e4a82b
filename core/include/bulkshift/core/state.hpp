#pragma once
/// \file state.hpp
/// The mutable state of a run: exactly what is needed to continue it bit for bit, and
/// nothing that can be recomputed (the cell grid and scratch live in Workspace). A copy is
/// a snapshot. Particles are stored in their current (spatially sorted) order; `id` is the
/// persistent identity. Contact history is stored per candidate pair, sorted by (i, j) in
/// the current order, and keyed across re-sorts by the persistent ids.
#include <array>
#include <cstdint>
#include <vector>

#include "bulkshift/core/container.hpp"

namespace bulkshift::core {

/// Candidate particle pairs of the Verlet list with their contact history (structure of
/// arrays). Sorted by (i, j), i < j. Non-touching pairs have zero history.
struct PairTable {
  std::vector<std::uint32_t> i, j;
  std::vector<double> xiT;  ///< tangential spring, m (along t, n from j to i)
  std::vector<double> mR;   ///< rolling spring torque on i, N m
  std::size_t size() const { return i.size(); }
  void clear() { i.clear(); j.clear(); xiT.clear(); mR.clear(); }
};

/// Candidate particle-wall pairs with history. Sorted by (i, segment).
struct WallPairTable {
  std::vector<std::uint32_t> i, seg;
  std::vector<double> xiT, mR;
  std::size_t size() const { return i.size(); }
  void clear() { i.clear(); seg.clear(); xiT.clear(); mR.clear(); }
};

/// Energy bookkeeping since the start of the run, J (per unit slice, the 2D system).
struct EnergyLedger {
  double workGravity = 0.0;   ///< work done by gravity on the particles
  double workWalls = 0.0;     ///< work done by the moving walls on the particles
  double workDrag = 0.0;      ///< work done by the settling drag (negative)
  double dissipated = 0.0;    ///< dashpots, Coulomb slip and rolling slip
  double initialMechanical = 0.0;  ///< kinetic + elastic at the ledger's start
};

struct State {
  double time = 0.0;              ///< s
  std::uint64_t stepIndex = 0;
  // Per-particle constants (cold)
  std::vector<std::uint32_t> id;
  std::vector<double> radius;     ///< m
  std::vector<double> invMass;    ///< 1/kg
  std::vector<double> invInertia; ///< 1/(kg m^2)
  std::vector<std::uint16_t> material;
  // Kinematics (hot), world frame
  std::vector<double> x, y;       ///< m
  std::vector<double> vx, vy;     ///< m/s
  std::vector<double> omega;      ///< rad/s
  std::vector<double> angle;      ///< rad (accumulated rotation, for output)
  // Forces at the current positions (velocity Verlet's first half kick needs them)
  std::vector<double> fx, fy;     ///< N
  std::vector<double> torque;     ///< N m
  ContainerPose container;        ///< the container's pose now
  Vec2 gravity{0.0, -9.81};       ///< m/s^2, the gravity the current forces were computed with
  PairTable pairs;
  WallPairTable wallPairs;
  EnergyLedger energy;
  std::array<std::uint64_t, 4> rng{};
  std::uint32_t nextId = 0;       ///< next persistent id to hand out
  bool forcesValid = false;       ///< forces computed at the current positions

  std::size_t size() const { return x.size(); }
  /// Appends a particle at rest; returns its index.
  std::size_t addParticle(double r, double mass, double inertia, int mat, double px, double py);
  /// Removes the particles whose flag is set (keeps order; history of removed pairs dropped).
  void removeParticles(const std::vector<char>& remove);
  /// A 64-bit hash of every bit of the state (FNV-1a), for determinism tests.
  std::uint64_t hash() const;
};

}  // namespace bulkshift::core
