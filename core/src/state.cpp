#include "bulkshift/core/state.hpp"

#include <cstring>

namespace bulkshift::core {

std::size_t State::addParticle(double r, double mass, double inertia, int mat, double px, double py) {
  id.push_back(nextId++);
  radius.push_back(r);
  invMass.push_back(1.0 / mass);
  invInertia.push_back(1.0 / inertia);
  material.push_back(static_cast<std::uint16_t>(mat));
  x.push_back(px);
  y.push_back(py);
  vx.push_back(0.0);
  vy.push_back(0.0);
  omega.push_back(0.0);
  angle.push_back(0.0);
  fx.push_back(0.0);
  fy.push_back(0.0);
  torque.push_back(0.0);
  forcesValid = false;
  return x.size() - 1;
}

void State::removeParticles(const std::vector<char>& remove) {
  const std::size_t n = size();
  std::vector<std::uint32_t> newIndex(n, ~0u);
  std::uint32_t k = 0;
  for (std::size_t a = 0; a < n; ++a)
    if (!remove[a]) newIndex[a] = k++;
  auto compact = [&](auto& v) {
    std::size_t w = 0;
    for (std::size_t a = 0; a < n; ++a)
      if (!remove[a]) v[w++] = v[a];
    v.resize(w);
  };
  compact(id); compact(radius); compact(invMass); compact(invInertia); compact(material);
  compact(x); compact(y); compact(vx); compact(vy); compact(omega); compact(angle);
  compact(fx); compact(fy); compact(torque);
  // Pairs keep their order (renumbering is monotone), so the table stays sorted.
  PairTable np;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto a = newIndex[pairs.i[p]], b = newIndex[pairs.j[p]];
    if (a == ~0u || b == ~0u) continue;
    np.i.push_back(a); np.j.push_back(b); np.xiT.push_back(pairs.xiT[p]); np.mR.push_back(pairs.mR[p]);
  }
  pairs = std::move(np);
  WallPairTable nw;
  for (std::size_t p = 0; p < wallPairs.size(); ++p) {
    const auto a = newIndex[wallPairs.i[p]];
    if (a == ~0u) continue;
    nw.i.push_back(a); nw.seg.push_back(wallPairs.seg[p]); nw.xiT.push_back(wallPairs.xiT[p]); nw.mR.push_back(wallPairs.mR[p]);
  }
  wallPairs = std::move(nw);
  forcesValid = false;
}

namespace {
struct Fnv {
  std::uint64_t h = 1469598103934665603ULL;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) {
      h ^= c[k];
      h *= 1099511628211ULL;
    }
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    bytes(&n, sizeof n);
    if (n) bytes(v.data(), n * sizeof(T));
  }
  template <class T>
  void pod(const T& v) { bytes(&v, sizeof v); }
};
}  // namespace

std::uint64_t State::hash() const {
  Fnv f;
  f.pod(time); f.pod(stepIndex);
  f.vec(id); f.vec(radius); f.vec(invMass); f.vec(invInertia); f.vec(material);
  f.vec(x); f.vec(y); f.vec(vx); f.vec(vy); f.vec(omega); f.vec(angle);
  f.vec(fx); f.vec(fy); f.vec(torque);
  f.pod(container.angle); f.pod(container.angularVelocity);
  f.pod(container.pivotWorld.x()); f.pod(container.pivotWorld.y());
  f.pod(container.velocity.x()); f.pod(container.velocity.y());
  // History of the touching contacts only: non-touching candidates carry zeros and the
  // candidate list itself depends on when the Verlet list was last rebuilt.
  for (std::size_t p = 0; p < pairs.size(); ++p)
    if (pairs.xiT[p] != 0.0 || pairs.mR[p] != 0.0) {
      f.pod(id[pairs.i[p]]); f.pod(id[pairs.j[p]]); f.pod(pairs.xiT[p]); f.pod(pairs.mR[p]);
    }
  for (std::size_t p = 0; p < wallPairs.size(); ++p)
    if (wallPairs.xiT[p] != 0.0 || wallPairs.mR[p] != 0.0) {
      f.pod(id[wallPairs.i[p]]); f.pod(wallPairs.seg[p]); f.pod(wallPairs.xiT[p]); f.pod(wallPairs.mR[p]);
    }
  f.pod(energy.workGravity); f.pod(energy.workWalls); f.pod(energy.workDrag); f.pod(energy.dissipated);
  f.pod(energy.initialMechanical);
  f.pod(rng); f.pod(nextId);
  return f.h;
}

}  // namespace bulkshift::core
