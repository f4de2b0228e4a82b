// Binary checkpoint: "BULKSHIFT-CKPT", format version, the State field by field (little
// endian, as the machine writes it), and an FNV-1a 64 checksum of all preceding bytes.
#include "bulkshift/core/checkpoint.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "bulkshift/core/diagnostics.hpp"

namespace bulkshift::core {

namespace {
constexpr char kMagic[16] = "BULKSHIFT-CKPT";
constexpr std::uint32_t kVersion = 1;
constexpr std::uint64_t kMaxCount = 1ull << 32;  // no array of a valid checkpoint is longer

std::uint64_t fnv(const char* p, std::size_t n) {
  std::uint64_t h = 1469598103934665603ULL;
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(p[k]);
    h *= 1099511628211ULL;
  }
  return h;
}

struct Writer {
  std::string out;
  template <class T>
  void pod(const T& v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
};

struct Reader {
  const std::string& in;
  std::size_t pos = 0;
  std::string source;
  std::size_t end;
  [[noreturn]] void fail(const std::string& what) {
    Diagnostics d;
    d.error(source, what);
    throw InputError(d);
  }
  template <class T>
  void pod(T& v) {
    if (pos + sizeof v > end) fail("truncated checkpoint (ends at byte " + std::to_string(in.size()) + ")");
    std::memcpy(&v, in.data() + pos, sizeof v);
    pos += sizeof v;
  }
  template <class T>
  void vec(std::vector<T>& v, std::uint64_t expect = ~0ull) {
    std::uint64_t n;
    pod(n);
    if (n > kMaxCount || n * sizeof(T) > end - pos) fail("truncated or corrupt checkpoint (array of " + std::to_string(n) + " items)");
    if (expect != ~0ull && n != expect) fail("corrupt checkpoint (array length " + std::to_string(n) + ", expected " + std::to_string(expect) + ")");
    v.resize(n);
    if (n) std::memcpy(v.data(), in.data() + pos, n * sizeof(T));
    pos += n * sizeof(T);
  }
};
}  // namespace

std::string serialize(const State& s) {
  Writer w;
  w.out.append(kMagic, sizeof kMagic);
  w.pod(kVersion);
  w.pod(s.time); w.pod(s.stepIndex);
  w.vec(s.id); w.vec(s.radius); w.vec(s.invMass); w.vec(s.invInertia); w.vec(s.material);
  w.vec(s.x); w.vec(s.y); w.vec(s.vx); w.vec(s.vy); w.vec(s.omega); w.vec(s.angle);
  w.vec(s.fx); w.vec(s.fy); w.vec(s.torque);
  const ContainerPose& c = s.container;
  w.pod(c.angle); w.pod(c.angularVelocity); w.pod(c.pivotWorld.x()); w.pod(c.pivotWorld.y());
  w.pod(c.velocity.x()); w.pod(c.velocity.y());
  w.pod(s.gravity.x()); w.pod(s.gravity.y());
  // Only the contacts that carry history (the candidate list is rebuilt on load).
  PairTable p;
  for (std::size_t k = 0; k < s.pairs.size(); ++k)
    if (s.pairs.xiT[k] != 0.0 || s.pairs.mR[k] != 0.0) {
      p.i.push_back(s.pairs.i[k]); p.j.push_back(s.pairs.j[k]); p.xiT.push_back(s.pairs.xiT[k]); p.mR.push_back(s.pairs.mR[k]);
    }
  w.vec(p.i); w.vec(p.j); w.vec(p.xiT); w.vec(p.mR);
  WallPairTable q;
  for (std::size_t k = 0; k < s.wallPairs.size(); ++k)
    if (s.wallPairs.xiT[k] != 0.0 || s.wallPairs.mR[k] != 0.0) {
      q.i.push_back(s.wallPairs.i[k]); q.seg.push_back(s.wallPairs.seg[k]);
      q.xiT.push_back(s.wallPairs.xiT[k]); q.mR.push_back(s.wallPairs.mR[k]);
    }
  w.vec(q.i); w.vec(q.seg); w.vec(q.xiT); w.vec(q.mR);
  const EnergyLedger& e = s.energy;
  w.pod(e.workGravity); w.pod(e.workWalls); w.pod(e.workDrag); w.pod(e.dissipated); w.pod(e.initialMechanical);
  w.pod(s.rng); w.pod(s.nextId);
  const std::uint8_t fv = s.forcesValid ? 1 : 0;
  w.pod(fv);
  const std::uint64_t sum = fnv(w.out.data(), w.out.size());
  w.pod(sum);
  return w.out;
}

State deserialize(const std::string& bytes, const std::string& source) {
  Reader r{bytes, 0, source, bytes.size()};
  if (bytes.size() < sizeof kMagic + 4 + 8 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    r.fail("not a bulkshift checkpoint (bad magic)");
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (fnv(bytes.data(), bytes.size() - 8) != stored) r.fail("checkpoint checksum mismatch: the file is truncated or altered");
  r.end = bytes.size() - 8;
  r.pos = sizeof kMagic;
  std::uint32_t version;
  r.pod(version);
  if (version != kVersion) r.fail("checkpoint format version " + std::to_string(version) + ", this build reads " + std::to_string(kVersion));
  State s;
  r.pod(s.time); r.pod(s.stepIndex);
  r.vec(s.id);
  const std::uint64_t n = s.id.size();
  r.vec(s.radius, n); r.vec(s.invMass, n); r.vec(s.invInertia, n); r.vec(s.material, n);
  r.vec(s.x, n); r.vec(s.y, n); r.vec(s.vx, n); r.vec(s.vy, n); r.vec(s.omega, n); r.vec(s.angle, n);
  r.vec(s.fx, n); r.vec(s.fy, n); r.vec(s.torque, n);
  double a, b, c2, d, e2, f, g1, g2;
  r.pod(a); r.pod(b); r.pod(c2); r.pod(d); r.pod(e2); r.pod(f);
  s.container.angle = a; s.container.angularVelocity = b; s.container.pivotWorld = {c2, d}; s.container.velocity = {e2, f};
  r.pod(g1); r.pod(g2);
  s.gravity = {g1, g2};
  r.vec(s.pairs.i);
  const std::uint64_t np = s.pairs.i.size();
  r.vec(s.pairs.j, np); r.vec(s.pairs.xiT, np); r.vec(s.pairs.mR, np);
  r.vec(s.wallPairs.i);
  const std::uint64_t nw = s.wallPairs.i.size();
  r.vec(s.wallPairs.seg, nw); r.vec(s.wallPairs.xiT, nw); r.vec(s.wallPairs.mR, nw);
  r.pod(s.energy.workGravity); r.pod(s.energy.workWalls); r.pod(s.energy.workDrag); r.pod(s.energy.dissipated);
  r.pod(s.energy.initialMechanical);
  r.pod(s.rng); r.pod(s.nextId);
  std::uint8_t fv;
  r.pod(fv);
  s.forcesValid = fv != 0;
  if (r.pos != r.end) r.fail("corrupt checkpoint (" + std::to_string(r.end - r.pos) + " unread bytes)");
  for (std::size_t k = 0; k < np; ++k)
    if (s.pairs.i[k] >= n || s.pairs.j[k] >= n || s.pairs.i[k] >= s.pairs.j[k] ||
        (k > 0 && (s.pairs.i[k] < s.pairs.i[k - 1] || (s.pairs.i[k] == s.pairs.i[k - 1] && s.pairs.j[k] <= s.pairs.j[k - 1]))))
      r.fail("corrupt checkpoint (contact table out of order or out of range)");
  for (std::size_t k = 0; k < nw; ++k)
    if (s.wallPairs.i[k] >= n || (k > 0 && s.wallPairs.i[k] < s.wallPairs.i[k - 1])) r.fail("corrupt checkpoint (wall contact table)");
  for (std::size_t k = 0; k < n; ++k)
    if (!(s.radius[k] > 0.0) || !(s.invMass[k] > 0.0) || !(s.invInertia[k] > 0.0))
      r.fail("corrupt checkpoint (particle " + std::to_string(k) + " has a non-positive radius or mass)");
  return s;
}

void writeFileAtomic(const std::string& path, const std::string& data) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(path + ": cannot write (cannot create " + tmp + ")");
    f.write(data.data(), static_cast<std::streamsize>(data.size()));
    f.flush();
    if (!f) {
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename the temporary file into place");
  }
}

void writeCheckpoint(const State& s, const std::string& path) { writeFileAtomic(path, serialize(s)); }

State readCheckpoint(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    Diagnostics d;
    d.error(path, "cannot open the checkpoint");
    throw InputError(d);
  }
  std::ostringstream o;
  o << f.rdbuf();
  return deserialize(o.str(), path);
}

}  // namespace bulkshift::core
