// The virtual tilting-box test: fill, tilt (continuous or step-and-relax), sample the
// observables in the box frame, detect the angles, repeat over seeds (tilt.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <atomic>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <filesystem>
#include <limits>
#include <string>

#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/assess/output_dir.hpp"
#include "bulkshift/core/output.hpp"
#include "bulkshift/core/packing.hpp"
#include "bulkshift/core/step.hpp"
#include "../resume_io.hpp"
#include "tilt_internal.hpp"
#include "../num_text.hpp"

namespace bulkshift::assess {

namespace fs = std::filesystem;
using namespace bulkshift::core;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmtDeg(double rad) { return detail::printNum(rad * kRadToDeg, "%.2f"); }

/// Box-frame transform of a pose with its sine and cosine computed once.
struct Frame {
  double c = 1.0, s = 0.0;
  Vec2 pivot{0, 0}, pivotWorld{0, 0};
  double omega = 0.0;
  Frame(const ContainerPose& p, const Vec2& pv)
      : c(std::cos(p.angle)), s(std::sin(p.angle)), pivot(pv), pivotWorld(p.pivotWorld), omega(p.angularVelocity) {}
  Vec2 toLocal(double x, double y) const {
    const double dx = x - pivotWorld.x(), dy = y - pivotWorld.y();
    return {pivot.x() + c * dx + s * dy, pivot.y() - s * dx + c * dy};
  }
  Vec2 toWorld(double qx, double qy) const {
    const double dx = qx - pivot.x(), dy = qy - pivot.y();
    return {pivotWorld.x() + c * dx - s * dy, pivotWorld.y() + s * dx + c * dy};
  }
};

/// The seeds' progress, merged: each seed's own fraction, the mean of them reported, so
/// that seeds running side by side give one steady progress line. Thread safe.
class SeedProgress {
 public:
  SeedProgress(ProgressSink& outer, std::size_t seeds) : outer_(outer), f_(seeds, 0.0) {}
  void report(std::size_t seed, double local, const std::string& stage) {
    const std::lock_guard<std::mutex> lock(mu_);
    f_[seed] = std::clamp(local, 0.0, 1.0);
    double sum = 0.0;
    for (double v : f_) sum += v;
    outer_.progress(sum / static_cast<double>(f_.size()),
                    "seed " + std::to_string(seed + 1) + "/" + std::to_string(f_.size()) + " " + stage);
  }

 private:
  ProgressSink& outer_;
  std::mutex mu_;
  std::vector<double> f_;
};

/// The user's cancel, or another seed's failure (seeds running side by side stop together).
struct Stop {
  const CancelToken& user;
  std::atomic<bool> failed{false};
  bool cancelled() const { return user.cancelled() || failed.load(std::memory_order_relaxed); }
};

class SeedRun {
 public:
  SeedRun(const Model& m, const Model& pourModel, const TiltRequest& req, std::uint64_t seed, std::size_t seedIndex,
          SeedProgress& progress, const Stop& cancel)
      : m_(m), pourModel_(pourModel), req_(req), p_(req.protocol), c_(effectiveCriteria(req)), seedIndex_(seedIndex), progress_(progress),
        cancel_(cancel), ws_(makeWorkspace(pourModel)), observer_(req.observer.get()) {
    out_.seed = seed;
  }

  /// Runs the seed from the start, or from `resumeBody` (a checkpoint() of an interrupted run
  /// of the same request) when it is not empty.
  TiltSeedResult run(const std::string& resumeBody = {}, const std::string& file = {}) {
    t0_ = std::chrono::steady_clock::now();
    if (resumeBody.empty()) {
      fill();
      setupGeometry();
      setup();
    } else {
      setupGeometry();
      restoreCheckpoint(resumeBody, file);
    }
    if (p_.kind == TiltProtocolKind::Continuous) runContinuous();
    else runSteps();
    finish();
    out_.wallSeconds = wallBefore_ + elapsed();
    out_.steps = s_.stepIndex;
    if (out_.maxApproachSpeed > 0.0) out_.fastestContactSteps = contactTimeAt(m_, out_.maxApproachSpeed) / m_.dt;
    return std::move(out_);
  }

  /// The seed's state at its last sample (the resume point; the steps since then are done
  /// again on resume), bit for bit; empty before the first sample (during the fill).
  std::string checkpoint() const {
    if (!boundary_) return {};
    const Saved& b = *boundary_;
    resume::Out o;
    o.str(serialize(b.state));
    // The result so far (the curve and what goes with it change only at a sample).
    TiltSeedResult r;
    r.seed = out_.seed;
    r.particles = out_.particles;
    r.mass = out_.mass;
    r.packingFraction = out_.packingFraction;
    r.scales = out_.scales;
    r.curve = out_.curve;
    r.profiles = out_.profiles;
    r.profileX = out_.profileX;
    r.heapSnapshot = out_.heapSnapshot;
    r.reposeSnapshot = out_.reposeSnapshot;
    r.wallSeconds = wallBefore_ + elapsed();
    r.coarseSteps = boundaryCoarseSteps_;
    r.coarseRejectedAt = boundaryCoarseRejectedAt_;
    r.maxOverlapRatio = boundaryMaxOverlap_;
    r.maxOverlapAngle = boundaryMaxOverlapAngle_;
    r.maxApproachSpeed = boundaryMaxApproach_;
    r.maxApproachAngle = boundaryMaxApproachAngle_;
    writeSeedResult(o, r);
    for (double v : {mass0_, mMean_, keScale_, com0_.x(), com0_.y(), tiltStart_, reposeAngle_}) o.f64(v);
    o.flag(reposeConfirmed_);
    o.vec(massById_);
    o.vec(inertiaById_);
    o.vec(b.refX);
    o.vec(b.refY);
    o.vec(b.keMax);
    o.vec(b.present);
    for (double v : {b.removedMass, b.removedMx, b.removedMy, b.removedInWindow, b.windowKeMax, b.angle}) o.f64(v);
    o.u64(ring_.size());
    for (const auto& [idx, snap] : ring_) {
      o.u64(idx);
      writeSnapshot(o, snap);
    }
    o.u64(static_cast<std::uint64_t>(framesWritten_));
    o.vec(frameAngles_);
    o.u64(boundaryK_);
    o.u64(boundaryN_);
    return o.b;
  }

