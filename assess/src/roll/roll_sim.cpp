// The roll equation (eq. (2) of the seed) with frozen or granular cargo, in lock step with
// the DEM, and its energy ledger (roll.hpp, docs/roll.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "bulkshift/assess/roll.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "../wall_interval.hpp"

namespace bulkshift::assess {

using namespace bulkshift::core;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

// ---- small pieces --------------------------------------------------------------------------

double Excitation::momentAmplitude() const {
  const double k = omega * omega / gravity;
  return displacement * gravity * gm * r * amplitude * k;
}

double Excitation::moment(double t) const {
  if (amplitude == 0.0 || omega == 0.0) return 0.0;
  const double ramp = rampTime > 0.0 ? std::min(1.0, t / rampTime) : 1.0;
  return ramp * momentAmplitude() * std::cos(omega * t + phase);
}

void PrescribedRoll::envelope(double t, double& e, double& e1, double& e2) const {
  e = amplitude;
  e1 = e2 = 0.0;
  if (rampTime > 0.0 && t < rampTime) {
    const double u = std::max(0.0, t / rampTime);
    e = amplitude * u * u * (3.0 - 2.0 * u);
    e1 = amplitude * 6.0 * u * (1.0 - u) / rampTime;
    e2 = amplitude * (6.0 - 12.0 * u) / (rampTime * rampTime);
  } else if (growthPerPeriod > 0.0) {
    const double rate = growthPerPeriod * omega / (2.0 * kPi);  // rad/s
    e += rate * (t - std::max(rampTime, 0.0));
    e1 = rate;
  }
}

void PrescribedRoll::at(double t, double& phi, double& rate, double& accel) const {
  double e, e1, e2;
  envelope(t, e, e1, e2);
  const double s = std::sin(omega * t), c = std::cos(omega * t);
  phi = e * s;
  rate = e1 * s + e * omega * c;
  accel = e2 * s + 2.0 * e1 * omega * c - e * omega * omega * s;
}

double RigidCargo::weightMoment(double phi, double g) const {
  // Weight (0, -m g) at the heeled CoM R(phi) c: moment = x * (-m g).
  const double x = std::cos(phi) * com.x() - std::sin(phi) * com.y();
  return -mass * g * x;
}

double RigidCargo::potential(double phi, double g) const {
  const double y = std::sin(phi) * com.x() + std::cos(phi) * com.y();
  return mass * g * (y - com.y());
}

double linearStiffness(const RestoringMoment& m, double phi) {
  const double h = 1e-4;
  return (m(phi + h) - m(phi - h)) / (2.0 * h);
}

double dampingFromRatio(double zeta, double stiffness, double totalInertia) {
  return 2.0 * zeta * std::sqrt(std::max(0.0, stiffness * totalInertia));
}

// ---- potential table -----------------------------------------------------------------------

namespace {
// 5-point Gauss-Legendre on [a, b].
double gauss5(const RestoringMoment& m, double a, double b) {
  static const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640, 0.9061798459386640};
  static const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
                              0.2369268850561891};
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double s = 0.0;
  for (int k = 0; k < 5; ++k) s += w[k] * m(c + h * x[k]);
  return s * h;
}
}  // namespace

PotentialTable::PotentialTable(RestoringMoment m, double range, double step) : m_(std::move(m)) {
  const int half = std::max(1, static_cast<int>(std::ceil(range / step)));
  step_ = step;
  range_ = half * step;
  const int n = 2 * half + 1;
  v_.assign(n, 0.0);
  d_.assign(n, 0.0);
  for (int k = 0; k < n; ++k) d_[k] = m_(-range_ + k * step_);
  for (int k = half + 1; k < n; ++k) v_[k] = v_[k - 1] + gauss5(m_, (k - 1 - half) * step_, (k - half) * step_);
  for (int k = half - 1; k >= 0; --k) v_[k] = v_[k + 1] - gauss5(m_, (k - half) * step_, (k + 1 - half) * step_);
}

double PotentialTable::integrate(double a, double b) const {
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(b - a) / step_)));
  double s = 0.0;
  for (int k = 0; k < n; ++k) s += gauss5(m_, a + (b - a) * k / n, a + (b - a) * (k + 1) / n);
  return s;
}

