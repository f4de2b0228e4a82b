// The tilting test's resume checkpoint: samples, snapshots and finished seeds bit for bit
// (tilt_internal.hpp, resume_io.hpp; docs/robustness.md, "Interruption and resume").
#include "../resume_io.hpp"
#include "tilt_internal.hpp"

namespace bulkshift::assess {

void writeSample(resume::Out& o, const TiltSample& s) {
  for (double v : {s.angle, s.time, s.comAlong, s.comNormal, s.kineticEnergy, s.keMaxWindow, s.movedFraction,
                   s.inMotionFraction, s.surfaceSlope, s.surfaceAngle, s.spilledFraction, s.spilledMass, s.hold})
    o.f64(v);
  o.u64(s.particles);
  o.flag(s.settled);
}

TiltSample readSample(resume::In& in) {
  TiltSample s;
  for (double* v : {&s.angle, &s.time, &s.comAlong, &s.comNormal, &s.kineticEnergy, &s.keMaxWindow, &s.movedFraction,
                    &s.inMotionFraction, &s.surfaceSlope, &s.surfaceAngle, &s.spilledFraction, &s.spilledMass, &s.hold})
    *v = in.f64();
  s.particles = in.u64();
  s.settled = in.flag();
  return s;
}

void writeSnapshot(resume::Out& o, const std::optional<TiltSnapshot>& s) {
  o.flag(s.has_value());
  if (!s) return;
  o.f64(s->angle);
  o.vec(s->x);
  o.vec(s->y);
  o.vec(s->r);
  o.vec(s->ke);
}

std::optional<TiltSnapshot> readSnapshot(resume::In& in) {
  if (!in.flag()) return std::nullopt;
  TiltSnapshot s;
  s.angle = in.f64();
  in.vec(s.x);
  in.vec(s.y);
  in.vec(s.r);
  in.vec(s.ke);
  if (s.y.size() != s.x.size() || s.r.size() != s.x.size() || s.ke.size() != s.x.size())
    in.fail("corrupt resume checkpoint (snapshot arrays of different lengths)");
  return s;
}

namespace {
void writeEstimate(resume::Out& o, const AngleEstimate& e) {
  o.flag(e.found);
  o.f64(e.angle);
  o.u64(e.index);
  o.str(e.criterion);
}
AngleEstimate readEstimate(resume::In& in) {
  AngleEstimate e;
  e.found = in.flag();
  e.angle = in.f64();
  e.index = in.u64();
  e.criterion = in.str();
  return e;
}
}  // namespace

void writeSeedResult(resume::Out& o, const TiltSeedResult& r) {
  o.u64(r.seed);
  o.u64(r.particles);
  o.f64(r.mass);
  o.f64(r.packingFraction);
  for (double v : {r.scales.dMean, r.scales.bedHeight, r.scales.bedLength, r.scales.gravity}) o.f64(v);
  o.u64(r.curve.size());
  for (const auto& s : r.curve) writeSample(o, s);
  o.u64(r.profiles.size());
  for (const auto& p : r.profiles) o.vec(p);
  o.vec(r.profileX);
  writeEstimate(o, r.angles.heapFormation);
  writeEstimate(o, r.angles.repose);
  writeEstimate(o, r.angles.surfaceAfterFailure);
  writeSnapshot(o, r.heapSnapshot);
  writeSnapshot(o, r.reposeSnapshot);
  o.f64(r.wallSeconds);
  o.u64(r.steps);
  o.flag(r.stoppedEarly);
  o.u64(r.coarseSteps);
  o.f64(r.coarseRejectedAt);
  o.f64(r.maxOverlapRatio);
  o.f64(r.maxOverlapAngle);
  o.f64(r.maxApproachSpeed);
  o.f64(r.maxApproachAngle);
  o.f64(r.fastestContactSteps);
}

TiltSeedResult readSeedResult(resume::In& in) {
  TiltSeedResult r;
  r.seed = in.u64();
  r.particles = in.u64();
  r.mass = in.f64();
  r.packingFraction = in.f64();
  for (double* v : {&r.scales.dMean, &r.scales.bedHeight, &r.scales.bedLength, &r.scales.gravity}) *v = in.f64();
  const std::size_t n = in.count(8 * 14 + 1);
  r.curve.reserve(n);
  for (std::size_t k = 0; k < n; ++k) r.curve.push_back(readSample(in));
  const std::size_t np = in.count(8);
  r.profiles.resize(np);
  for (auto& p : r.profiles) in.vec(p);
  in.vec(r.profileX);
  r.angles.heapFormation = readEstimate(in);
  r.angles.repose = readEstimate(in);
  r.angles.surfaceAfterFailure = readEstimate(in);
  r.heapSnapshot = readSnapshot(in);
  r.reposeSnapshot = readSnapshot(in);
  r.wallSeconds = in.f64();
  r.steps = in.u64();
  r.stoppedEarly = in.flag();
  r.coarseSteps = in.u64();
  r.coarseRejectedAt = in.f64();
  r.maxOverlapRatio = in.f64();
  r.maxOverlapAngle = in.f64();
  r.maxApproachSpeed = in.f64();
  r.maxApproachAngle = in.f64();
  r.fastestContactSteps = in.f64();
  return r;
}

std::uint64_t tiltFingerprint(const TiltRequest& req) {
  resume::Out o;
  const TiltProtocol& p = req.protocol;
  o.u64(p.kind == TiltProtocolKind::Continuous ? 0 : 1);
  for (double v : {p.maxAngle, p.stopAfterFailure, p.rate, p.sampleAngle, p.spinUpAngle, p.stepAngle, p.stepRate,
                   p.holdKeThreshold, p.minHold, p.maxHold, p.coarseStepAngle, p.coarseQuietShare})
    o.f64(v);
  const TiltCriteria& c = req.criteria;
  for (double v : {c.moveDisplacement, c.motionSpeed, c.heapLayers, c.sustain, c.sustainShare, c.heapComShift,
                   c.bulkFraction, c.bulkComShift, c.afterFailure, c.movedSpeed})
    o.f64(v);
  o.vec(req.seeds);
  o.flag(req.output.snapshots);
  o.u64(static_cast<std::uint64_t>(req.output.vtkFrames));
  return resume::fingerprint(req.base.document, o.b + req.base.namedFiles);  // and its material files
}

}  // namespace bulkshift::assess