 private:
  const Model& m_;
  const Model& pourModel_;  // m_ with a collar above the rim (see pourWorld)
  const TiltRequest& req_;
  const TiltProtocol& p_;
  const TiltCriteria c_;  ///< effectiveCriteria(req)
  std::size_t seedIndex_;
  SeedProgress& progress_;
  const Stop& cancel_;
  std::chrono::steady_clock::time_point t0_{};
  double wallBefore_ = 0.0;  // s of wall time of the interrupted runs this one resumes
  State s_;
  WorkspacePtr ws_;
  TiltSeedResult out_;

  // geometry and scales
  double x0_ = 0, x1_ = 0, y0_ = 0, y1_ = 0;
  Vec2 pivot_{0, 0};
  Vec2 g0_{0, -9.81};
  double gMag_ = 9.81;
  double dMove_ = 0.0;  ///< m: the moved threshold (movedThreshold)
  double mass0_ = 0, mMean_ = 0, keScale_ = 0;  // keScale = m_mean g d_mean
  Vec2 com0_{0, 0};
  // per id
  std::vector<double> massById_, inertiaById_, refX_, refY_, keMax_;
  std::vector<char> present_;
  // removed (spilled) material, frozen where it left
  double removedMass_ = 0, removedMx_ = 0, removedMy_ = 0, removedInWindow_ = 0;
  // window state
  double windowKeMax_ = 0;
  double angle_ = 0;             // current tilt, rad
  double tiltStart_ = 0;         // s
  int probeEvery_ = 1;
  std::size_t bins_ = 0;
  std::deque<std::pair<std::size_t, TiltSnapshot>> ring_;
  std::size_t ringSize_ = 8;
  bool reposeConfirmed_ = false;
  double reposeAngle_ = 0;
  int framesWritten_ = 0;
  std::unique_ptr<PvdSeries> pvd_, pvdWalls_;
  // the observer (null: none); frames at most every req_.frameInterval of wall time
  TiltObserver* observer_ = nullptr;
  // the resume point: the state at the last sample (see checkpoint())
  struct Saved;
  std::unique_ptr<Saved> boundary_;
  std::size_t boundaryCoarseSteps_ = 0;
  double boundaryCoarseRejectedAt_ = -1.0;
  double boundaryMaxOverlap_ = 0.0, boundaryMaxOverlapAngle_ = 0.0;
  double boundaryMaxApproach_ = 0.0, boundaryMaxApproachAngle_ = 0.0;
  std::uint64_t contK_ = 1, contN_ = 0;  // continuous: next sample index, steps since the tilt began
  std::uint64_t boundaryK_ = 1, boundaryN_ = 0;
  std::vector<double> frameAngles_;       // deg, the VTK frames written (the .pvd series)
  bool framed_ = false;
  std::chrono::steady_clock::time_point lastFrame_{};

  StepInputs inputs(double angle, double omega, bool gravityDrive) const {
    StepInputs in;
    if (gravityDrive) {
      in.pose = s_.container;
      in.gravity = rotate(g0_, -angle);
    } else {
      in.pose = s_.container;
      in.pose.angle = angle;
      in.pose.angularVelocity = omega;
      in.gravity = g0_;
    }
    return in;
  }

  void report(double local, const std::string& stage) { progress_.report(seedIndex_, local, stage); }

  void checkCancel() const {
    if (cancel_.cancelled()) throw Cancelled{};
  }

  void fill() {
    PackingSpec ps = req_.base.packing;
    ps.seed = out_.seed;
    PackingResult pr;
    try {
      pr = pourAndSettle(pourModel_, ps, s_, *ws_, {}, [&](double f, const char* stage) {
        report(0.1 * f, stage);
        return !cancel_.cancelled();
      });
    } catch (const RunError&) {
      if (cancel_.cancelled()) throw Cancelled{};
      throw;
    }
    // Continue with the real container: same segments first (the collar was appended), so
    // the wall contact history carries over; a fresh workspace rebuilds the lists.
    ws_ = makeWorkspace(m_);
    s_.forcesValid = false;
    out_.particles = pr.particles;
    out_.mass = pr.mass;
    out_.packingFraction = pr.packingFraction;
    out_.scales.bedHeight = pr.bedHeight;
  }

  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }

