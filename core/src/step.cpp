// One DEM step as named stages. See step.hpp and docs/architecture.md.
#include "bulkshift/core/step.hpp"

#include <algorithm>
#include <vector>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>

#if BULKSHIFT_HAVE_OPENMP
#include <omp.h>
#endif

#include "contact_kernel.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "workspace.hpp"

namespace bulkshift::core {

namespace {
using Clock = std::chrono::steady_clock;
constexpr std::size_t kChunk = 256;  // fixed reduction chunk: sums are thread-count independent
constexpr std::size_t kSlabs = 16;    // fixed particle slabs for the pair pass (any thread count)

struct StageTimer {
  double* slot;
  Clock::time_point t0 = Clock::now();
  explicit StageTimer(double* s) : slot(s) {}
  ~StageTimer() {
    if (slot) *slot += std::chrono::duration<double>(Clock::now() - t0).count();
  }
};

inline std::size_t nChunks(std::size_t n) { return (n + kChunk - 1) / kChunk; }

// The slabs [lo, hi) thread `tid` of `nt` works (Workspace::threadSlab); an even split
// when the team is not the size the partition was made for.
inline void ownedSlabs(const Workspace& ws, int tid, int nt, std::size_t& lo, std::size_t& hi) {
  const std::size_t nslab = ws.slabStart.empty() ? 0 : ws.slabStart.size() - 1;
  if (ws.threadSlab.size() == static_cast<std::size_t>(nt) + 1) {
    lo = ws.threadSlab[tid];
    hi = ws.threadSlab[tid + 1];
  } else {
    lo = nslab * tid / nt;
    hi = nslab * (tid + 1) / nt;
  }
}

// The particles [lo, hi) of thread `tid`'s slabs (all of them without slabs).
inline void ownedParticles(const Workspace& ws, std::size_t n, int tid, int nt, std::size_t& lo, std::size_t& hi) {
  if (ws.slabStart.empty() || ws.slabStart.back() != n) {
    lo = n * tid / nt;
    hi = n * (tid + 1) / nt;
    return;
  }
  std::size_t s0, s1;
  ownedSlabs(ws, tid, nt, s0, s1);
  lo = ws.slabStart[s0];
  hi = ws.slabStart[s1];
}

inline int threadId() {
#if BULKSHIFT_HAVE_OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}
inline int teamSize() {
#if BULKSHIFT_HAVE_OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}

// Sum of per-chunk partials in chunk order.
inline double sumChunks(const std::vector<double>& c, std::size_t n) {
  double s = 0.0;
  for (std::size_t k = 0; k < n; ++k) s += c[k];
  return s;
}

void updateSegments(const Model& m, Workspace& ws, const ContainerPose& pose) {
  const std::size_t ns = m.segments.size();
  ws.segA.resize(ns);
  ws.segB.resize(ns);
  const Vec2& pv = m.spec.container.pivot;
  for (std::size_t k = 0; k < ns; ++k) {
    ws.segA[k] = pose.toWorld(m.segments[k].a, pv);
    ws.segB[k] = pose.toWorld(m.segments[k].b, pv);
  }
}

// Closest point parameter of p on segment a-b, clamped to [0, 1].
inline double segParam(const Vec2& a, const Vec2& b, double px, double py) {
  const double ex = b.x() - a.x(), ey = b.y() - a.y();
  const double t = ((px - a.x()) * ex + (py - a.y()) * ey) / (ex * ex + ey * ey);
  return t;
}

// ---- stage: updateNeighbours ----------------------------------------------------------

void applyPermutation(State& s, const std::vector<std::uint32_t>& order) {
  auto perm = [&](auto& v) {
    using V = std::decay_t<decltype(v)>;
    V out(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
    v.swap(out);
  };
  perm(s.id); perm(s.radius); perm(s.invMass); perm(s.invInertia); perm(s.material);
  perm(s.x); perm(s.y); perm(s.vx); perm(s.vy); perm(s.omega); perm(s.angle);
  perm(s.fx); perm(s.fy); perm(s.torque);
}

void buildGrid(const Model& m, const State& s, Workspace& ws) {
  const std::size_t n = s.size();
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (std::size_t k = 0; k < n; ++k) {
    xmin = std::min(xmin, s.x[k]); xmax = std::max(xmax, s.x[k]);
    ymin = std::min(ymin, s.y[k]); ymax = std::max(ymax, s.y[k]);
  }
  double rmax = 0.0;
  for (std::size_t k = 0; k < n; ++k) rmax = std::max(rmax, s.radius[k]);
  double cs = 2.0 * rmax + m.skin;
  if (n == 0) { xmin = xmax = ymin = ymax = 0.0; cs = 1.0; }
  // Keep the grid at most ~4 cells per particle (escaped particles far away make the box
  // large): a coarser grid is still exact, only slower.
  const double w = xmax - xmin, h = ymax - ymin;
  const double maxCells = 4.0 * static_cast<double>(n) + 1024.0;
  while ((std::floor(w / cs) + 1) * (std::floor(h / cs) + 1) > maxCells) cs *= 1.5;
  ws.cellSize = cs;
  ws.gx0 = xmin;
  ws.gy0 = ymin;
  ws.nx = static_cast<int>(std::floor(w / cs)) + 1;
  ws.ny = static_cast<int>(std::floor(h / cs)) + 1;
  const std::size_t nc = static_cast<std::size_t>(ws.nx) * ws.ny;
  ws.cellStart.assign(nc + 1, 0);
  ws.cellOf.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int cx = std::min(ws.nx - 1, static_cast<int>((s.x[k] - xmin) / cs));
    const int cy = std::min(ws.ny - 1, static_cast<int>((s.y[k] - ymin) / cs));
    ws.cellOf[k] = static_cast<std::uint32_t>(cy * ws.nx + cx);
    ++ws.cellStart[ws.cellOf[k] + 1];
  }
  for (std::size_t c = 0; c < nc; ++c) ws.cellStart[c + 1] += ws.cellStart[c];
  ws.cellItems.resize(n);
  std::vector<std::uint32_t> fill(ws.cellStart.begin(), ws.cellStart.end() - 1);
  for (std::size_t k = 0; k < n; ++k) ws.cellItems[fill[ws.cellOf[k]]++] = static_cast<std::uint32_t>(k);
}

// Spatial sort by cell (row-major), stable: a deterministic function of the positions.
std::vector<std::uint32_t> sortOrder(const Workspace& ws, std::size_t n) {
  std::vector<std::uint32_t> order(n);
  std::size_t k = 0;
  const std::size_t nc = ws.cellStart.size() - 1;
  for (std::size_t c = 0; c < nc; ++c)
    for (std::uint32_t q = ws.cellStart[c]; q < ws.cellStart[c + 1]; ++q) order[k++] = ws.cellItems[q];
  return order;
}

void particleConstants(const State& s, Workspace& ws) {
  const std::size_t n = s.size();
  ws.mass.resize(n);
  ws.inertia.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    ws.mass[k] = 1.0 / s.invMass[k];
    ws.inertia[k] = 1.0 / s.invInertia[k];
  }
}

void rebuildLists(const Model& m, State& s, Workspace& ws, const std::vector<std::uint32_t>* oldOf) {
  const std::size_t n = s.size();
  const double skin = m.skin;
  // Offsets of the old tables by (old) particle index; entries beyond the old particle
  // count (a corrupt table) are ignored.
  const std::size_t nOld = std::max<std::size_t>(
      1, oldOf ? (oldOf->empty() ? 0 : *std::max_element(oldOf->begin(), oldOf->end()) + 1) : n);
  std::vector<std::uint32_t> oldPairStart(nOld + 1, 0), oldWallStart(nOld + 1, 0);
  for (std::size_t p = 0; p < s.pairs.size(); ++p)
    if (s.pairs.i[p] < nOld) ++oldPairStart[s.pairs.i[p] + 1];
  for (std::size_t p = 0; p < s.wallPairs.size(); ++p)
    if (s.wallPairs.i[p] < nOld) ++oldWallStart[s.wallPairs.i[p] + 1];
  for (std::size_t k = 0; k < nOld; ++k) {
    oldPairStart[k + 1] += oldPairStart[k];
    oldWallStart[k + 1] += oldWallStart[k];
  }
  auto oldIndex = [&](std::size_t a) -> std::uint32_t { return oldOf ? (*oldOf)[a] : static_cast<std::uint32_t>(a); };

  const int T = ws.threads;
  std::vector<std::vector<std::uint32_t>> li(T), lj(T);
  std::vector<std::vector<std::uint32_t>> wi(T), wseg(T);
  const std::size_t nseg = m.segments.size();
  // Segment bounding boxes (world) for the wall candidate test.
  std::vector<double> sbx0(nseg), sbx1(nseg), sby0(nseg), sby1(nseg);
  for (std::size_t k = 0; k < nseg; ++k) {
    sbx0[k] = std::min(ws.segA[k].x(), ws.segB[k].x()); sbx1[k] = std::max(ws.segA[k].x(), ws.segB[k].x());
    sby0[k] = std::min(ws.segA[k].y(), ws.segB[k].y()); sby1[k] = std::max(ws.segA[k].y(), ws.segB[k].y());
  }
#pragma omp parallel num_threads(T)
  {
    const int tid = threadId(), nt = teamSize();
    const std::size_t lo = n * tid / nt, hi = n * (tid + 1) / nt;
    auto& LI = li[tid];
    auto& LJ = lj[tid];
    auto& WI = wi[tid];
    auto& WS = wseg[tid];
    // The candidates of one particle (a vector: a wide size ratio can give a large disc many
    // hundred neighbours, which a fixed buffer of 512 once dropped without a word).
    std::vector<std::uint32_t> buf;
    buf.reserve(512);
    for (std::size_t a = lo; a < hi; ++a) {
      const double xa = s.x[a], ya = s.y[a], ra = s.radius[a];
      const int cx = static_cast<int>(ws.cellOf[a] % ws.nx), cy = static_cast<int>(ws.cellOf[a] / ws.nx);
      buf.clear();
      for (int dy = -1; dy <= 1; ++dy) {
        const int yy = cy + dy;
        if (yy < 0 || yy >= ws.ny) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = cx + dx;
          if (xx < 0 || xx >= ws.nx) continue;
          const std::size_t c = static_cast<std::size_t>(yy) * ws.nx + xx;
          for (std::uint32_t q = ws.cellStart[c]; q < ws.cellStart[c + 1]; ++q) {
            const std::uint32_t b = ws.cellItems[q];
            if (b <= a) continue;
            const double ddx = xa - s.x[b], ddy = ya - s.y[b];
            const double cut = ra + s.radius[b] + skin;
            if (ddx * ddx + ddy * ddy < cut * cut) buf.push_back(b);
          }
        }
      }
      std::sort(buf.begin(), buf.end());  // canonical order: (i, j) ascending
      for (const std::uint32_t b : buf) {
        LI.push_back(static_cast<std::uint32_t>(a));
        LJ.push_back(b);
      }
      for (std::size_t k = 0; k < nseg; ++k) {
        const double reach = ra + skin;
        if (xa + reach < sbx0[k] || xa - reach > sbx1[k] || ya + reach < sby0[k] || ya - reach > sby1[k]) continue;
        const double t = std::clamp(segParam(ws.segA[k], ws.segB[k], xa, ya), 0.0, 1.0);
        const double qx = ws.segA[k].x() + t * (ws.segB[k].x() - ws.segA[k].x());
        const double qy = ws.segA[k].y() + t * (ws.segB[k].y() - ws.segA[k].y());
        if ((xa - qx) * (xa - qx) + (ya - qy) * (ya - qy) < reach * reach) {
          WI.push_back(static_cast<std::uint32_t>(a));
          WS.push_back(static_cast<std::uint32_t>(k));
        }
      }
    }
  }
  // Concatenate in thread order (= ascending i) and transfer the history.
  PairTable np;
  std::size_t total = 0;
  for (int t = 0; t < T; ++t) total += li[t].size();
  np.i.reserve(total); np.j.reserve(total);
  for (int t = 0; t < T; ++t) {
    np.i.insert(np.i.end(), li[t].begin(), li[t].end());
    np.j.insert(np.j.end(), lj[t].begin(), lj[t].end());
  }
  np.xiT.assign(total, 0.0);
  np.mR.assign(total, 0.0);
  const PairTable& op = s.pairs;
#pragma omp parallel for num_threads(T) schedule(static)
  for (std::size_t p = 0; p < total; ++p) {
    const std::uint32_t oa = oldIndex(np.i[p]), ob = oldIndex(np.j[p]);
    const std::uint32_t lo = std::min(oa, ob), hi = std::max(oa, ob);
    if (lo + 1 >= oldPairStart.size()) continue;
    for (std::uint32_t q = oldPairStart[lo]; q < oldPairStart[lo + 1]; ++q) {
      if (op.j[q] == hi) {
        // xi_t is unchanged when i and j swap (n and t both flip); the rolling torque on
        // i becomes the torque on j, so it flips.
        np.xiT[p] = op.xiT[q];
        np.mR[p] = (oa < ob) ? op.mR[q] : -op.mR[q];
        break;
      }
    }
  }
  WallPairTable nw;
  for (int t = 0; t < T; ++t) {
    nw.i.insert(nw.i.end(), wi[t].begin(), wi[t].end());
    nw.seg.insert(nw.seg.end(), wseg[t].begin(), wseg[t].end());
  }
  nw.xiT.assign(nw.i.size(), 0.0);
  nw.mR.assign(nw.i.size(), 0.0);
  const WallPairTable& ow = s.wallPairs;
  for (std::size_t p = 0; p < nw.size(); ++p) {
    const std::uint32_t oa = oldIndex(nw.i[p]);
    if (oa + 1 >= oldWallStart.size()) continue;
    for (std::uint32_t q = oldWallStart[oa]; q < oldWallStart[oa + 1]; ++q)
      if (ow.seg[q] == nw.seg[p]) {
        nw.xiT[p] = ow.xiT[q];
        nw.mR[p] = ow.mR[q];
        break;
      }
  }
  s.pairs = std::move(np);
  s.wallPairs = std::move(nw);

  // CSR offsets and gather lists.
  ws.pairStart.assign(n + 1, 0);
  for (std::size_t p = 0; p < s.pairs.size(); ++p) ++ws.pairStart[s.pairs.i[p] + 1];
  for (std::size_t k = 0; k < n; ++k) ws.pairStart[k + 1] += ws.pairStart[k];
  ws.wallStart.assign(n + 1, 0);
  for (std::size_t p = 0; p < s.wallPairs.size(); ++p) ++ws.wallStart[s.wallPairs.i[p] + 1];
  for (std::size_t k = 0; k < n; ++k) ws.wallStart[k + 1] += ws.wallStart[k];
  // Slabs: a fixed partition of the particles (by index, so spatial bands after the
  // sort) that does not depend on the thread count. A pair whose j lies in a later slab
  // than its i is a cross pair; it is computed first and stored (see ForcePass::run).
  const std::size_t nslab = std::max<std::size_t>(1, std::min<std::size_t>(kSlabs, n / 64));
  ws.slabStart.resize(nslab + 1);
  for (std::size_t k = 0; k <= nslab; ++k) ws.slabStart[k] = static_cast<std::uint32_t>(n * k / nslab);
  ws.slabOf.resize(n);
  for (std::size_t k = 0; k < nslab; ++k)
    for (std::uint32_t a = ws.slabStart[k]; a < ws.slabStart[k + 1]; ++a) ws.slabOf[a] = static_cast<std::uint32_t>(k);
  // Contiguous runs of slabs per thread with about equal work: listed pairs and wall
  // pairs (the force pass) plus one unit per particle (kick, drift, rebuild test).
  {
    std::vector<double> cost(nslab + 1, 0.0);
    for (std::size_t k = 0; k < nslab; ++k) {
      const std::uint32_t lo = ws.slabStart[k], hi = ws.slabStart[k + 1];
      cost[k + 1] = cost[k] + (ws.pairStart[hi] - ws.pairStart[lo]) + (ws.wallStart[hi] - ws.wallStart[lo]) + (hi - lo);
    }
    const std::size_t nt = static_cast<std::size_t>(std::max(1, ws.threads));
    ws.threadSlab.assign(nt + 1, 0);
    ws.threadSlab[nt] = static_cast<std::uint32_t>(nslab);
    std::size_t k = 0;
    for (std::size_t t = 1; t < nt; ++t) {
      const double target = cost[nslab] * static_cast<double>(t) / static_cast<double>(nt);
      // The boundary nearest the target share, never behind the previous one.
      while (k < nslab && cost[k + 1] <= target) ++k;
      if (k < nslab && target - cost[k] > cost[k + 1] - target) ++k;
      ws.threadSlab[t] = static_cast<std::uint32_t>(std::max<std::size_t>(k, ws.threadSlab[t - 1]));
    }
  }
  ws.cross.clear();
  for (std::size_t p = 0; p < s.pairs.size(); ++p)
    if (ws.slabOf[s.pairs.j[p]] != ws.slabOf[s.pairs.i[p]]) ws.cross.push_back(static_cast<std::uint32_t>(p));
  // Per slab: its range in `cross` (by slab of i) and its incoming cross pairs (by slab
  // of j), both in ascending pair order.
  ws.crossStart.assign(nslab + 1, 0);
  ws.inStart.assign(nslab + 1, 0);
  for (std::uint32_t c : ws.cross) {
    ++ws.crossStart[ws.slabOf[s.pairs.i[c]] + 1];
    ++ws.inStart[ws.slabOf[s.pairs.j[c]] + 1];
  }
  for (std::size_t k = 0; k < nslab; ++k) {
    ws.crossStart[k + 1] += ws.crossStart[k];
    ws.inStart[k + 1] += ws.inStart[k];
  }
  ws.incoming.resize(ws.cross.size());
  {
    std::vector<std::uint32_t> fill(ws.inStart.begin(), ws.inStart.end() - 1);
    for (std::size_t c = 0; c < ws.cross.size(); ++c) ws.incoming[fill[ws.slabOf[s.pairs.j[ws.cross[c]]]]++] = static_cast<std::uint32_t>(c);
  }
  ws.pfx.resize(ws.cross.size());
  ws.pfy.resize(ws.cross.size());
  ws.ptqi.resize(ws.cross.size());
  ws.ptqj.resize(ws.cross.size());
  ws.touch.resize(s.pairs.size());
  particleConstants(s, ws);
  const std::size_t nw2 = s.wallPairs.size();
  ws.wfx.resize(nw2); ws.wmr.resize(nw2); ws.wfy.resize(nw2); ws.wtq.resize(nw2); ws.wcx.resize(nw2); ws.wcy.resize(nw2);
  ws.wtouch.resize(nw2);
  ws.refX = s.x;
  ws.refY = s.y;
  ws.refPose = s.container;
  ws.valid = true;
  ++ws.rebuilds;
}

// A rebuild is due when some particle may have moved half the skin relative to the hold
// since the last build. Displacements are measured in the container's frame (from where
// the container's rigid motion since the build would have carried the particle): a bed
// that rolls with its hull keeps its list, since a rigid motion changes neither the
// distances between particles nor their distances to the walls. Which pairs are listed
// never changes a result (a listed pair that does not touch adds nothing, the list is in
// canonical order), only how often the list is rebuilt.
bool needsRebuild(const Model& m, const State& s, const Workspace& ws) {
  if (!ws.valid || ws.refX.size() != s.size()) return true;
  const std::size_t n = s.size();
  const double dth = s.container.angle - ws.refPose.angle;
  const double c = std::cos(dth), sn = std::sin(dth);
  const double p0x = ws.refPose.pivotWorld.x(), p0y = ws.refPose.pivotWorld.y();
  const double p1x = s.container.pivotWorld.x(), p1y = s.container.pivotWorld.y();
  double maxd2 = 0.0;
#pragma omp parallel num_threads(ws.threads) reduction(max : maxd2)
  {
    std::size_t lo, hi;
    ownedParticles(ws, n, threadId(), teamSize(), lo, hi);
    for (std::size_t k = lo; k < hi; ++k) {
      const double qx = ws.refX[k] - p0x, qy = ws.refY[k] - p0y;
      const double dx = s.x[k] - (p1x + c * qx - sn * qy), dy = s.y[k] - (p1y + sn * qx + c * qy);
      maxd2 = std::max(maxd2, dx * dx + dy * dy);
    }
  }
  const double half = 0.5 * m.skin;
  return maxd2 > half * half;
}

void updateNeighbours(const Model& m, State& s, Workspace& ws, Profile* prof) {
  updateSegments(m, ws, s.container);
  const bool sortNow = m.spec.solver.sortInterval > 0 && s.stepIndex % static_cast<std::uint64_t>(m.spec.solver.sortInterval) == 0;
  if (sortNow) {
    buildGrid(m, s, ws);
    std::vector<std::uint32_t> order = sortOrder(ws, s.size());
    applyPermutation(s, order);
    for (auto* v : {&ws.vpx, &ws.vpy, &ws.wp})
      if (v->size() == order.size()) {
        std::vector<double> o(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) o[k] = (*v)[order[k]];
        v->swap(o);
      }
    ++ws.sorts;
    if (prof) ++prof->sorts;
    buildGrid(m, s, ws);
    rebuildLists(m, s, ws, &order);
    if (prof) ++prof->rebuilds;
  } else if (needsRebuild(m, s, ws)) {
    buildGrid(m, s, ws);
    rebuildLists(m, s, ws, nullptr);
    if (prof) ++prof->rebuilds;
  }
}

// ---- stage: computeContactForces + accumulateForces -----------------------------------

template <NormalLaw N, TangentialLaw TL, RollingLaw R>
struct ForcePass {
  const Model& m;
  State& s;
  Workspace& ws;
  double dt;
  const double* vpx;  // dashpot velocities (predicted, or the state's own in prepare())
  const double* vpy;
  const double* wp;