double PotentialTable::operator()(double phi) const {
  if (!m_) return 0.0;
  if (phi >= range_) return v_.back() + integrate(range_, phi);
  if (phi <= -range_) return v_.front() - integrate(phi, -range_);
  const double u = (phi + range_) / step_;
  const int k = std::min(static_cast<int>(v_.size()) - 2, static_cast<int>(std::floor(u)));
  const double t = u - k;
  const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t), h01 = t * t * (3 - 2 * t),
               h11 = t * t * (t - 1);
  return h00 * v_[k] + h10 * step_ * d_[k] + h01 * v_[k + 1] + h11 * step_ * d_[k + 1];
}

// ---- granular cargo ------------------------------------------------------------------------

void GranularCargo::fill(const WorldSpec& world, const PackingSpec& ps, double targetMass, double length,
                         ProgressSink& progress, const CancelToken& cancel) {
  Diagnostics warnings;
  model = compile(world, &warnings);
  for (const auto& w : warnings.items) progress.warning(w.path.empty() ? w.message : w.path + ": " + w.message);
  state = State{};
  ws = makeWorkspace(*model);
  ContainerPose pose;  // upright, the world origin at O (= the pivot)
  try {
    packing = pourAndSettle(*model, ps, state, *ws, pose, [&](double f, const char* stage) {
      progress.progress(f, std::string("fill: ") + stage);
      return !cancel.cancelled();
    });
  } catch (const RunError&) {
    if (cancel.cancelled()) throw Cancelled{};
    throw;
  }
  const double m2d = totalMass(state);
  if (!(m2d > 0.0)) throw RunError("the hold holds no particle after the fill");
  const double thickness = model->spec.particles.inertia == Inertia::Disc ? model->discThickness : model->dMean;
  scale = targetMass > 0.0 ? targetMass / m2d : length / thickness;
  motionSpeed = 0.05 * std::sqrt(model->spec.gravity.norm() * model->dMean);
}

Vec2 GranularCargo::comHull() const {
  const Vec2 c = centreOfMass(state);  // world, origin at O
  return rotate(c - state.container.pivotWorld, -state.container.angle);
}

RigidCargo GranularCargo::rigidEquivalent() const {
  RigidCargo r;
  double m = 0.0, j = 0.0;
  Vec2 mc{0, 0};
  for (std::size_t k = 0; k < state.size(); ++k) {
    const double mk = 1.0 / state.invMass[k];
    const Vec2 q = rotate(Vec2(state.x[k], state.y[k]) - state.container.pivotWorld, -state.container.angle);
    m += mk;
    mc += mk * q;
    j += mk * q.squaredNorm() + 1.0 / state.invInertia[k];
  }
  r.mass = scale * m;
  r.com = m > 0 ? Vec2(mc / m) : mc;
  r.inertia = scale * j;
  return r;
}

// ---- the integrator ------------------------------------------------------------------------

namespace {

/// Cargo energies of the DEM slice (unscaled): kinetic, potential (world), elastic.
struct DemEnergy {
  double kinetic = 0, potential = 0, elastic = 0, dissipated = 0;
};
DemEnergy demEnergy(const GranularCargo& g) {
  const Energies e = energies(*g.model, g.state, *g.ws);
  return {e.kinetic, e.potential, e.elastic, e.dissipated};
}

double movingFraction(const GranularCargo& g) {
  const State& s = g.state;
  const double w = s.container.angularVelocity;
  const Vec2 p = s.container.pivotWorld;
  double moving = 0.0, total = 0.0;
  const double v2 = g.motionSpeed * g.motionSpeed;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double mk = 1.0 / s.invMass[k];
    const double vx = s.vx[k] + w * (s.y[k] - p.y()), vy = s.vy[k] - w * (s.x[k] - p.x());
    total += mk;
    if (vx * vx + vy * vy > v2) moving += mk;
  }
  return total > 0 ? moving / total : 0.0;
}

}  // namespace