  /// What follows from the model and the request alone (also on resume).
  void setupGeometry() {
    const auto box = interiorBounds(m_);
    x0_ = box[0];
    x1_ = box[1];
    y0_ = box[2];
    y1_ = box[3];
    pivot_ = m_.spec.container.pivot;
    g0_ = m_.spec.gravity;
    gMag_ = g0_.norm();
    out_.scales.dMean = m_.dMean;
    out_.scales.bedLength = x1_ - x0_;
    out_.scales.gravity = gMag_;
    if (!(out_.scales.bedHeight > 0.0)) out_.scales.bedHeight = y1_ - y0_;
    // Probe (KE, spill) about every 0.1 sqrt(d/g) of simulated time.
    const double probeTime = 0.1 * std::sqrt(m_.dMean / gMag_);
    probeEvery_ = std::max(1, static_cast<int>(std::lround(probeTime / m_.dt)));
    bins_ = static_cast<std::size_t>(std::max(4.0, std::floor((x1_ - x0_) / (1.5 * m_.dMean))));
    out_.profileX.resize(bins_);
    for (std::size_t b = 0; b < bins_; ++b)
      out_.profileX[b] = x0_ + (static_cast<double>(b) + 0.5) * (x1_ - x0_) / static_cast<double>(bins_);
    dMove_ = movedThreshold(p_, c_, m_.dMean, gMag_);
    const double window = p_.kind == TiltProtocolKind::Continuous ? p_.sampleAngle : p_.stepAngle;
    ringSize_ = static_cast<std::size_t>(std::ceil(c_.sustain / window)) + 4;
    if (!req_.outDir.empty() && req_.output.vtkFrames > 0) {
      fs::create_directories(fs::path(req_.outDir) / "frames");
      const std::string stem = "tilt_seed" + std::to_string(out_.seed);
      pvd_ = std::make_unique<PvdSeries>((fs::path(req_.outDir) / (stem + ".pvd")).string());
      pvdWalls_ = std::make_unique<PvdSeries>((fs::path(req_.outDir) / (stem + "_walls.pvd")).string());
    }
  }

  /// The filled box at zero tilt: the references, the first sample.
  void setup() {
    const std::size_t n = s_.size();
    mass0_ = totalMass(s_);
    mMean_ = n ? mass0_ / static_cast<double>(n) : 0.0;
    keScale_ = mMean_ * gMag_ * m_.dMean;
    const std::size_t ids = s_.nextId;
    massById_.assign(ids, 0.0);
    inertiaById_.assign(ids, 0.0);
    refX_.assign(ids, 0.0);
    refY_.assign(ids, 0.0);
    keMax_.assign(ids, 0.0);
    present_.assign(ids, 0);
    const Frame f(s_.container, pivot_);
    Vec2 mq{0, 0};
    for (std::size_t k = 0; k < n; ++k) {
      const auto id = s_.id[k];
      massById_[id] = 1.0 / s_.invMass[k];
      inertiaById_[id] = 1.0 / s_.invInertia[k];
      present_[id] = 1;
      const Vec2 q = f.toLocal(s_.x[k], s_.y[k]);
      refX_[id] = q.x();
      refY_[id] = q.y();
      mq += massById_[id] * q;
    }
    com0_ = mass0_ > 0 ? Vec2(mq / mass0_) : mq;
    resetEnergyLedger(m_, s_, *ws_);
    tiltStart_ = s_.time;
    // The sample at zero tilt.
    windowKeMax_ = meanKeRel() / keScale_;
    sample(0.0, true);
    markResumePoint();
  }

  /// Keeps the state at this sample: an interruption before the next one resumes from here.
  void markResumePoint() {
    if (req_.checkpointPath.empty()) return;
    if (!boundary_) boundary_ = std::make_unique<Saved>();
    *boundary_ = save();
    boundaryCoarseSteps_ = out_.coarseSteps;
    boundaryCoarseRejectedAt_ = out_.coarseRejectedAt;
    boundaryMaxOverlap_ = out_.maxOverlapRatio;
    boundaryMaxOverlapAngle_ = out_.maxOverlapAngle;
    boundaryMaxApproach_ = out_.maxApproachSpeed;
    boundaryMaxApproachAngle_ = out_.maxApproachAngle;
    boundaryK_ = contK_;
    boundaryN_ = contN_;
  }

  /// The inverse of checkpoint(), after setupGeometry().
  void restoreCheckpoint(const std::string& body, const std::string& file) {
    resume::In in(body, 0, body.size(), file);
    s_ = deserialize(in.str(), file);
    const std::uint64_t seed = out_.seed;
    const std::vector<double> profileX = out_.profileX;
    out_ = readSeedResult(in);
    if (out_.seed != seed || out_.profileX != profileX) in.fail("corrupt resume checkpoint (seed " + std::to_string(seed) + ")");
    wallBefore_ = out_.wallSeconds;
    out_.wallSeconds = 0.0;
    double cx = 0, cy = 0;
    for (double* v : {&mass0_, &mMean_, &keScale_, &cx, &cy, &tiltStart_, &reposeAngle_}) *v = in.f64();
    com0_ = {cx, cy};
    reposeConfirmed_ = in.flag();
    in.vec(massById_);
    in.vec(inertiaById_);
    in.vec(refX_);
    in.vec(refY_);
    in.vec(keMax_);
    in.vec(present_);
    const std::size_t ids = s_.nextId;
    for (auto* v : {&massById_, &inertiaById_, &refX_, &refY_, &keMax_})
      if (v->size() != ids) in.fail("corrupt resume checkpoint (per-particle arrays)");
    if (present_.size() != ids) in.fail("corrupt resume checkpoint (per-particle arrays)");
    for (double* v : {&removedMass_, &removedMx_, &removedMy_, &removedInWindow_, &windowKeMax_, &angle_}) *v = in.f64();
    const std::size_t nr = in.count(9);
    ring_.clear();
    for (std::size_t k = 0; k < nr; ++k) {
      const std::size_t idx = in.u64();
      auto snap = readSnapshot(in);
      if (!snap || idx >= out_.curve.size()) in.fail("corrupt resume checkpoint (snapshot ring)");
      ring_.emplace_back(idx, std::move(*snap));
    }
    framesWritten_ = static_cast<int>(in.u64());
    in.vec(frameAngles_);
    contK_ = in.u64();
    contN_ = in.u64();
    if (in.pos != in.end) in.fail("corrupt resume checkpoint (" + std::to_string(in.end - in.pos) + " unread bytes)");
    if (out_.curve.empty() || out_.profiles.size() != out_.curve.size())
      in.fail("corrupt resume checkpoint (seed " + std::to_string(seed) + " has no curve)");
    // The VTK series so far (the .pvd files list every frame written).
    if (pvd_)
      for (std::size_t k = 0; k < frameAngles_.size(); ++k) {
        const std::string name = "tilt_seed" + std::to_string(out_.seed) + "_" + std::to_string(k) + ".vtp";
        pvd_->add(frameAngles_[k], "frames/" + name);
        pvdWalls_->add(frameAngles_[k], "frames/walls_" + name);
      }
    ws_ = makeWorkspace(m_);
    markResumePoint();
  }