  // Particle-particle contact p: fills the force on i and both torques; returns whether
  // the pair touches. History is erased at geometric separation.
  inline bool pair(std::size_t p, double& fx, double& fy, double& tqi, double& tqj, double& diss, double& el,
                   double& ovr, double& app) {
    const std::uint32_t i = s.pairs.i[p], j = s.pairs.j[p];
    const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
    const double ri = s.radius[i], rj = s.radius[j];
    const double rs = ri + rj;
    const double d2 = dx * dx + dy * dy;
    if (d2 >= rs * rs) {
      s.pairs.xiT[p] = 0.0;
      s.pairs.mR[p] = 0.0;
      return false;
    }
    const double d = std::sqrt(d2);
    const double nx = dx / d, ny = dy / d;
    const double xi = rs - d;
    const double rip = ri - 0.5 * xi, rjp = rj - 0.5 * xi;
    // t = (-ny, nx); rotation contributes -(R_i' w_i + R_j' w_j) along t.
    const double dvx = s.vx[i] - s.vx[j], dvy = s.vy[i] - s.vy[j];
    const double vnMid = dvx * nx + dvy * ny;
    const double vtMid = -dvx * ny + dvy * nx - (rip * s.omega[i] + rjp * s.omega[j]);
    const double pvx = vpx[i] - vpx[j], pvy = vpy[i] - vpy[j];
    const double vn = pvx * nx + pvy * ny;
    const double vt = -pvx * ny + pvy * nx - (rip * wp[i] + rjp * wp[j]);
    const double mi = ws.mass[i], mj = ws.mass[j];
    const double ii = ws.inertia[i], ij = ws.inertia[j];
    ContactInput in{xi, vn, vt, wp[i] - wp[j], vnMid, vtMid, s.omega[i] - s.omega[j], ri * rj / rs, mi * mj / (mi + mj),
                    ii * ij / (ii + ij)};
    ContactHistory h{s.pairs.xiT[p], s.pairs.mR[p]};
    ContactOutput out;
    detail::contactKernel<N, TL, R>(m.pair(s.material[i], s.material[j]), in, h, dt, out);
    s.pairs.xiT[p] = h.xiT;
    s.pairs.mR[p] = h.mR;
    fx = out.fn * nx - out.ft * ny;
    fy = out.fn * ny + out.ft * nx;
    tqi = -rip * out.ft + out.mr;
    tqj = -rjp * out.ft - out.mr;
    diss += out.dissipated;
    el += out.elastic;
    ovr = xi / (2.0 * std::min(ri, rj));
    app = -vn;
    return true;
  }

