#pragma once
// Workspace: per-runner scratch (never serialized). Sized at a rebuild, reused between.
#include <cstdint>
#include <vector>

#include "bulkshift/core/step.hpp"

namespace bulkshift::core {

struct Workspace {
  int threads = 1;
  // Verlet reference (positions and container pose at the last build).
  bool valid = false;
  std::vector<double> refX, refY;
  ContainerPose refPose;
  // End-of-step velocity predictions for the dashpots (v_half + dt/2 a_old).
  std::vector<double> vpx, vpy, wp;
  // Cell grid.
  double cellSize = 0, gx0 = 0, gy0 = 0;
  int nx = 0, ny = 0;
  std::vector<std::uint32_t> cellStart, cellItems, cellOf;
  // CSR offsets of the pair and wall-pair tables by particle (size N+1).
  std::vector<std::uint32_t> pairStart, wallStart;
  // Fixed particle slabs (index ranges) and the cross pairs between them (ascending
  // pair index), with each slab's own range in `cross` and its incoming list.
  std::vector<std::uint32_t> slabStart, slabOf, cross, crossStart, inStart, incoming;
  // Which thread works which slabs: thread t owns slabs [threadSlab[t], threadSlab[t+1]),
  // contiguous and balanced by listed work, set at every rebuild for `threads` threads.
  // Every per-step pass (kick-and-drift, the rebuild test, both force phases) gives a
  // thread the same particles, so each core finds the data it wrote last in its own
  // cache. Who computes a slab never changes a result (each slab's sums are its own).
  std::vector<std::uint32_t> threadSlab;
  // Stored results of the cross pairs (force on i, torques on i and j), by cross index.
  std::vector<double> pfx, pfy, ptqi, ptqj;
  std::vector<std::uint8_t> touch;  ///< per pair: touching at the last force pass
  // Per particle: mass and moment of inertia, 1 / the state's inverses (the same bits),
  // so that the kernels multiply instead of divide. Set with the lists (and whenever the
  // workspace is invalid, since particles may have been added).
  std::vector<double> mass, inertia;
  // Per-wall-pair results (force on the particle, contact point in the world).
  std::vector<double> wfx, wfy, wtq, wcx, wcy, wmr;
  std::vector<std::uint8_t> wtouch;
  // Segments in the world frame at the current pose.
  std::vector<Vec2> segA, segB;
  // Fixed-size chunk partial sums (thread-count independent reductions).
  std::vector<double> chunkA, chunkB, chunkC;
  std::vector<std::uint16_t> coordination;
  WallLoads loads;
  double elastic = 0.0;        ///< J, stored in the contacts after the last force pass
  double maxOverlapRatio = 0.0;
  std::uint32_t maxOverlapI = 0, maxOverlapJ = 0;
  double maxApproachSpeed = 0.0;  ///< m/s, fastest normal approach of a touching contact
  std::uint32_t contacts = 0, wallContacts = 0;
  double maxSpeed2 = 0.0;
  bool nonFinite = false;
  std::uint32_t escaped = 0, firstEscaped = 0;
  std::uint64_t rebuilds = 0, sorts = 0;
};

}  // namespace bulkshift::core