  double meanKeRel() const {
    const Frame f(s_.container, pivot_);
    double e = 0.0;
    for (std::size_t k = 0; k < s_.size(); ++k) {
      const double vx = s_.vx[k] + f.omega * (s_.y[k] - f.pivotWorld.y());
      const double vy = s_.vy[k] - f.omega * (s_.x[k] - f.pivotWorld.x());
      const double w = s_.omega[k] - f.omega;
      e += 0.5 * ((vx * vx + vy * vy) / s_.invMass[k] + w * w / s_.invInertia[k]);
    }
    return s_.size() ? e / static_cast<double>(s_.size()) : 0.0;
  }

  /// Kinetic energy relative to the box per particle, tracked into the window maxima;
  /// particles clear of the walls (outside the interior by a diameter) are removed as
  /// spilled. Returns the mean KE per particle / (m_mean g d_mean).
  double probe() {
    const Frame f(s_.container, pivot_);
    const std::size_t n = s_.size();
    double e = 0.0;
    std::vector<char> rm;
    const double margin = m_.dMax;
    const double far2 = std::pow(1.5 * m_.wallRadius, 2);
    for (std::size_t k = 0; k < n; ++k) {
      const double vx = s_.vx[k] + f.omega * (s_.y[k] - f.pivotWorld.y());
      const double vy = s_.vy[k] - f.omega * (s_.x[k] - f.pivotWorld.x());
      const double w = s_.omega[k] - f.omega;
      const double ek = 0.5 * ((vx * vx + vy * vy) / s_.invMass[k] + w * w / s_.invInertia[k]);
      e += ek;
      const auto id = s_.id[k];
      keMax_[id] = std::max(keMax_[id], ek / (massById_[id] * gMag_ * m_.dMean));
      const Vec2 q = f.toLocal(s_.x[k], s_.y[k]);
      const double dxw = s_.x[k] - f.pivotWorld.x(), dyw = s_.y[k] - f.pivotWorld.y();
      if (q.x() < x0_ - margin || q.x() > x1_ + margin || q.y() < y0_ - margin || dxw * dxw + dyw * dyw > far2) {
        if (rm.empty()) rm.assign(n, 0);
        rm[k] = 1;
        removedMass_ += massById_[id];
        removedInWindow_ += massById_[id];
        removedMx_ += massById_[id] * q.x();
        removedMy_ += massById_[id] * q.y();
        present_[id] = 0;
      }
    }
    if (!rm.empty()) {
      s_.removeParticles(rm);
      invalidate(*ws_);
    }
    const double rel = n ? e / static_cast<double>(n) / keScale_ : 0.0;
    windowKeMax_ = std::max(windowKeMax_, rel);
    if (observer_) observeFrame();
    checkCancel();
    return rel;
  }