  // Particle-wall contact p (vertex rule in container.hpp).
  inline bool wall(std::size_t p, double& fx, double& fy, double& tq, double& cxw, double& cyw, double& diss, double& el,
                   double& ovr, double& app) {
    const std::uint32_t i = s.wallPairs.i[p], k = s.wallPairs.seg[p];
    const Vec2& a = ws.segA[k];
    const Vec2& b = ws.segB[k];
    const Segment& sg = m.segments[k];
    const double px = s.x[i], py = s.y[i], r = s.radius[i];
    const double t = segParam(a, b, px, py);
    double tc = t;
    if (t <= 0.0) {
      // Vertex a belongs to the previous segment when there is one.
      if (sg.prev >= 0) { s.wallPairs.xiT[p] = 0.0; s.wallPairs.mR[p] = 0.0; return false; }
      tc = 0.0;
    } else if (t >= 1.0) {
      if (sg.next >= 0) {
        const double u = segParam(ws.segA[sg.next], ws.segB[sg.next], px, py);
        if (u > 0.0) { s.wallPairs.xiT[p] = 0.0; s.wallPairs.mR[p] = 0.0; return false; }  // concave vertex or next's face
      }
      tc = 1.0;
    }
    const double qx = a.x() + tc * (b.x() - a.x()), qy = a.y() + tc * (b.y() - a.y());
    const double dx = px - qx, dy = py - qy;
    const double d2 = dx * dx + dy * dy;
    if (d2 >= r * r || d2 <= 0.0) {
      s.wallPairs.xiT[p] = 0.0;
      s.wallPairs.mR[p] = 0.0;
      return false;
    }
    const double d = std::sqrt(d2);
    const double nx = dx / d, ny = dy / d;
    const double xi = r - d;
    const double rip = r - 0.5 * xi;
    const double cx = px - rip * nx, cy = py - rip * ny;  // centre of the overlap
    const Vec2 vw = s.container.pointVelocity({cx, cy});
    const double dvx = s.vx[i] - vw.x(), dvy = s.vy[i] - vw.y();
    const double vnMid = dvx * nx + dvy * ny;
    const double vtMid = -dvx * ny + dvy * nx - rip * s.omega[i];
    const double pvx = vpx[i] - vw.x(), pvy = vpy[i] - vw.y();
    const double vn = pvx * nx + pvy * ny;
    const double vt = -pvx * ny + pvy * nx - rip * wp[i];
    const double wc = s.container.angularVelocity;
    ContactInput in{xi, vn, vt, wp[i] - wc, vnMid, vtMid, s.omega[i] - wc, r, ws.mass[i], ws.inertia[i]};
    ContactHistory h{s.wallPairs.xiT[p], s.wallPairs.mR[p]};
    ContactOutput out;
    detail::contactKernel<N, TL, R>(m.wallTable[s.material[i]], in, h, dt, out);
    s.wallPairs.xiT[p] = h.xiT;
    s.wallPairs.mR[p] = h.mR;
    fx = out.fn * nx - out.ft * ny;
    fy = out.fn * ny + out.ft * nx;
    tq = -rip * out.ft + out.mr;
    ws.wmr[p] = out.mr;
    cxw = cx;
    cyw = cy;
    diss += out.dissipated;
    el += out.elastic;
    ovr = xi / (2.0 * r);
    app = -vn;
    return true;
  }