RollSeries simulateRoll(const HullRoll& hull, const Excitation& wave, const RigidCargo& frozenIn, GranularCargo* granular,
                        const RollRunSettings& set, ProgressSink& progress, const CancelToken& cancel, double g) {
  if (!hull.restoring) throw std::invalid_argument("simulateRoll: no restoring moment");
  // A prescribed roll drives the hold; the hull equation is not solved.
  const PrescribedRoll& drive = set.prescribed;
  const bool driven = drive.active();
  if (driven && !granular) throw std::invalid_argument("simulateRoll: a prescribed roll needs the granular cargo");
  RollSeries out;
  out.granular = granular != nullptr;
  RollCheckpoint* const ckpt = set.checkpoint;
  const bool resuming = ckpt && ckpt->valid;
  // The cargo body of the initial packing (a resumed run: as the interrupted run had it).
  const RigidCargo cargo = resuming ? ckpt->series.cargo : granular ? granular->rigidEquivalent() : frozenIn;
  out.cargo = cargo;
  // Inertia the hull equation carries: the cargo's only when frozen (the DEM carries its own).
  const double itHull = hull.inertia + hull.addedInertia + (granular ? 0.0 : cargo.inertia);
  const double itAll = hull.inertia + hull.addedInertia + cargo.inertia;
  out.totalInertia = itAll;
  if (!(itHull > 0.0)) throw std::invalid_argument("simulateRoll: the roll inertia must be > 0");
  const double S = granular ? granular->scale : 0.0;

  // Time step.
  double dt = set.timeStep;
  const RestoringMoment totalIntact = [&](double p) { return hull.restoring(p) - cargo.weightMoment(p, g); };
  if (granular) {
    dt = granular->model->dt;
  } else if (!(dt > 0.0)) {
    const double k = linearStiffness(totalIntact);
    double period = k > 0 ? 2.0 * kPi * std::sqrt(itAll / k) : 1.0;
    if (wave.omega > 0) period = std::min(period, 2.0 * kPi / wave.omega);
    dt = period / 2000.0;
  }
  out.timeStep = dt;

  // Potentials: hull (tabulated from M_R), frozen cargo (closed form).
  const double tableRange = std::max(kPi, set.limitAngle * 1.2);
  const PotentialTable vHull(hull.restoring, tableRange, 0.25 * kDegToRad);
  auto cargoMomentFrozen = [&](double p) { return cargo.weightMoment(p, g); };

  const double limit = driven ? 0.0 : set.limitAngle;
  auto energyMargin = [&](double phi, double rate, const Vec2& comNow) -> double {
    if (!(limit > 0.0)) return kNaN;
    // V_eff about the current cargo configuration: hull + cargo weight at its CoM now.
    RigidCargo now = cargo;
    now.com = comNow;
    const double dir = rate != 0.0 ? (rate > 0 ? 1.0 : -1.0) : (phi >= 0 ? 1.0 : -1.0);
    const double pv = dir * limit;
    const double vv = vHull(pv) + now.potential(pv, g);
    const double vp = vHull(phi) + now.potential(phi, g);
    const double barrier = vv - (vHull(0.0) + now.potential(0.0, g));
    if (!(barrier > 0.0)) return -1.0;
    return (vv - vp - 0.5 * itAll * rate * rate) / barrier;
  };

  // State.
  double t = 0.0, phi = set.phi0, w = set.rate0;
  double aDrive = 0.0;
  if (driven) drive.at(0.0, phi, w, aDrive);
  DemEnergy e0;
  double cargoMoment = 0.0;
  ContainerPose pose;
  StepInputs in;
  if (resuming) {
    // Continue: the DEM state is the one saved with the checkpoint (nothing to prepare).
    in.gravity = Vec2(0.0, -g);
    in.pose = ckpt->pose;
    e0 = {ckpt->e0Kinetic, ckpt->e0Potential, ckpt->e0Elastic, ckpt->e0Dissipated};
  } else if (granular) {
    pose = granular->state.container;
    pose.angle = phi;
    pose.angularVelocity = w;
    in.gravity = Vec2(0.0, -g);
    in.pose = pose;
    if (!granular->state.forcesValid || granular->state.container.angle != phi || granular->state.container.angularVelocity != w) {
      // The packing was settled upright; an initial heel or rate moves it rigidly.
      if (phi != 0.0 || w != 0.0) {
        State& s = granular->state;
        const ContainerPose old = s.container;
        for (std::size_t k = 0; k < s.size(); ++k) {
          const Vec2 q = old.toLocal({s.x[k], s.y[k]}, granular->model->spec.container.pivot);
          const Vec2 x = pose.toWorld(q, granular->model->spec.container.pivot);
          s.x[k] = x.x();
          s.y[k] = x.y();
          const Vec2 v = pose.pointVelocity(x);
          s.vx[k] = v.x();
          s.vy[k] = v.y();
          s.omega[k] = w;
        }
        invalidate(*granular->ws);
      }
      prepare(*granular->model, granular->state, *granular->ws, in);
    }
    resetEnergyLedger(*granular->model, granular->state, *granular->ws);
    e0 = demEnergy(*granular);
    cargoMoment = S * wallLoads(*granular->ws).totalMoment;
  } else {
    cargoMoment = cargoMomentFrozen(phi);
  }
  auto damping = [&](double rate) { return -hull.b1 * rate - hull.b2 * rate * std::abs(rate); };
  // Driven: the drive's moment on the cargo (-M_cargo) stands in the wave's place, and no
  // damping or restoring moment acts (the hull's dynamics are not solved).
  double mWave = driven ? -cargoMoment : wave.moment(t), mDamp = driven ? 0.0 : damping(w),
         mRest = driven ? 0.0 : hull.restoring(phi);
  double a = resuming ? 0.0 : driven ? aDrive : (mWave + mDamp - mRest + cargoMoment) / itHull;

  const double hullE0 = 0.5 * itHull * w * w + vHull(phi) + (granular ? 0.0 : cargo.potential(phi, g));
  double waveWork = 0.0, waveGross = 0.0, dampDiss = 0.0, couplingWork = 0.0;
  // Energy above upright rest at the start (hull and cargo as one rigid body); driven: the
  // ledger counts from the start, everything after it comes through the drive.
  const double input0 =
      driven ? 0.0 : std::abs(0.5 * itAll * w * w + vHull(phi) - vHull(0.0) + cargo.potential(phi, g));
  out.energyInput = input0;
  out.minEnergyMargin = limit > 0 ? std::numeric_limits<double>::infinity() : kNaN;
  std::uint64_t first = 1;  // the first step to do
  // What the loop carries from step to step (RollCheckpoint::loop(), the same order).
  auto loopVars = [&] {
    return std::tie(t, phi, w, a, mWave, mDamp, mRest, cargoMoment, waveWork, waveGross, dampDiss, couplingWork);
  };
  if (resuming) {
    loopVars() = ckpt->loop();
    out = ckpt->series;
    first = ckpt->step + 1;
  }

  RollObserver* const observer = set.observer.get();
  auto record = [&] {
    RollSample r;
    r.t = t;
    r.phi = phi;
    r.rate = w;
    r.accel = a;
    r.waveMoment = mWave;
    r.dampingMoment = mDamp;
    r.restoringMoment = mRest;
    r.cargoMoment = cargoMoment;
    const double hullE = 0.5 * itHull * w * w + vHull(phi) + (granular ? 0.0 : cargo.potential(phi, g));
    r.hullEnergy = driven ? 0.0 : hullE - hullE0;
    r.waveWork = waveWork;
    r.dampingDissipation = dampDiss;
    if (granular) {
      const Vec2 com = granular->comHull();
      r.cargoCom = com;
      RigidCargo now = cargo;
      now.com = com;
      r.cargoWeightMoment = now.weightMoment(phi, g);
      r.cargoImpactMoment = cargoMoment - r.cargoWeightMoment + cargo.inertia * a;
      r.movingFraction = movingFraction(*granular);
      const DemEnergy e = demEnergy(*granular);
      r.cargoEnergy = S * ((e.kinetic - e0.kinetic) + (e.potential - e0.potential) + (e.elastic - e0.elastic));
      r.contactDissipation = S * (e.dissipated - e0.dissipated);
    } else {
      r.cargoCom = cargo.com;
      r.cargoWeightMoment = cargoMoment;
      r.cargoImpactMoment = 0.0;
    }
    r.residual = r.hullEnergy + r.cargoEnergy + r.dampingDissipation + r.contactDissipation - r.waveWork;
    r.energyMargin = energyMargin(phi, w, r.cargoCom);
    out.maxAbsResidual = std::max(out.maxAbsResidual, std::abs(r.residual));
    if (limit > 0 && std::isfinite(r.energyMargin)) {
      out.minEnergyMargin = std::min(out.minEnergyMargin, r.energyMargin);
      if (r.energyMargin < 0 && out.energyMarginNegativeTime < 0) out.energyMarginNegativeTime = t;
    }
    out.samples.push_back(r);
    if (observer) observer->sample(r.t, r.phi, r);
  };
  // Live frames for the observer (reads the state only), at most every frameInterval s of wall time.
  bool framed = false;
  std::chrono::steady_clock::time_point lastFrame{};
  auto observeFrame = [&] {
    const auto now = std::chrono::steady_clock::now();
    if (framed && std::chrono::duration<double>(now - lastFrame).count() < set.frameInterval) return;
    framed = true;
    lastFrame = now;
    RollFrame f;
    f.t = t;
    f.phi = phi;
    if (granular) {
      const State& s = granular->state;
      const Vec2 pv = granular->model->spec.container.pivot;
      const double wr = s.container.angularVelocity;
      const Vec2 p = s.container.pivotWorld;
      const double keScale = g * granular->model->dMean;
      f.motionSpeed = keScale > 0 ? granular->motionSpeed / std::sqrt(keScale) : 0.0;
      f.x.reserve(s.size());
      f.y.reserve(s.size());
      f.r.reserve(s.size());
      f.ke.reserve(s.size());
      for (std::size_t k = 0; k < s.size(); ++k) {
        const Vec2 q = s.container.toLocal({s.x[k], s.y[k]}, pv);
        const double vx = s.vx[k] + wr * (s.y[k] - p.y()), vy = s.vy[k] - wr * (s.x[k] - p.x());
        f.x.push_back(static_cast<float>(q.x()));
        f.y.push_back(static_cast<float>(q.y()));
        f.r.push_back(static_cast<float>(s.radius[k]));
        f.ke.push_back(static_cast<float>(keScale > 0 ? 0.5 * (vx * vx + vy * vy) / keScale : 0.0));
      }
    }
    observer->frame(phi, f);
  };

  if (!resuming) record();
  if (observer) observeFrame();
  const std::uint64_t nSteps = static_cast<std::uint64_t>(std::ceil(set.duration / dt - 1e-9));
  // At most the whole run (an interval of 1e30 s would overflow the conversion).
  const std::uint64_t sampleEvery = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(std::min(set.sampleInterval / dt, static_cast<double>(nSteps) + 1.0))));
  // Periodic checkpoints: due by the wall clock, taken at a progress check.
  const bool autosave = set.autosave && set.autosaveInterval > 0.0;
  detail::WallInterval save(autosave ? set.autosaveInterval : 0.0);
  const std::uint64_t reportEvery = std::max<std::uint64_t>(1, std::min<std::uint64_t>(sampleEvery * 10, 20000));
  const bool trial = set.stopBelowContactSteps > 0.0;
  const char* const stage = driven  ? (trial ? "roll (prescribed, trial step)" : "roll (prescribed)")
                            : granular ? (trial ? "roll (granular, trial step)" : "roll (granular)")
                                       : "roll (frozen)";
  if (!resuming) out.maxAbsRoll = std::abs(phi);
  for (std::uint64_t n = first; n <= nSteps; ++n) {
    const double t1 = static_cast<double>(n) * dt;
    const double wHalf = w + 0.5 * dt * a;
    double phi1 = phi + dt * wHalf;
    double wPred = wHalf + 0.5 * dt * a;
    if (driven) drive.at(t1, phi1, wPred, aDrive);  // the hold's pose and rate, exact
    double cm1;
    if (granular) {
      in.pose.angle = phi1;
      in.pose.angularVelocity = wPred;
      step(*granular->model, granular->state, *granular->ws, in);
      cm1 = S * wallLoads(*granular->ws).totalMoment;
      const StepEvents ev = lastStepEvents(*granular->model, *granular->ws);
      if (ev.maxOverlapRatio > out.maxOverlapRatio) {
        out.maxOverlapRatio = ev.maxOverlapRatio;
        out.maxOverlapTime = t1;
      }
      if (ev.maxApproachSpeed > out.maxApproachSpeed) {
        out.maxApproachSpeed = ev.maxApproachSpeed;
        out.maxApproachTime = t1;
        // The guard is monotone in the speed: a new fastest approach is the only one to test.
        if (set.stopBelowContactSteps > 0.0 &&
            contactTimeAt(*granular->model, ev.maxApproachSpeed) / dt < set.stopBelowContactSteps)
          out.approachStop = true;
      }
    } else {
      cm1 = cargoMomentFrozen(phi1);
    }
    double mw1, md1, mr1, a1, w1;
    if (driven) {
      mw1 = -cm1;
      md1 = mr1 = 0.0;
      a1 = aDrive;
      w1 = wPred;
    } else {
      mw1 = wave.moment(t1);
      md1 = damping(wPred);
      mr1 = hull.restoring(phi1);
      a1 = (mw1 + md1 - mr1 + cm1) / itHull;
      w1 = wHalf + 0.5 * dt * a1;
    }
    // Ledger (trapezoid with the hull's own rates).
    const double pw0 = mWave * w, pw1 = mw1 * w1;
    waveWork += 0.5 * dt * (pw0 + pw1);
    waveGross += 0.5 * dt * (std::max(pw0, 0.0) + std::max(pw1, 0.0));
    dampDiss -= 0.5 * dt * (mDamp * w + md1 * w1);
    couplingWork += 0.5 * dt * (cargoMoment * w + cm1 * w1);
    t = t1;
    phi = phi1;
    w = w1;
    a = a1;
    mWave = mw1;
    mDamp = md1;
    mRest = mr1;
    cargoMoment = cm1;
    out.steps = n;
    out.maxAbsRoll = std::max(out.maxAbsRoll, std::abs(phi));
    const bool capsize = limit > 0.0 && std::abs(phi) > limit;
    if (n % sampleEvery == 0 || capsize || n == nSteps) {
      out.energyInput = input0 + waveGross;
      record();
    }
    if (observer && (granular || n % 64 == 0)) observeFrame();
    if (out.approachStop) break;  // the run is discarded: no sample, no checkpoint after it
    if (capsize && !out.capsized) {
      out.capsized = true;
      out.capsizeTime = t;
      out.capsizeAngle = phi;
      if (set.stopAtCapsize) break;
    }
    if (n % reportEvery == 0) {
      auto capture = [&](RollCheckpoint& c) {  // everything the loop carries, after step n
        c.valid = true;
        c.step = n;
        c.loop() = loopVars();
        c.e0Kinetic = e0.kinetic;
        c.e0Potential = e0.potential;
        c.e0Elastic = e0.elastic;
        c.e0Dissipated = e0.dissipated;
        c.pose = in.pose;
        c.series = out;
      };
      if (cancel.cancelled()) {
        if (ckpt) capture(*ckpt);
        throw Cancelled{};
      }
      if (autosave && save.due()) {
        RollCheckpoint c;
        capture(c);
        set.autosave(c);
      }
      progress.progress(t / set.duration, stage);
    }
  }
  if (observer) {  // the last state, whatever the throttle
    framed = false;
    observeFrame();
  }
  (void)couplingWork;
  out.energyInput = input0 + waveGross;
  out.energyResidualFraction = out.energyInput > 0 ? out.maxAbsResidual / out.energyInput : 0.0;
  if (limit > 0 && !std::isfinite(out.minEnergyMargin)) out.minEnergyMargin = kNaN;
  if (!out.approachStop) progress.progress(1.0, "roll done");  // a stopped trial is not done
  return out;
}

}  // namespace bulkshift::assess