  /// The particles to the observer, if frameInterval of wall time has passed since the last
  /// frame (reads the state only: the run is the same with or without an observer).
  void observeFrame() {
    const auto now = std::chrono::steady_clock::now();
    if (framed_ && std::chrono::duration<double>(now - lastFrame_).count() < req_.frameInterval) return;
    framed_ = true;
    lastFrame_ = now;
    const Frame f(s_.container, pivot_);
    const std::size_t n = s_.size();
    TiltSnapshot snap;
    snap.angle = angle_;
    snap.x.reserve(n);
    snap.y.reserve(n);
    snap.r.reserve(n);
    snap.ke.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 q = f.toLocal(s_.x[k], s_.y[k]);
      snap.x.push_back(static_cast<float>(q.x()));
      snap.y.push_back(static_cast<float>(q.y()));
      snap.r.push_back(static_cast<float>(s_.radius[k]));
      snap.ke.push_back(static_cast<float>(keMax_[s_.id[k]]));
    }
    observer_->frame(seedIndex_, angle_, snap);
  }

  void sample(double hold, bool settled) {
    const Frame f(s_.container, pivot_);
    const std::size_t n = s_.size();
    TiltSample t;
    t.angle = angle_;
    t.time = s_.time - tiltStart_;
    Vec2 mq{removedMx_, removedMy_};
    double moved = removedInWindow_, inMotion = 0.0, ke = 0.0;
    const double dMove = dMove_;
    const double vMotion = c_.motionSpeed * std::sqrt(gMag_ * m_.dMean);
    TiltSnapshot snap;
    snap.angle = angle_;
    snap.x.reserve(n);
    snap.y.reserve(n);
    snap.r.reserve(n);
    snap.ke.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      const auto id = s_.id[k];
      const double mk = massById_[id];
      const Vec2 q = f.toLocal(s_.x[k], s_.y[k]);
      mq += mk * q;
      const double dx = q.x() - refX_[id], dy = q.y() - refY_[id];
      if (dx * dx + dy * dy > dMove * dMove) moved += mk;
      const double vx = s_.vx[k] + f.omega * (s_.y[k] - f.pivotWorld.y());
      const double vy = s_.vy[k] - f.omega * (s_.x[k] - f.pivotWorld.x());
      const double w = s_.omega[k] - f.omega;
      if (vx * vx + vy * vy > vMotion * vMotion) inMotion += mk;
      ke += 0.5 * (mk * (vx * vx + vy * vy) + inertiaById_[id] * w * w);
      snap.x.push_back(static_cast<float>(q.x()));
      snap.y.push_back(static_cast<float>(q.y()));
      snap.r.push_back(static_cast<float>(s_.radius[k]));
      snap.ke.push_back(static_cast<float>(keMax_[id]));
      refX_[id] = q.x();
      refY_[id] = q.y();
      keMax_[id] = 0.0;
    }
    const Vec2 com = mass0_ > 0 ? Vec2(mq / mass0_) : mq;
    t.comAlong = com.x() - com0_.x();
    t.comNormal = com.y() - com0_.y();
    t.kineticEnergy = ke;
    t.keMaxWindow = windowKeMax_;
    t.movedFraction = mass0_ > 0 ? moved / mass0_ : 0.0;
    t.inMotionFraction = mass0_ > 0 ? inMotion / mass0_ : 0.0;
    const auto prof = surfaceProfile(m_, s_, static_cast<int>(bins_));
    t.surfaceSlope = fitSurfaceSlope(out_.profileX, prof, x0_, x1_, y0_, out_.scales.bedHeight, m_.dMean);
    t.surfaceAngle = std::isnan(t.surfaceSlope) ? kNaN : angle_ + t.surfaceSlope;
    t.spilledMass = removedMass_;
    t.spilledFraction = mass0_ > 0 ? removedMass_ / mass0_ : 0.0;
    t.particles = n;
    t.hold = hold;
    t.settled = settled;
    out_.curve.push_back(t);
    out_.profiles.push_back(prof);
    if (observer_) observer_->sample(seedIndex_, t);
    ring_.emplace_back(out_.curve.size() - 1, std::move(snap));
    while (ring_.size() > ringSize_) ring_.pop_front();
    removedInWindow_ = 0.0;
    windowKeMax_ = 0.0;
    // Online detection: keep the snapshots at the critical angles, stop after failure.
    const TiltAngles a = detectAngles(out_.curve, c_, out_.scales, false);
    grabSnapshots(a);
    if (a.repose.found && !reposeConfirmed_) {
      reposeConfirmed_ = true;
      reposeAngle_ = a.repose.angle;
    }
    maybeFrame();
  }

  void grabSnapshots(const TiltAngles& a) {
    auto grab = [&](const AngleEstimate& e, std::optional<TiltSnapshot>& slot) {
      if (!e.found || !req_.output.snapshots) return;
      if (slot && std::fabs(slot->angle - e.angle) < 1e-12) return;
      for (const auto& [idx, snap] : ring_)
        if (idx == e.index) slot = snap;
    };
    grab(a.heapFormation, out_.heapSnapshot);
    grab(a.repose, out_.reposeSnapshot);
  }

  void maybeFrame() {
    if (!pvd_) return;
    const double every = p_.maxAngle / req_.output.vtkFrames;
    if (angle_ + 1e-12 < framesWritten_ * every) return;
    const std::string name = "tilt_seed" + std::to_string(out_.seed) + "_" + std::to_string(framesWritten_++) + ".vtp";
    const fs::path dir = fs::path(req_.outDir) / "frames";
    if (p_.kind == TiltProtocolKind::StepRelax) {
      // Gravity turns in the box frame: show the box tilted in the world instead.
      State shown = s_;
      const Frame f(s_.container, pivot_);
      ContainerPose pose = s_.container;
      pose.angle = angle_;
      const Frame g(pose, pivot_);
      for (std::size_t k = 0; k < shown.size(); ++k) {
        const Vec2 q = f.toLocal(s_.x[k], s_.y[k]);
        const Vec2 w = g.toWorld(q.x(), q.y());
        shown.x[k] = w.x();
        shown.y[k] = w.y();
      }
      writeParticlesVtp((dir / name).string(), shown, nullptr);
      writeWallsVtp((dir / ("walls_" + name)).string(), m_, pose);
    } else {
      const auto& z = coordination(*ws_);  // empty before the first step
      writeParticlesVtp((dir / name).string(), s_, z.size() == s_.size() ? &z : nullptr);
      writeWallsVtp((dir / ("walls_" + name)).string(), m_, s_.container);
    }
    // The series' "time" is the tilt angle in degrees.
    pvd_->add(angle_ * kRadToDeg, "frames/" + name);
    pvdWalls_->add(angle_ * kRadToDeg, "frames/walls_" + name);
    frameAngles_.push_back(angle_ * kRadToDeg);
  }

  bool done() const {
    if (angle_ >= p_.maxAngle - 1e-12) return true;
    return reposeConfirmed_ && p_.stopAfterFailure >= 0.0 && angle_ >= reposeAngle_ + p_.stopAfterFailure - 1e-12;
  }

  /// One DEM step of the tilt at tilt `th` (rad), keeping the largest overlap and the
  /// fastest approach.
  void advance(double th, const StepInputs& in) {
    step(m_, s_, *ws_, in);
    const StepEvents ev = lastStepEvents(m_, *ws_);
    if (ev.maxOverlapRatio > out_.maxOverlapRatio) {
      out_.maxOverlapRatio = ev.maxOverlapRatio;
      out_.maxOverlapAngle = th;
    }
    if (ev.maxApproachSpeed > out_.maxApproachSpeed) {
      out_.maxApproachSpeed = ev.maxApproachSpeed;
      out_.maxApproachAngle = th;
    }
  }

  // ---- continuous: walls turning at the rate, in the inertial frame ----
  void runContinuous() {
    const double rate = p_.rate;
    const double su = p_.spinUpAngle;
    const double alpha = su > 0.0 ? rate * rate / (2.0 * su) : 0.0;
    const double tsu = su > 0.0 ? rate / alpha : 0.0;
    auto angleAt = [&](double t) { return t < tsu ? 0.5 * alpha * t * t : su + rate * (t - tsu); };
    auto omegaAt = [&](double t) { return t < tsu ? alpha * t : rate; };
    std::uint64_t& k = contK_;  // members: a resumed run continues the count
    std::uint64_t& n = contN_;
    if (done()) {  // resumed at the last sample
      out_.stoppedEarly = angle_ < p_.maxAngle - 1e-12;
      return;
    }
    for (;;) {
      const double t = s_.time + m_.dt - tiltStart_;
      const double th = std::min(angleAt(t), p_.maxAngle);
      advance(th, inputs(th, th < p_.maxAngle ? omegaAt(t) : 0.0, false));
      angle_ = th;
      ++n;
      const bool sampleNow = angle_ >= std::min(static_cast<double>(k) * p_.sampleAngle, p_.maxAngle) - 1e-12;
      if (n % static_cast<std::uint64_t>(probeEvery_) == 0 || sampleNow) probe();
      if (sampleNow) {
        sample(0.0, true);
        ++k;
        report(0.1 + 0.9 * angle_ / p_.maxAngle, "tilt " + fmtDeg(angle_) + " deg");
        if (done()) break;
        markResumePoint();
      }
    }
    out_.stoppedEarly = angle_ < p_.maxAngle - 1e-12;
  }

  // ---- step-and-relax: gravity turned by a step in the box frame, then held ----
  /// Turns gravity (box frame) from the current tilt to `to` at stepRate, then holds until
  /// the mean KE per particle is below the threshold (after minHold) or for maxHold.
  /// Returns the hold time; `settled` tells which ended it.
  double stepTo(double to, bool& settled) {
    const double from = angle_;
    const double turnTime = (to - from) / p_.stepRate;
    const double t0 = s_.time;
    std::uint64_t n = 0;
    for (;;) {
      const double tt = s_.time + m_.dt - t0;
      const double th = tt >= turnTime ? to : from + (to - from) * tt / turnTime;
      advance(th, inputs(th, 0.0, true));
      angle_ = th;
      ++n;
      if (n % probeEvery_ == 0) probe();
      if (tt >= turnTime) break;
    }
    angle_ = to;
    const double h0 = s_.time;
    settled = false;
    for (n = 0;; ++n) {
      advance(to, inputs(to, 0.0, true));
      if ((n + 1) % probeEvery_ == 0) {
        const double rel = probe();
        const double held = s_.time - h0;
        if (held >= p_.minHold && rel < p_.holdKeThreshold) {
          settled = true;
          break;
        }
        if (held >= p_.maxHold) break;
      }
    }
    probe();
    return s_.time - h0;
  }

  /// Mass fraction that moved more than moveDisplacement d_mean (box frame) since the last
  /// sample, spilled particles included (as sample() counts it).
  double movedSinceSample() const {
    const Frame f(s_.container, pivot_);
    const double dMove = dMove_;
    double moved = removedInWindow_;
    for (std::size_t k = 0; k < s_.size(); ++k) {
      const auto id = s_.id[k];
      const Vec2 q = f.toLocal(s_.x[k], s_.y[k]);
      const double dx = q.x() - refX_[id], dy = q.y() - refY_[id];
      if (dx * dx + dy * dy > dMove * dMove) moved += massById_[id];
    }
    return mass0_ > 0 ? moved / mass0_ : 0.0;
  }

  /// What a rejected coarse step restores.
  struct Saved {
    State state;
    std::vector<double> refX, refY, keMax;
    std::vector<char> present;
    double removedMass, removedMx, removedMy, removedInWindow, windowKeMax, angle;
  };
  Saved save() const {
    return {s_, refX_, refY_, keMax_, present_, removedMass_, removedMx_, removedMy_, removedInWindow_, windowKeMax_, angle_};
  }
  void restore(Saved&& v) {
    s_ = std::move(v.state);
    refX_ = std::move(v.refX);
    refY_ = std::move(v.refY);
    keMax_ = std::move(v.keMax);
    present_ = std::move(v.present);
    removedMass_ = v.removedMass;
    removedMx_ = v.removedMx;
    removedMy_ = v.removedMy;
    removedInWindow_ = v.removedInWindow;
    windowKeMax_ = v.windowKeMax;
    angle_ = v.angle;
    invalidate(*ws_);
  }

  void runSteps() {
    const double fine = p_.stepAngle;
    // Tilts on the grid k x stepAngle (rounded, so that coarse steps land on it too).
    auto gridAfter = [&](double a, double by) {
      return std::min(std::round((a + by) / fine) * fine, p_.maxAngle);
    };
    bool coarse = p_.coarseStepAngle > 0.0 && out_.coarseRejectedAt < 0.0;  // (a resumed run: as it was)
    if (done()) {  // resumed at the last sample
      out_.stoppedEarly = angle_ < p_.maxAngle - 1e-12;
      return;
    }
    const double quiet = p_.coarseQuietShare * c_.heapLayers * m_.dMean / out_.scales.bedHeight;
    for (;;) {
      bool settled = false;
      double hold = 0.0;
      if (coarse && gridAfter(angle_, p_.coarseStepAngle) > gridAfter(angle_, fine)) {
        Saved before = save();
        hold = stepTo(gridAfter(angle_, p_.coarseStepAngle), settled);
        if (movedSinceSample() < quiet && removedInWindow_ == 0.0 && settled) {
          ++out_.coarseSteps;
        } else {
          restore(std::move(before));
          coarse = false;
          out_.coarseRejectedAt = angle_;
          continue;
        }
      } else {
        hold = stepTo(gridAfter(angle_, fine), settled);
      }
      sample(hold, settled);
      report(0.1 + 0.9 * angle_ / p_.maxAngle, "step " + fmtDeg(angle_) + " deg");
      if (done()) break;
      markResumePoint();
    }
    out_.stoppedEarly = angle_ < p_.maxAngle - 1e-12;
  }

  void finish() {
    out_.angles = detectAngles(out_.curve, c_, out_.scales, true);
    grabSnapshots(out_.angles);
  }
};