  // One force pass. With `kick`, the second half kick of velocity Verlet is fused into it,
  // per slab, as soon as a particle's force is complete (one sweep over the particles).
  void run(const StepInputs& in, bool kick) {
    const std::size_t n = s.size();
    const std::size_t nw = s.wallPairs.size();
    const int T = ws.threads;
    const std::size_t nslab = ws.slabStart.size() - 1;
    // Partial sums per slab: [3k] its cross pairs, [3k+1] its internal pairs, [3k+2] its
    // particles' walls; summed in index order, so the totals do not depend on T.
    const std::size_t npart = 3 * nslab;
    ws.chunkA.assign(npart, 0.0);  // dissipation
    ws.chunkB.assign(npart, 0.0);  // elastic
    ws.chunkC.assign(nslab, 0.0);  // drag work
    ws.coordination.assign(n, 0);
    std::vector<double> chunkMax(npart, 0.0), chunkApp(npart, 0.0), slabV2(nslab, 0.0);
    std::vector<std::uint32_t> chunkArg(npart, 0), chunkCount(npart, 0), slabEscaped(nslab, 0);
    std::vector<int> slabBad(nslab, 0);
    const double gxv = in.gravity.x(), gyv = in.gravity.y();
    const double drag = in.dragTime > 0.0 ? 1.0 / in.dragTime : 0.0;
    const double h = 0.5 * dt;
    const double px = s.container.pivotWorld.x(), py = s.container.pivotWorld.y();
    const double reach = 1.5 * m.wallRadius, reach2 = reach * reach;
    // Each particle's forces are summed in pair order, then wall-pair order, then gravity
    // and drag, whatever the thread count:
    //   phase 1: every slab computes its cross pairs (j in a later slab) into ws.pf*;
    //   phase 2: every slab starts its particles from zero, adds the incoming cross pairs
    //   (they precede, in pair order, every pair of the slab that touches the same j),
    //   then walks its own pairs in order, computing internal ones and scattering to both
    //   ends, taking stored cross results for the i end; then per particle its walls,
    //   gravity, drag and (in a step) the half kick.
#pragma omp parallel num_threads(T)
    {
      std::size_t k0, k1;
      ownedSlabs(ws, threadId(), teamSize(), k0, k1);
      for (std::size_t k = k0; k < k1; ++k) {
        double diss = 0.0, el = 0.0, cmax = 0.0, amax = 0.0;
        std::uint32_t carg = 0, cnt = 0;
        for (std::uint32_t c = ws.crossStart[k]; c < ws.crossStart[k + 1]; ++c) {
          const std::uint32_t p = ws.cross[c];
          double ovr = 0.0, app = 0.0;
          const bool t = pair(p, ws.pfx[c], ws.pfy[c], ws.ptqi[c], ws.ptqj[c], diss, el, ovr, app);
          ws.touch[p] = t;
          if (t) {
            ++cnt;
            if (ovr > cmax) { cmax = ovr; carg = p; }
            amax = std::max(amax, app);
          }
        }
        ws.chunkA[3 * k] = diss; ws.chunkB[3 * k] = el; chunkMax[3 * k] = cmax; chunkArg[3 * k] = carg;
        chunkApp[3 * k] = amax;
        chunkCount[3 * k] = cnt;
      }
      // Phase 2 reads the cross pairs of every thread's phase 1.
#pragma omp barrier
      for (std::size_t k = k0; k < k1; ++k) {
        const std::uint32_t lo = ws.slabStart[k], hi = ws.slabStart[k + 1];
        for (std::uint32_t a = lo; a < hi; ++a) { s.fx[a] = 0.0; s.fy[a] = 0.0; s.torque[a] = 0.0; }
        for (std::uint32_t q = ws.inStart[k]; q < ws.inStart[k + 1]; ++q) {
          const std::uint32_t c = ws.incoming[q];
          const std::uint32_t p = ws.cross[c];
          if (!ws.touch[p]) continue;
          const std::uint32_t j = s.pairs.j[p];
          s.fx[j] += -ws.pfx[c]; s.fy[j] += -ws.pfy[c]; s.torque[j] += ws.ptqj[c];
          ++ws.coordination[j];
        }
        double diss = 0.0, el = 0.0, cmax = 0.0, amax = 0.0;
        std::uint32_t carg = 0, cnt = 0;
        std::uint32_t nextCross = ws.crossStart[k];
        const std::uint32_t crossEnd = ws.crossStart[k + 1];
        for (std::uint32_t p = ws.pairStart[lo]; p < ws.pairStart[hi]; ++p) {
          const std::uint32_t i = s.pairs.i[p];
          if (nextCross < crossEnd && ws.cross[nextCross] == p) {
            const std::uint32_t c = nextCross++;
            if (!ws.touch[p]) continue;
            s.fx[i] += ws.pfx[c]; s.fy[i] += ws.pfy[c]; s.torque[i] += ws.ptqi[c];
            ++ws.coordination[i];
            continue;
          }
          double fx, fy, ti, tj, ovr, app;
          if (!pair(p, fx, fy, ti, tj, diss, el, ovr, app)) continue;
          const std::uint32_t j = s.pairs.j[p];
          s.fx[i] += fx; s.fy[i] += fy; s.torque[i] += ti;
          s.fx[j] += -fx; s.fy[j] += -fy; s.torque[j] += tj;
          ++ws.coordination[i];
          ++ws.coordination[j];
          ++cnt;
          if (ovr > cmax) { cmax = ovr; carg = p; }
          amax = std::max(amax, app);
        }
        ws.chunkA[3 * k + 1] = diss; ws.chunkB[3 * k + 1] = el; chunkMax[3 * k + 1] = cmax; chunkArg[3 * k + 1] = carg;
        chunkApp[3 * k + 1] = amax;
        chunkCount[3 * k + 1] = cnt;
        // The slab's particles are complete but for walls and body forces.
        double wdiss = 0.0, wel = 0.0, wmax = 0.0, wamax = 0.0, dw = 0.0, v2max = 0.0;
        std::uint32_t warg = 0, wcnt = 0, esc = 0;
        int bad = 0;
        for (std::uint32_t a = lo; a < hi; ++a) {
          for (std::uint32_t p = ws.wallStart[a]; p < ws.wallStart[a + 1]; ++p) {
            double ovr = 0.0, app = 0.0;
            const bool t = wall(p, ws.wfx[p], ws.wfy[p], ws.wtq[p], ws.wcx[p], ws.wcy[p], wdiss, wel, ovr, app);
            ws.wtouch[p] = t;
            if (!t) continue;
            s.fx[a] += ws.wfx[p]; s.fy[a] += ws.wfy[p]; s.torque[a] += ws.wtq[p];
            ++ws.coordination[a];
            ++wcnt;
            if (ovr > wmax) { wmax = ovr; warg = p; }
            wamax = std::max(wamax, app);
          }
          const double im = s.invMass[a], mass = ws.mass[a];
          s.fx[a] += mass * gxv;
          s.fy[a] += mass * gyv;
          if (drag > 0.0) {
            // Settling drag (documented settling phase only), on the mid-step velocity.
            const double dfx = -mass * drag * s.vx[a], dfy = -mass * drag * s.vy[a];
            s.fx[a] += dfx;
            s.fy[a] += dfy;
            const double dtq = -ws.inertia[a] * drag * s.omega[a];
            s.torque[a] += dtq;
            dw += (dfx * s.vx[a] + dfy * s.vy[a] + dtq * s.omega[a]) * dt;
          }
          if (kick) {
            s.vx[a] += h * im * s.fx[a];
            s.vy[a] += h * im * s.fy[a];
            s.omega[a] += h * s.invInertia[a] * s.torque[a];
            if (!std::isfinite(s.vx[a] + s.vy[a] + s.omega[a] + s.x[a] + s.y[a])) bad = 1;
            v2max = std::max(v2max, s.vx[a] * s.vx[a] + s.vy[a] * s.vy[a]);
            const double ex = s.x[a] - px, ey = s.y[a] - py;
            esc += ex * ex + ey * ey > reach2;
          }
        }
        ws.chunkA[3 * k + 2] = wdiss; ws.chunkB[3 * k + 2] = wel; chunkMax[3 * k + 2] = wmax; chunkArg[3 * k + 2] = warg;
        chunkApp[3 * k + 2] = wamax;
        chunkCount[3 * k + 2] = wcnt;
        ws.chunkC[k] = dw;
        slabV2[k] = v2max;
        slabEscaped[k] = esc;
        slabBad[k] = bad;
      }
    }
    // Serial: the loads on the container per segment (wall-pair order) and the wall work.
    WallLoads& L = ws.loads;
    const std::size_t nseg = m.segments.size();
    L.force.assign(nseg, Vec2::Zero());
    L.moment.assign(nseg, 0.0);
    L.totalForce.setZero();
    L.totalMoment = 0.0;
    double wallWork = 0.0;
    const Vec2 pivot = s.container.pivotWorld;
    for (std::size_t p = 0; p < nw; ++p) {
      if (!ws.wtouch[p]) continue;
      const std::uint32_t k = s.wallPairs.seg[p];
      const Vec2 f{-ws.wfx[p], -ws.wfy[p]};  // on the wall
      const Vec2 c{ws.wcx[p], ws.wcy[p]};
      L.force[k] += f;
      // The wall also carries the rolling couple -M_r (the particle gets +M_r).
      L.moment[k] += cross(c - pivot, f) - ws.wmr[p];
      wallWork += (-f.dot(s.container.pointVelocity(c)) + ws.wmr[p] * s.container.angularVelocity) * dt;
    }
    for (std::size_t k = 0; k < nseg; ++k) {
      L.totalForce += L.force[k];
      L.totalMoment += L.moment[k];
    }
    s.energy.dissipated += sumChunks(ws.chunkA, npart);
    ws.elastic = sumChunks(ws.chunkB, npart);
    s.energy.workWalls += wallWork;
    s.energy.workDrag += sumChunks(ws.chunkC, nslab);
    // Largest overlap and fastest approach (max is order-independent; ties keep the first).
    double omax = 0.0, vmax = 0.0;
    std::size_t oarg = npart;
    std::uint32_t contacts = 0, wcontacts = 0;
    for (std::size_t c = 0; c < npart; ++c) {
      if (c % 3 == 2) wcontacts += chunkCount[c];
      else contacts += chunkCount[c];
      if (chunkMax[c] > omax) { omax = chunkMax[c]; oarg = c; }
      vmax = std::max(vmax, chunkApp[c]);
    }
    ws.maxApproachSpeed = vmax;
    ws.contacts = contacts;
    ws.wallContacts = wcontacts;
    ws.maxOverlapRatio = omax;
    if (oarg < npart && oarg % 3 == 2) {
      ws.maxOverlapI = s.wallPairs.i[chunkArg[oarg]];
      ws.maxOverlapJ = ~0u;
    } else if (oarg < npart) {
      ws.maxOverlapI = s.pairs.i[chunkArg[oarg]];
      ws.maxOverlapJ = s.pairs.j[chunkArg[oarg]];
    }
    s.gravity = in.gravity;
    s.forcesValid = true;
    if (kick) {
      double v2 = 0.0;
      std::uint32_t esc = 0;
      int bad = 0;
      for (std::size_t k = 0; k < nslab; ++k) {
        v2 = std::max(v2, slabV2[k]);
        esc += slabEscaped[k];
        bad |= slabBad[k];
      }
      ws.maxSpeed2 = v2;
      ws.escaped = esc;
      ws.nonFinite = bad != 0;
      if (esc)
        for (std::size_t a = 0; a < n; ++a) {
          const double ex = s.x[a] - px, ey = s.y[a] - py;
          if (ex * ex + ey * ey > reach2) { ws.firstEscaped = s.id[a]; break; }
        }
    }
  }
};


void computeForces(const Model& m, State& s, Workspace& ws, const StepInputs& in, double dt, bool predicted,
                   bool kick) {
  const double* vx = predicted ? ws.vpx.data() : s.vx.data();
  const double* vy = predicted ? ws.vpy.data() : s.vy.data();
  const double* w = predicted ? ws.wp.data() : s.omega.data();
  detail::dispatchLaws(m.contact, [&]<NormalLaw N, TangentialLaw T, RollingLaw R>() {
    ForcePass<N, T, R> pass{m, s, ws, dt, vx, vy, w};
    pass.run(in, kick);
  });
}

std::string particleName(const State& s, std::uint32_t k) {
  std::ostringstream o;
  o << "particle id " << s.id[k] << " at (" << s.x[k] << ", " << s.y[k] << ") m";
  return o.str();
}

// ---- stage: halfKickAndDrift / halfKick ----------------------------------------------

void halfKickAndDrift(const Model& m, State& s, Workspace& ws, const StepInputs& in) {
  const double dt = m.dt, h = 0.5 * m.dt;
  const std::size_t n = s.size();
  const std::size_t nc = nChunks(n);
  std::vector<double> wgx(nc, 0.0), wgy(nc, 0.0);
  ws.vpx.resize(n);
  ws.vpy.resize(n);
  ws.wp.resize(n);
  if (!ws.valid || ws.mass.size() != n) particleConstants(s, ws);
  const double* mass = ws.mass.data();
  // Chunk c (fixed, so the sums do not depend on the thread count) goes to the thread
  // whose slabs hold its first particle: the particles each thread's force pass touched.
#pragma omp parallel num_threads(ws.threads)
  {
  std::size_t plo, phi;
  ownedParticles(ws, n, threadId(), teamSize(), plo, phi);
  const std::size_t c0 = nChunks(plo), c1 = nChunks(phi);
  for (std::size_t c = c0; c < c1; ++c) {
    double sx = 0.0, sy = 0.0;
    const std::size_t hi = std::min(n, (c + 1) * kChunk);
    for (std::size_t k = c * kChunk; k < hi; ++k) {
      const double im = s.invMass[k];
      const double ax = h * im * s.fx[k], ay = h * im * s.fy[k], aw = h * s.invInertia[k] * s.torque[k];
      s.vx[k] += ax;
      s.vy[k] += ay;
      s.omega[k] += aw;
      ws.vpx[k] = s.vx[k] + ax;
      ws.vpy[k] = s.vy[k] + ay;
      ws.wp[k] = s.omega[k] + aw;
      const double dx = dt * s.vx[k], dy = dt * s.vy[k];
      s.x[k] += dx;
      s.y[k] += dy;
      s.angle[k] += dt * s.omega[k];
      sx += dx * mass[k];
      sy += dy * mass[k];
    }
    wgx[c] = sx;
    wgy[c] = sy;
  }
  }
  // Work of gravity over the step: m g_mid . dx (exact for constant gravity).
  const Vec2 gmid = 0.5 * (s.gravity + in.gravity);
  s.energy.workGravity += gmid.x() * sumChunks(wgx, nc) + gmid.y() * sumChunks(wgy, nc);
}

// The second half kick itself is fused into the force pass; this stage reports a
// non-finite value found there, naming the particle.
void halfKick(const Model& m, State& s, Workspace& ws) {
  if (!ws.nonFinite) return;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (!std::isfinite(s.vx[k] + s.vy[k] + s.omega[k] + s.x[k] + s.y[k])) {
      std::ostringstream o;
      o << "the run blew up at step " << s.stepIndex << " (t = " << s.time << " s): non-finite position or velocity of particle id "
        << s.id[k] << "; the time step " << m.dt << " s is probably too large for the contact stiffness";
      throw RunError(o.str());
    }
}

void observe(const Model& m, const State& s, const Workspace& ws, StepEvents* ev) {
  // Blown up: two discs overlapping by half a diameter, or a disc half its radius into a wall
  // (a quarter of its diameter: a wall overlap can never reach a half, as the centre is then
  // on the wall and the contact is lost, the disc free to pass through).
  const bool againstWall = ws.maxOverlapJ == ~0u;
  if (ws.maxOverlapRatio > (againstWall ? 0.25 : 0.5)) {
    std::ostringstream o;
    o << "the run blew up at step " << s.stepIndex << " (t = " << s.time << " s): overlap of "
      << 100.0 * ws.maxOverlapRatio << " % of a diameter at " << particleName(s, ws.maxOverlapI)
      << (againstWall ? std::string(" against a wall") : " and " + particleName(s, ws.maxOverlapJ))
      << "; the time step " << m.dt << " s is probably too large for the contact stiffness";
    throw RunError(o.str());
  }
  // A particle that moves more than a quarter of the smallest diameter in one step can
  // pass through a contact unresolved: the step is far too large for the motion.
  if (std::sqrt(ws.maxSpeed2) * m.dt > 0.25 * m.dMin) {
    std::size_t k = 0;
    for (; k < s.size(); ++k)
      if (s.vx[k] * s.vx[k] + s.vy[k] * s.vy[k] == ws.maxSpeed2) break;
    std::ostringstream o;
    o << "the run blew up at step " << s.stepIndex << " (t = " << s.time << " s): " << particleName(s, static_cast<std::uint32_t>(k))
      << " moves " << std::sqrt(ws.maxSpeed2) * m.dt / m.dMin << " diameters per step (speed " << std::sqrt(ws.maxSpeed2)
      << " m/s); the time step " << m.dt << " s is too large";
    throw RunError(o.str());
  }
  if (ev) {
    ev->escaped = ws.escaped;
    ev->firstEscapedId = ws.firstEscaped;
    ev->maxOverlapRatio = ws.maxOverlapRatio;
    ev->maxApproachSpeed = ws.maxApproachSpeed;
    ev->contacts = ws.contacts;
    ev->wallContacts = ws.wallContacts;
    ev->overlapWarning = ws.maxOverlapRatio > m.spec.solver.overlapWarning;
  }
}

}  // namespace

void WorkspaceDeleter::operator()(Workspace* w) const { delete w; }

WorkspacePtr makeWorkspace(const Model& model) {
  WorkspacePtr ws(new Workspace);
#if BULKSHIFT_HAVE_OPENMP
  ws->threads = std::max(1, model.spec.solver.threads);
#else
  ws->threads = 1;
  (void)model;
#endif
  return ws;
}

WorkspacePtr copyWorkspace(const Workspace& ws) { return WorkspacePtr(new Workspace(ws)); }

void invalidate(Workspace& ws) { ws.valid = false; }
const WallLoads& wallLoads(const Workspace& ws) { return ws.loads; }
const std::vector<std::uint16_t>& coordination(const Workspace& ws) { return ws.coordination; }

void prepare(const Model& model, State& s, Workspace& ws, const StepInputs& in) {
  s.container = in.pose;
  ws.valid = false;
  updateNeighbours(model, s, ws, nullptr);
  computeForces(model, s, ws, in, 0.0, false, false);
}

void step(const Model& m, State& s, Workspace& ws, const StepInputs& in, Profile* prof, StepEvents* ev) {
  if (!s.forcesValid) {
    // A fresh state: forces at the current positions, with this step's gravity (the
    // state's own gravity field is only meaningful once forces were computed).
    StepInputs now = in;
    now.pose = s.container;
    prepare(m, s, ws, now);
  }
  {
    StageTimer t(prof ? &prof->kickDrift : nullptr);
    halfKickAndDrift(m, s, ws, in);
  }
  {
    StageTimer t(prof ? &prof->kinematics : nullptr);
    s.container = in.pose;  // applyKinematics: the walls at t + dt
  }
  s.time += m.dt;
  {
    StageTimer t(prof ? &prof->neighbours : nullptr);
    updateNeighbours(m, s, ws, prof);
  }
  {
    StageTimer t(prof ? &prof->forces : nullptr);
    computeForces(m, s, ws, in, m.dt, true, true);
  }
  {
    StageTimer t(prof ? &prof->kick : nullptr);
    halfKick(m, s, ws);
  }
  ++s.stepIndex;
  {
    StageTimer t(prof ? &prof->observe : nullptr);
    observe(m, s, ws, ev);
  }
  if (prof) ++prof->steps;
}

double kineticEnergy(const State& s) {
  double e = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k)
    e += 0.5 * ((s.vx[k] * s.vx[k] + s.vy[k] * s.vy[k]) / s.invMass[k] + s.omega[k] * s.omega[k] / s.invInertia[k]);
  return e;
}