/// The world for the pour: the container with a collar, two vertical walls continuing the
/// interior's sides above its top by half its height, appended after the real walls. The
/// IMSBC fill is struck off level with the rim; without the collar the surplus poured above
/// the rim would spill over the edges and fall for ever (and the pour never settles).
WorldSpec pourWorld(const WorldSpec& w, const Model& real) {
  WorldSpec p = w;
  const auto b = interiorBounds(real);
  const double up = 0.5 * (b[3] - b[2]);
  p.container.walls.push_back(Polyline{{{b[0], b[3]}, {b[0], b[3] + up}}, false, "pour collar left"});
  p.container.walls.push_back(Polyline{{{b[1], b[3]}, {b[1], b[3] + up}}, false, "pour collar right"});
  if (p.container.interior.empty())
    p.container.interior = {{b[0], b[2]}, {b[1], b[2]}, {b[1], b[3]}, {b[0], b[3]}};
  return p;
}

void validate(const TiltRequest& r) {
  Diagnostics d;
  const auto& p = r.protocol;
  auto pos = [&](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) d.error(name, "expected a number > 0, got " + std::to_string(v));
  };
  pos(p.maxAngle, "/tilt/max_angle_deg");
  if (p.maxAngle >= kPi / 2.0) d.error("/tilt/max_angle_deg", "expected an angle < 90 deg");
  if (p.kind == TiltProtocolKind::Continuous) {
    pos(p.rate, "/tilt/rate_deg_per_s");
    pos(p.sampleAngle, "/tilt/sample_deg");
  } else {
    pos(p.stepAngle, "/tilt/step_deg");
    pos(p.stepRate, "/tilt/step_rate_deg_per_s");
    pos(p.maxHold, "/tilt/max_hold_s");
  }
  if (r.seeds.empty()) d.error("/tilt/seeds", "expected at least one seed");
  if (d.hasErrors()) throw InputError(d);
}