double totalMass(const State& s) {
  double m = 0.0;
  for (double im : s.invMass) m += 1.0 / im;
  return m;
}

Vec2 centreOfMass(const State& s) {
  Vec2 c = Vec2::Zero();
  double m = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double mk = 1.0 / s.invMass[k];
    c += mk * Vec2(s.x[k], s.y[k]);
    m += mk;
  }
  return m > 0 ? Vec2(c / m) : c;
}

Energies energies(const Model&, const State& s, const Workspace& ws) {
  Energies e;
  e.kinetic = kineticEnergy(s);
  for (std::size_t k = 0; k < s.size(); ++k) e.potential -= (s.gravity.x() * s.x[k] + s.gravity.y() * s.y[k]) / s.invMass[k];
  e.elastic = ws.elastic;
  e.dissipated = s.energy.dissipated;
  e.workIn = s.energy.workGravity + s.energy.workWalls + s.energy.workDrag;
  e.residual = (e.kinetic + e.elastic + e.dissipated) - (s.energy.initialMechanical + e.workIn);
  return e;
}

void resetEnergyLedger(const Model& m, State& s, const Workspace& ws) {
  s.energy = EnergyLedger{};
  const Energies e = energies(m, s, ws);
  s.energy.initialMechanical = e.kinetic + e.elastic;
}

}  // namespace bulkshift::core

namespace bulkshift::core {
namespace {
template <class T>
std::size_t cap(const std::vector<T>& v) { return v.capacity() * sizeof(T); }
}  // namespace
std::size_t memoryBytes(const State& s, const Workspace& w) {
  std::size_t b = cap(s.id) + cap(s.radius) + cap(s.invMass) + cap(s.invInertia) + cap(s.material) + cap(s.x) + cap(s.y) +
                  cap(s.vx) + cap(s.vy) + cap(s.omega) + cap(s.angle) + cap(s.fx) + cap(s.fy) + cap(s.torque);
  b += cap(s.pairs.i) + cap(s.pairs.j) + cap(s.pairs.xiT) + cap(s.pairs.mR);
  b += cap(s.wallPairs.i) + cap(s.wallPairs.seg) + cap(s.wallPairs.xiT) + cap(s.wallPairs.mR);
  b += cap(w.refX) + cap(w.refY) + cap(w.cellStart) + cap(w.cellItems) + cap(w.cellOf) + cap(w.pairStart) + cap(w.wallStart);
  b += cap(w.slabStart) + cap(w.slabOf) + cap(w.cross) + cap(w.crossStart) + cap(w.inStart) + cap(w.incoming) + cap(w.threadSlab) + cap(w.pfx) + cap(w.pfy) + cap(w.ptqi) + cap(w.ptqj) + cap(w.touch);
  b += cap(w.wfx) + cap(w.wfy) + cap(w.wtq) + cap(w.wcx) + cap(w.wcy) + cap(w.wtouch) + cap(w.coordination);
  b += cap(w.chunkA) + cap(w.chunkB) + cap(w.chunkC) + cap(w.mass) + cap(w.inertia);
  return b;
}
std::uint64_t rebuildCount(const Workspace& ws) { return ws.rebuilds; }
StepEvents lastStepEvents(const Model& m, const Workspace& ws) {
  StepEvents ev;
  ev.maxOverlapRatio = ws.maxOverlapRatio;
  ev.maxApproachSpeed = ws.maxApproachSpeed;
  ev.contacts = ws.contacts;
  ev.wallContacts = ws.wallContacts;
  ev.overlapWarning = ws.maxOverlapRatio > m.spec.solver.overlapWarning;
  ev.escaped = ws.escaped;
  ev.firstEscapedId = ws.firstEscaped;
  return ev;
}
}  // namespace bulkshift::core