/// The checkpoint body: per seed a tag (0: not started, 1: finished, 2: interrupted) and
/// its finished result or SeedRun::checkpoint().
void writeTiltCheckpoint(const std::string& path, std::uint64_t fingerprint,
                         const std::vector<std::optional<TiltSeedResult>>& done, const std::vector<std::string>& partial) {
  resume::Out o;
  o.u64(done.size());
  for (std::size_t k = 0; k < done.size(); ++k) {
    if (done[k]) {
      o.u64(1);
      writeSeedResult(o, *done[k]);
    } else if (!partial[k].empty()) {
      o.u64(2);
      o.str(partial[k]);
    } else {
      o.u64(0);
    }
  }
  resume::write(path, "tilt", fingerprint, o.b);
}

void readTiltCheckpoint(const std::string& path, std::uint64_t fingerprint, const TiltRequest& req,
                        std::vector<std::optional<TiltSeedResult>>& done, std::vector<std::string>& partial) {
  const std::string body = resume::read(path, "tilt", fingerprint);
  resume::In in(body, 0, body.size(), path);
  if (in.u64() != done.size()) in.fail("corrupt resume checkpoint (number of seeds)");
  for (std::size_t k = 0; k < done.size(); ++k) {
    const std::uint64_t tag = in.u64();
    if (tag == 1) {
      done[k] = readSeedResult(in);
      if (done[k]->seed != req.seeds[k]) in.fail("corrupt resume checkpoint (seed " + std::to_string(k) + ")");
    } else if (tag == 2) {
      partial[k] = in.str();
    } else if (tag != 0) {
      in.fail("corrupt resume checkpoint (seed tag)");
    }
  }
  if (in.pos != in.end) in.fail("corrupt resume checkpoint (unread bytes)");
}

}  // namespace

TiltResult runTilt(const TiltRequest& req, ProgressSink& progress, const CancelToken& cancel) {
  validate(req);
  Diagnostics warn;
  const auto model = compile(req.base.world, &warn);
  const auto pourModel = compile(pourWorld(req.base.world, *model));
  TiltResult r;
  r.protocol = req.protocol;
  r.criteria = effectiveCriteria(req);
  r.material = req.base.world.materials.at(0);
  r.wallMaterial = req.base.world.materials.size() > 1 ? req.base.world.materials[1] : r.material;
  r.caseFile = req.base.source;
  r.caseDocument = req.base.document;
  r.timeStep = model->dt;
  r.contactTime = model->timeStep.contactTime;
  r.impactSpeed = model->spec.solver.impactSpeed;
  for (const auto& sg : model->segments) r.wallSegments.push_back({sg.a.x(), sg.a.y(), sg.b.x(), sg.b.y()});
  // Said at once (a warned-about case may fail long before it has a result), and kept in it.
  for (const auto& w : warn.items) {
    r.warnings.push_back(w.path + ": " + w.message);
    progress.warning(r.warnings.back());
  }
  if (auto w = windowSpeedWarning(req.protocol, req.criteria, model->dMean, model->spec.gravity.norm())) {
    r.warnings.push_back(*w);
    progress.warning(r.warnings.back());
  }
  prepareOutputDir(req.outDir, progress);
  // Seeds run side by side, one thread each, when there are threads to spare: the DEM is
  // bit-identical for any thread count, so this only changes the wall time. Otherwise one
  // seed at a time with all the threads.
  const std::size_t nSeeds = req.seeds.size();
  const int threads = std::max(1, req.base.world.solver.threads);
  const std::size_t workers = std::min<std::size_t>(nSeeds, static_cast<std::size_t>(threads));
  std::shared_ptr<const Model> runModel = model, runPour = pourModel;
  if (workers > 1) {
    WorldSpec one = req.base.world;
    one.solver.threads = 1;
    runModel = compile(one);
    runPour = compile(pourWorld(one, *runModel));
  }
  SeedProgress seedProgress(progress, nSeeds);
  Stop stop{cancel};
  std::vector<std::optional<TiltSeedResult>> done(nSeeds);
  std::vector<std::string> partial(nSeeds);  // unfinished seeds' checkpoints (SeedRun::checkpoint)
  std::vector<std::exception_ptr> errors(nSeeds);
  const std::uint64_t fingerprint = tiltFingerprint(req);
  if (!req.resumeFrom.empty()) readTiltCheckpoint(req.resumeFrom, fingerprint, req, done, partial);
  for (std::size_t k = 0; k < nSeeds; ++k)
    if (done[k]) seedProgress.report(k, 1.0, "done (resumed)");
  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < nSeeds; ++k)
    if (!done[k]) todo.push_back(k);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t t; (t = next.fetch_add(1)) < todo.size();) {
      const std::size_t k = todo[t];
      if (stop.cancelled()) return;
      std::optional<SeedRun> run;
      try {
        run.emplace(*runModel, *runPour, req, req.seeds[k], k, seedProgress, stop);
        done[k] = run->run(partial[k], req.resumeFrom);
      } catch (const Cancelled&) {
        if (run) {
          std::string c = run->checkpoint();
          if (!c.empty()) partial[k] = std::move(c);  // else: still filling; an earlier checkpoint stays
        }
        return;
      } catch (...) {
        errors[k] = std::current_exception();
        stop.failed = true;
        return;
      }
    }
  };
  const std::size_t poolSize = std::min(workers, todo.size());
  if (poolSize > 1) {
    std::vector<std::thread> pool;
    for (std::size_t w = 0; w < poolSize; ++w) pool.emplace_back(work);
    for (auto& t : pool) t.join();
  } else {
    work();
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  std::size_t finished = 0;
  for (auto& d : done)
    if (d) ++finished;
  if (finished < nSeeds) {  // cancelled: keep what finished, and the checkpoint
    if (!req.checkpointPath.empty()) writeTiltCheckpoint(req.checkpointPath, fingerprint, done, partial);
    for (auto& d : done)
      if (d) r.seeds.push_back(std::move(*d));
    if (!req.outDir.empty() && !r.seeds.empty()) {
      r.complete = false;
      summarizeTilt(r);
      writeTiltOutputs(r, req.outDir);
    } else if (!req.outDir.empty()) {
      // No seed finished: nothing of this run to write, and a result.json already there is an
      // earlier run's (perhaps "complete": true, of another case) beside this run's checkpoint.
      std::error_code ec;
      const fs::path old = fs::path(req.outDir) / "result.json";
      if (fs::exists(old, ec) && fs::remove(old, ec))
        progress.warning(old.string() + ": removed, an earlier run's (this run was cancelled before any seed finished)");
    }
    throw Cancelled{};
  }
  for (auto& d : done) r.seeds.push_back(std::move(*d));
  const double limit = model->spec.solver.overlapWarning;
  for (const auto& s : r.seeds) {
    if (s.maxApproachSpeed > 0.0 && s.fastestContactSteps < core::kSafeContactTimeFraction) {
      r.warnings.push_back("seed " + std::to_string(s.seed) + ": " +
                           detail::approachWarningText(s.maxApproachSpeed,
                                                       "at a tilt of " + detail::printNum(s.maxApproachAngle * kRadToDeg, "%.4g") + " deg",
                                                       s.fastestContactSteps, core::kSafeContactTimeFraction,
                                                       model->spec.solver.impactSpeed));
      progress.warning(r.warnings.back());
    }
    if (s.maxOverlapRatio > limit) {
      r.warnings.push_back("seed " + std::to_string(s.seed) + ": " +
                           detail::overlapWarningText(s.maxOverlapRatio,
                                                      "at a tilt of " + detail::printNum(s.maxOverlapAngle * kRadToDeg, "%.4g") + " deg",
                                                      limit));
      progress.warning(r.warnings.back());
    }
  }
  summarizeTilt(r);
  if (!req.outDir.empty()) writeTiltOutputs(r, req.outDir);
  // Complete: a checkpoint left from an interrupted run is spent.
  std::error_code ec;
  if (!req.checkpointPath.empty()) fs::remove(req.checkpointPath, ec);
  if (!req.resumeFrom.empty()) fs::remove(req.resumeFrom, ec);
  progress.progress(1.0, "done");
  return r;
}

}  // namespace bulkshift::assess
