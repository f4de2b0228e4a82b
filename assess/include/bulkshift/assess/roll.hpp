#pragma once
/// \file roll.hpp
/// Coupled roll in regular beam seas (issue 4; docs/roll.md): the seed paper's eq. (2)
///
///   (I + dI) phi'' + B1 phi' + B2 phi'|phi'| + M_R(phi) = Delta g GM r A k cos(w t) + M_cargo,
///
/// k = w^2/g, about the fixed axis at O (the calm waterline on the centreline), with the
/// cargo frozen (a rigid body of the same mass, centre of mass and inertia) or granular
/// (a DEM world filling the hold, its walls moving with the hull every DEM step; the cargo
/// moment is the moment of all particle-wall contact forces about O).
///
/// Conventions: SI and radians; phi is counter-clockwise positive in the hull section as
/// drawn (x to the right, y up), i.e. a positive heel lifts the +x side. Moments are counter-clockwise positive, except M_R, the restoring moment, which is
/// positive when it opposes a positive heel (M_R = Delta g GZ for a ship). Hull axes:
/// origin at the keel on the centreline, y up; the roll axis O = (0, T).
///
/// The dynamics here know nothing of hull polygons: the hull enters through a restoring
/// callback, so that the integrator and its tests stand alone; roll_case.cpp glues them to
/// the Vessel of hull.hpp.
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "bulkshift/assess/hull.hpp"
#include "bulkshift/assess/progress.hpp"
#include "bulkshift/core/model.hpp"
#include "bulkshift/core/packing.hpp"
#include "bulkshift/core/step.hpp"
#include "bulkshift/core/vec.hpp"

namespace bulkshift::assess {

/// M_R(phi), N m: restoring moment about the roll axis, positive when it opposes a positive
/// heel. For the granular mode it is the hull's own part (buoyancy + hull weight); the
/// cargo's weight comes from the frozen body or the DEM.
using RestoringMoment = std::function<double(double phi)>;

/// The wave moment of eq. (2): Delta g GM r A k cos(w t + phase), k = w^2/g (deep water),
/// optionally ramped in linearly over rampTime.
struct Excitation {
  double omega = 0.0;         ///< rad/s
  double amplitude = 0.0;     ///< m, wave amplitude A
  double displacement = 0.0;  ///< kg, Delta (the whole vessel with cargo)
  double gm = 0.0;            ///< m, upright GM of the loaded vessel
  double r = 1.0;             ///< effective wave slope coefficient
  double gravity = 9.81;      ///< m/s^2
  double phase = 0.0;         ///< rad
  double rampTime = 0.0;      ///< s (0: full amplitude from t = 0)
  /// Delta g GM r A k, N m.
  double momentAmplitude() const;
  double moment(double t) const;
};

/// The hull's part of eq. (2).
struct HullRoll {
  double inertia = 0.0;       ///< I_h, kg m^2: dry hull about O (cargo excluded)
  double addedInertia = 0.0;  ///< dI, kg m^2
  double b1 = 0.0;            ///< N m s/rad
  double b2 = 0.0;            ///< N m s^2/rad^2
  RestoringMoment restoring;  ///< buoyancy + hull weight about O
};

/// A rigid (frozen) cargo: mass, centre of mass (hull axes, relative to O) and inertia
/// about O, for the whole vessel length.
struct RigidCargo {
  double mass = 0.0;             ///< kg
  core::Vec2 com{0.0, 0.0};      ///< m, relative to O, upright
  double inertia = 0.0;          ///< kg m^2 about O
  /// Counter-clockwise moment of its weight about O at heel phi, N m.
  double weightMoment(double phi, double g) const;
  /// Potential energy of its weight relative to upright, m g (y(phi) - y(0)), J.
  double potential(double phi, double g) const;
};

/// Linear stiffness dM/dphi at phi (central difference, h = 1e-4 rad), N m/rad.
double linearStiffness(const RestoringMoment& m, double phi = 0.0);
/// B1 for a linear damping ratio zeta: 2 zeta sqrt(K It).
double dampingFromRatio(double zeta, double stiffness, double totalInertia);

/// V(phi) = integral_0^phi M(p) dp on a table over [-range, range] (Gauss-Legendre per
/// interval of `step` rad), evaluated by cubic Hermite interpolation with M as the slope;
/// beyond the table it integrates on the fly. Accurate to ~1e-9 of V for smooth M.
class PotentialTable {
 public:
  PotentialTable() = default;
  PotentialTable(RestoringMoment m, double range, double step);
  double operator()(double phi) const;
  bool empty() const { return !m_; }
 private:
  RestoringMoment m_;
  double step_ = 0.0, range_ = 0.0;
  std::vector<double> v_, d_;  // at nodes -range + k step
  double integrate(double a, double b) const;
};

/// The DEM cargo: a world whose container is the hold (container frame = hull axes, pivot
/// O, the world origin at O), poured and settled upright, seeded.
struct GranularCargo {
  std::shared_ptr<const core::Model> model;
  core::State state;
  core::WorkspacePtr ws;
  core::PackingResult packing;
  /// Slice-to-vessel factor S: masses, moments and energies of the 2D slice times S give
  /// the vessel's (S = L / t for a slice of thickness t, or cargo mass / slice mass).
  double scale = 1.0;
  /// Speed relative to the hold above which a particle counts as "in motion", m/s
  /// (0.05 sqrt(g d_mean) by default, as the tilting test).
  double motionSpeed = 0.0;

  /// Compiles the world (its container must already be the hold with pivot O), pours and
  /// settles with `packing` (throws core::InputError, core::RunError, Cancelled).
  /// targetMass > 0: S = targetMass / slice mass; else S = length / slice thickness.
  void fill(const core::WorldSpec& world, const core::PackingSpec& packing, double targetMass, double length,
            ProgressSink& progress, const CancelToken& cancel);
  /// The same mass, centre of mass and inertia about O (particle spins included), held
  /// rigid: the frozen cargo this packing stands for (vessel scale, hull axes from O).
  RigidCargo rigidEquivalent() const;
  /// Centre of mass in hull axes relative to O at the current pose.
  core::Vec2 comHull() const;
};

struct RollSample;
struct RollCheckpoint;

/// The particles of the granular cargo at one instant, hull axes (origin at the keel on the
/// centreline, y up; the hull heeled by phi about O), for live views.
struct RollFrame {
  double t = 0.0;                ///< s
  double phi = 0.0;              ///< rad
  std::vector<float> x, y, r;    ///< m, hull axes (empty for the frozen cargo)
  std::vector<float> ke;         ///< kinetic energy relative to the hold / (m g d_mean), per particle
  double motionSpeed = 0.0;      ///< the "in motion" speed / sqrt(g d_mean) (colour scale), 0 for frozen
};

/// Watches a roll run as it goes (front ends' live views). Optional and additive: the run's
/// results are bit-identical with or without one. Called from the thread that runs the case
/// (a sweep runs cases on several threads: one observer per case); the observer hands the
/// data to its own thread itself (a GUI marshals to the GUI thread).
struct RollObserver {
  virtual ~RollObserver() = default;
  /// Every recorded sample (the same values the series will hold), time t and angle phi.
  virtual void sample(double /*time*/, double /*phi*/, const RollSample&) {}
  /// The hull's heel and the cargo particles, at most every RollRunSettings::frameInterval s
  /// of wall time (also for the frozen cargo, without particles).
  virtual void frame(double /*phi*/, const RollFrame&) {}
};

/// A prescribed roll of the hold, as on a motion platform (docs/roll.md, "Prescribed roll"):
///
///   phi(t) = Phi(t) sin(w t),   Phi(t) = amplitude s(t / rampTime) + growthPerPeriod w max(0, t - rampTime) / (2 pi),
///
/// s(u) = 3u^2 - 2u^3 on [0, 1] (1 after), so that the roll starts from rest and phi' stays
/// continuous. The hull equation is not solved: the cargo is driven, and what it does (its
/// flow per half-cycle, its moment on the hull) is the result. Granular cargo only.
struct PrescribedRoll {
  double omega = 0.0;            ///< rad/s
  double amplitude = 0.0;        ///< rad, after the ramp (> 0: the roll is prescribed)
  double rampTime = 0.0;         ///< s (0: the full amplitude from t = 0)
  double growthPerPeriod = 0.0;  ///< rad added to the amplitude per period 2 pi / w after the ramp
  bool active() const { return amplitude > 0.0; }
  /// Phi and its first two time derivatives at t.
  void envelope(double t, double& e, double& e1, double& e2) const;
  /// phi, phi' and phi'' at t (exact).
  void at(double t, double& phi, double& rate, double& accel) const;
};

/// Run settings.
struct RollRunSettings {
  /// Active: the hold follows this roll; the wave, the damping and the hull's restoring
  /// moment are not used (wave_moment in the series is then the drive's moment on the cargo,
  /// -M_cargo, and wave_work its work).
  PrescribedRoll prescribed;
  double duration = 50.0;        ///< s
  double timeStep = 0.0;         ///< s, frozen mode; 0: min(wave, natural period) / 2000. Granular: the DEM step
  double phi0 = 0.0;             ///< rad, initial heel
  double rate0 = 0.0;            ///< rad/s, initial roll rate
  double limitAngle = 0.0;       ///< rad (> 0): |phi| beyond it is capsize; 0: none
  bool stopAtCapsize = true;
  double sampleInterval = 0.01;  ///< s between recorded samples
  std::shared_ptr<RollObserver> observer;  ///< null: none (no cost); not used by the critical-amplitude runs
  double frameInterval = 1.0 / 30;         ///< s of wall time between observer frames (throttled in the runner)
  /// Interruption and resume (docs/robustness.md), in and out; null: neither. In: when it
  /// holds a state (valid), the run continues from it (the granular cargo must hold the DEM
  /// state saved with it) instead of starting. Out: when cancelled, the run stores its whole
  /// state here before throwing Cancelled. Not used by the critical-amplitude runs.
  RollCheckpoint* checkpoint = nullptr;
  /// Periodic checkpoints (docs/robustness.md, "Periodic checkpoints"): with both set, the
  /// run hands its whole state to `autosave` (as a cancel stores it in `checkpoint`) at the
  /// first progress check after every `autosaveInterval` s of wall time, and goes on. What
  /// is saved does not depend on when: resuming from any of them ends bit-identical.
  std::function<void(const RollCheckpoint&)> autosave;
  double autosaveInterval = 0.0;  ///< s of wall time; <= 0: none
  /// Granular: stop the run (RollSeries::approachStop) after the first step whose fastest
  /// approach v would last fewer than this many steps, core::contactTimeAt(model, v) / dt;
  /// 0: never. The guard of a trial step (RollRequest::trialImpactSpeed).
  double stopBelowContactSteps = 0.0;
};

/// One recorded instant.
struct RollSample {
  double t = 0.0, phi = 0.0, rate = 0.0, accel = 0.0;  ///< s, rad, rad/s, rad/s^2
  double waveMoment = 0.0;       ///< N m
  double dampingMoment = 0.0;    ///< N m (-B1 phi' - B2 phi'|phi'|)
  double restoringMoment = 0.0;  ///< N m, M_R of the hull part (opposing)
  double cargoMoment = 0.0;      ///< N m, counter-clockwise, on the hull
  double cargoWeightMoment = 0.0;///< N m: M_C, the cargo weight at its current CoM
  double cargoImpactMoment = 0.0;///< N m: M_I' = M_cargo - M_C + I_c phi'' (zero for frozen cargo)
  core::Vec2 cargoCom{0, 0};     ///< m, hull axes relative to O
  double movingFraction = 0.0;   ///< cargo mass fraction moving relative to the hold
  // energy, J (vessel scale), all relative to the start
  double hullEnergy = 0.0;       ///< 0.5 (I_h + dI [+ I_c frozen]) phi'^2 + V_R(phi) [+ frozen cargo weight]
  double cargoEnergy = 0.0;      ///< granular: S (kinetic + potential + elastic) change
  double waveWork = 0.0;         ///< integral of M_wave phi'
  double dampingDissipation = 0.0;  ///< integral of (B1 phi' + B2 phi'|phi'|) phi'
  double contactDissipation = 0.0;  ///< S x the DEM ledger
  double residual = 0.0;         ///< (hull + cargo energy change + dissipation) - wave work
  double energyMargin = 0.0;     ///< M2: e(t) (NaN without a limit angle)
};

struct RollSeries {
  std::vector<RollSample> samples;
  bool capsized = false;
  double capsizeTime = 0.0;       ///< s
  double capsizeAngle = 0.0;      ///< rad, the signed angle when |phi| passed the limit
  double maxAbsRoll = 0.0;        ///< rad, over the whole run
  double energyInput = 0.0;       ///< J: initial energy + gross positive wave work
  double maxAbsResidual = 0.0;    ///< J
  double energyResidualFraction = 0.0;  ///< maxAbsResidual / energyInput
  double minEnergyMargin = 0.0;   ///< M2 minimum (NaN without a limit angle)
  double energyMarginNegativeTime = -1.0;  ///< s, first e < 0 (-1: never)
  double timeStep = 0.0;          ///< s
  std::uint64_t steps = 0;
  bool granular = false;
  /// Granular: the largest particle overlap over the run / the smaller diameter of its pair
  /// (or the grain's against a wall), and the time it happened (s). The quality check of the
  /// contact stiffness and the time step (solver.overlap_warning, default 1 %).
  double maxOverlapRatio = 0.0;
  double maxOverlapTime = 0.0;
  /// Granular: the fastest normal approach of a touching contact over the run (m/s,
  /// StepEvents::maxApproachSpeed; the fill not included) and the time it happened (s). The
  /// check of the speed the step was set at (solver.impact_speed_m_s): the fastest contact
  /// lasts core::contactTimeAt(model, maxApproachSpeed) / timeStep steps.
  double maxApproachSpeed = 0.0;
  double maxApproachTime = 0.0;
  double fastestContactSteps = 0.0;  ///< t_c(maxApproachSpeed) / dt; 0 when nothing approached
  /// Stopped by RollRunSettings::stopBelowContactSteps, at maxApproachTime (the run is not whole).
  bool approachStop = false;
  RigidCargo cargo;               ///< the frozen cargo, or the rigid equivalent of the initial packing
  double totalInertia = 0.0;      ///< I_h + dI + I_c, kg m^2
};

/// simulateRoll's state after a step: with the DEM state of the granular cargo, everything
/// it needs to continue bit for bit.
struct RollCheckpoint {
  bool valid = false;
  std::uint64_t step = 0;  ///< the last step done
  double t = 0, phi = 0, w = 0, a = 0, waveMoment = 0, dampingMoment = 0, restoringMoment = 0, cargoMoment = 0;
  double waveWork = 0, waveGross = 0, dampingDissipation = 0, couplingWork = 0;
  double e0Kinetic = 0, e0Potential = 0, e0Elastic = 0, e0Dissipated = 0;  ///< the DEM energies at the start
  core::ContainerPose pose;  ///< the hold's pose of the last step's inputs
  RollSeries series;         ///< recorded so far
  /// The integrator's loop variables, in one order for saving, restoring (simulateRoll) and
  /// serialising (roll_resume.hpp).
  template <class Self>
  static auto tieLoop(Self& c) {
    return std::tie(c.t, c.phi, c.w, c.a, c.waveMoment, c.dampingMoment, c.restoringMoment, c.cargoMoment, c.waveWork,
                    c.waveGross, c.dampingDissipation, c.couplingWork);
  }
  auto loop() { return tieLoop(*this); }
  auto loop() const { return tieLoop(*this); }
};

/// Integrates eq. (2) by velocity Verlet (the DEM's scheme), the velocity-dependent terms
/// taken at the predicted end-of-step rate phi'_n + dt phi''_n. Frozen: `granular` null,
/// `frozen` the rigid cargo. Granular: the DEM advanced in lock step with its dt (the hold
/// takes the pose (phi_{n+1}, predicted rate) at each step), `frozen` ignored.
/// Progress and cancel are honoured (throws Cancelled).
RollSeries simulateRoll(const HullRoll& hull, const Excitation& wave, const RigidCargo& frozen, GranularCargo* granular,
                        const RollRunSettings& settings, ProgressSink& progress, const CancelToken& cancel,
                        double gravity = 9.81);

// ---- response ----------------------------------------------------------------------------
/// The transient is removed by taking the last `periods` wave periods of the run (at most
/// `maxFraction` of it); with no wave, the last maxFraction of the run.
struct SteadyStateRule {
  double periods = 10.0;
  double maxFraction = 0.5;
};

struct SpectrumPeak {
  double omega = 0.0;      ///< rad/s
  double amplitude = 0.0;  ///< rad (single-sided amplitude of the component)
};

/// Peaks of the amplitude spectrum of x (uniform step dt, the mean removed, Hann window,
/// direct DFT at the natural bins, parabolic interpolation of the log magnitude). Peaks are
/// local maxima at least `relThreshold` of the largest, sorted by amplitude, at most maxPeaks.
std::vector<SpectrumPeak> spectrumPeaks(const std::vector<double>& x, double dt, int maxPeaks = 3,
                                        double relThreshold = 0.1);

struct RollResponse {
  double windowStart = 0.0, windowEnd = 0.0;  ///< s
  int cycles = 0;                   ///< complete maxima in the window
  double meanAmplitude = 0.0;       ///< rad: (mean of the maxima - mean of the minima) / 2
  double windowPeak = 0.0;          ///< rad: max |phi| in the window
  double maxAbsRoll = 0.0;          ///< rad: max |phi| over the run (transient included)
  double bias = 0.0;                ///< rad: mean phi over the window
  std::vector<SpectrumPeak> peaks;  ///< dominant first
  /// m, hull axes: the cargo's net shift, its CoM averaged over the last whole wave period
  /// [comShiftFrom, windowEnd] minus its CoM at the start. Within a period the CoM swings
  /// with the bed's elastic give and the surface layer's slosh, and one instant would carry
  /// that swing. A run shorter than a period (or without a wave) gives the end minus the start,
  /// and comShiftFrom = windowEnd.
  core::Vec2 comShift{0, 0};
  double comShiftFrom = 0.0;        ///< s, start of the interval comShift averages over
  core::Vec2 comSwing{0, 0};        ///< m, the CoM's peak-to-peak range (x, y) over that interval
  double movingFraction = 0.0;      ///< mean over the window
  double shiftHeel = 0.0;           ///< rad, the static heel the shift leaves (from M1)
  bool valid = false;               ///< false: the window is too short (capsize early)
};

RollResponse analyseResponse(const RollSeries& s, double omega, const SteadyStateRule& rule = {});

/// One half-cycle of the roll: from a crossing of phi = 0 to the next, the excursion to one
/// side. Taken between upright instants, the cargo CoM's change over it leaves out the bed's
/// elastic give, which the heel loads and the upright position unloads: what remains is the
/// grains' permanent movement (docs/roll.md, "Cargo flow per half-cycle").
struct HalfCycle {
  double start = 0.0, end = 0.0;  ///< s
  double peak = 0.0;              ///< rad, signed: the largest |phi| in it
  double shift = 0.0;             ///< m: the cargo CoM's change across the hold (hull x) over it
  double movingFraction = 0.0;    ///< the largest moving fraction in it
};
/// The complete half-cycles of a series: from its first crossing of phi = 0 to its last (the
/// part before the first crossing and after the last is left out). Empty with fewer than two
/// crossings.
std::vector<HalfCycle> halfCycles(const RollSeries& s);
/// Whether a half-cycle flowed: its |shift| reached `threshold` (m).
inline bool flows(const HalfCycle& h, double threshold) { return std::abs(h.shift) >= threshold; }

/// At what roll the cargo flows: half-cycles whose |shift| reaches `threshold` (m; the case's
/// roll.flow_shift_diameters x the grains' mean diameter) flow, the others hold.
struct CargoFlow {
  double threshold = 0.0;                 ///< m
  int halfCycles = 0;                     ///< complete half-cycles in the run
  int flowing = 0;                        ///< of them, those that reached the threshold
  std::optional<double> onsetRoll;        ///< rad: the smallest |peak| of a flowing half-cycle
  std::optional<double> heldToRoll;       ///< rad: the largest |peak| of a half-cycle that held
  double largestShift = 0.0;              ///< m, signed: the half-cycle with the largest |shift|
  double largestShiftPeak = 0.0;          ///< rad, signed: that half-cycle's peak
};
CargoFlow cargoFlow(const std::vector<HalfCycle>& cycles, double threshold);

// ---- capsize margins (roll.md section 5) -------------------------------------------------
/// M1: residual stability after a cargo shift. The heeling moment of the shift d (hull
/// axes; restoring sign convention) is M_h(phi) = -m_c g (d_x cos phi - d_y sin phi); the heel phi_h is the first
/// crossing of M_total(phi) (intact, restoring) and M_h on the side the shift heels to;
/// the residual area is integral (M_total - M_h)/(Delta g) dphi from phi_h to
/// min(angle of the largest difference, 40 deg, limit angle), m rad. Criteria (Grain Code
/// A 7): phi_h <= 12 deg, area >= 0.075 m rad / lengthScale (Froude scaling of a model).
struct ResidualStability {
  bool found = false;          ///< false: no equilibrium heel below the limit angle
  double heel = 0.0;           ///< rad (signed)
  double areaTo = 0.0;         ///< rad, upper limit of the area (signed)
  double residualArea = 0.0;   ///< m rad
  double requiredArea = 0.075; ///< m rad
  double heelLimit = 0.0;      ///< rad (12 deg)
  double margin = 0.0;         ///< min(1 - |phi_h|/12 deg, A_res/A_req - 1)
};
ResidualStability residualStability(const RestoringMoment& totalIntact, double displacement, double cargoMass,
                                    core::Vec2 shift, double limitAngle, double lengthScale = 1.0, double g = 9.81);

/// M3: critical wave amplitude by a scan and bisection. `capsizes(A, phase)` runs one case.
struct CriticalAmplitudeSpec {
  double aMin = 0.002, aMax = 0.1;   ///< m, scan range (geometric)
  int scanPoints = 8;
  double tolerance = 0.0005;         ///< m, bisection stops below this bracket
  double duration = 30.0;            ///< s from rest
  std::vector<double> phases{0.0};   ///< rad; the minimum over the phases
};
struct CriticalAmplitude {
  double omega = 0.0;
  bool found = false;                ///< false: no capsize up to aMax
  double amplitude = 0.0;            ///< m, upper end of the final bracket
  double lowerBound = 0.0;           ///< m, largest amplitude found safe below it
  int runs = 0;
  std::vector<std::pair<double, bool>> scan;  ///< (A, capsized) of every run, in order
};
CriticalAmplitude criticalAmplitude(double omega, const std::function<bool(double a, double phase)>& capsizes,
                                    const CriticalAmplitudeSpec& spec, ProgressSink& progress,
                                    const CancelToken& cancel);

}  // namespace bulkshift::assess

// ---- roll cases and the service (roll_case.cpp; docs/roll.md, "Case file") ---------------
namespace bulkshift::assess {

enum class CargoMode { Frozen, Granular };
enum class FrozenModel {
  Block,    ///< the hold polygon below the fill height, uniform density (no pour; cheap)
  Packing,  ///< the rigid equivalent of the poured and settled packing (same as granular)
};
enum class LimitKind { Smallest, Downflooding, DeckEdge, VanishingStability, Angle, None };

struct RollRequest {
  Vessel vessel;
  std::size_t hold = 0;                 ///< index into vessel.holds
  core::WorldSpec world;                ///< the cargo DEM (container replaced by the hold)
  core::PackingSpec packing;
  /// roll.fill_step: the pour and settle take their step from these instead of world.solver
  /// (0: the solver's): the impact speed (m/s) and the fraction of t_c. So runs at different
  /// roll steps can start from one packing (docs/roll.md, "The step set at the impacts the
  /// roll has"). The roll itself always takes world.solver's step.
  double fillImpactSpeed = 0.0;
  double fillContactTimeFraction = 0.0;
  /// roll.trial_step.impact_speed_m_s (m/s; 0: none). Granular: the roll is first run at the
  /// step world.solver sets for this impact speed (its contact_time_fraction of t_c at it). If
  /// a contact of that run approaches so fast that it would last fewer than
  /// trialMinContactSteps steps (0: as many as the solver's reference impact lasts at the
  /// solver's step, t_c / dt: its contact_time_fraction unless the Rayleigh cap made the step
  /// finer; given, at least the safe 20), the run stops and the roll is run again from the settled packing at world.solver's
  /// own step (docs/roll.md, "A trial step"). Both start from the packing with its forces
  /// recomputed, as with fill_step. Not used by frozen cargo or the critical-amplitude runs.
  double trialImpactSpeed = 0.0;
  double trialMinContactSteps = 0.0;  ///< roll.trial_step.min_contact_steps (0: the solver's t_c / dt)
  CargoMode cargo = CargoMode::Granular;
  FrozenModel frozenModel = FrozenModel::Block;
  std::optional<double> cargoMass;      ///< kg; default: the design-draft displacement minus the hull
  bool sliceScaling = false;            ///< true: S = hold length / slice thickness (mass follows)
  RollAxis axis = RollAxis::FixedAxis;
  RollCoefficients coefficients;        ///< the vessel's, with the case's overrides
  LimitKind limit = LimitKind::Smallest;
  double limitAngle = 0.0;              ///< rad, LimitKind::Angle
  Excitation wave;                      ///< omega, amplitude, phase, ramp (the rest is derived)
  RollRunSettings run;
  SteadyStateRule steady;
  /// A half-cycle of roll flows when the cargo CoM moves at least this many mean grain
  /// diameters across the hold over it (granular cargo; roll.flow_shift_diameters).
  double flowShiftDiameters = 0.1;
  /// roll.prescribed.ramp_s, s (run.prescribed.rampTime is set from it at the run; absent:
  /// one period of the wave frequency).
  std::optional<double> prescribedRamp;
  /// The prescribed roll's ramp, s: roll.prescribed.ramp_s, else one period of the wave
  /// frequency (the one rule the reader, the run and the result share).
  double prescribedRampTime() const { return prescribedRamp.value_or(2.0 * core::kPi / wave.omega); }
  double lengthScale = 1.0;             ///< Froude scale of a model for M1 (full scale 1)
  bool criticalAmplitude = false;       ///< run M3 at the wave frequency
  CriticalAmplitudeSpec critical;
  double csvInterval = 0.01;            ///< s
  std::string caseFile;
  nlohmann::json document;              ///< after --set edits
  std::string inputFiles;               ///< namedFilesDigest of the vessel and material files it names
  std::string outDir;                   ///< "" : write nothing
  /// Interruption and resume (docs/robustness.md, "Interruption and resume"). When the run
  /// is cancelled after the fill, its state (the packing, the DEM and integrator state, the
  /// samples; or, during the critical-amplitude runs, the finished series and the runs done)
  /// is written to this file (atomically; "" : none). A run that completes removes it.
  std::string checkpointPath;
  /// Continue from this checkpoint (written by an interrupted run of the same case; "" :
  /// start afresh): the results are bit-identical to an uninterrupted run's. A checkpoint of
  /// another case is refused (core::InputError naming the file).
  std::string resumeFrom;
  /// Also write the checkpoint every this many seconds of wall time while the run goes on
  /// (0: only when cancelled), so that a run killed outright (kill -9, a power cut) loses at
  /// most that much work. Not part of the case: a resume may use another interval.
  double checkpointInterval = 0.0;
  /// Packings poured by the other runs of one sweep (null: none; not part of the case). A
  /// granular (or frozen "packing") run whose fill inputs match one there starts from it
  /// instead of pouring its own, with a copy of the state and of the workspace the pour left: the
/// pour is deterministic, so the run is the same bit for bit.
  std::shared_ptr<class PackingCache> packingCache;
};

/// The settled packings of one sweep's runs, shared by its worker threads, by their fill key
/// (packingKey): the 22 granular cases of a Fig. 5 sweep pour one packing, not 22. The sweep
/// says beforehand how many runs will ask for each key (expect); an entry is dropped after its
/// last run has taken it (release), so that an ensemble of many fills at one frequency keeps
/// none, and at most kMaxEntries are held (about 1 MB each for the seed's barge; a run that
/// finds none pours its own). Two runs that start together both pour. Thread-safe.
class PackingCache {
 public:
  static constexpr std::size_t kMaxEntries = 64;
  struct Entry {
    core::State state;      ///< as the pour left it
    core::WorkspacePtr ws;  ///< the workspace it was settled with (a run takes a copy)
    double scale = 1.0, motionSpeed = 0.0;
  };
  void expect(const std::string& key);
  /// The packing of `key`, or null when none is held.
  std::shared_ptr<const Entry> find(const std::string& key) const;
  /// A run has poured the packing of `key`: counted, and kept while another run expects it.
  void poured(const std::string& key, Entry entry);
  /// A run that expected `key` has its packing (found, poured or read from its checkpoint).
  void release(const std::string& key);
  std::size_t size() const;   ///< entries held
  int pours() const;          ///< packings poured by the runs so far
 private:
  mutable std::mutex m_mutex;
  std::map<std::string, int> m_uses;  ///< runs still to take each key
  std::map<std::string, std::shared_ptr<const Entry>> m_entries;
  int m_pours = 0;
};

/// What a roll case's pour depends on: its case document without the parts a sweep varies
/// that do not touch the fill (the wave, the margins, the cargo's mode and frozen model), as
/// text. The referenced files (vessel, material) are not read: within one sweep they are the
/// same for every case.
std::string packingKey(const nlohmann::json& caseDocument);

/// The front ends' default for RollRequest::checkpointInterval (and a sweep's cases), s of
/// wall time: a granular run of the seed's barge takes 25 min, a Fig. 5 sweep hours.
inline constexpr double kDefaultCheckpointIntervalS = 300.0;

RollRequest parseRollCase(const nlohmann::json& doc, const std::string& file, const std::string& baseDir);
RollRequest loadRollCase(const std::string& path, const std::vector<std::string>& sets = {});

/// What became of a trial step (RollRequest::trialImpactSpeed, roll.trial_step).
struct TrialStep {
  double impactSpeed = 0.0;     ///< m/s, the trial's reference impact speed
  double timeStep = 0.0;        ///< s, the trial's step
  double contactSteps = 0.0;    ///< steps every contact had to last (min_contact_steps)
  bool kept = false;            ///< true: the roll is the trial's; false: it ran again at the solver's step
  std::uint64_t steps = 0;      ///< steps the trial ran
  double stoppedAt = 0.0;       ///< s, not kept: the time of the approach that stopped it
  double approachSpeed = 0.0;   ///< m/s, not kept: that approach
  double approachSteps = 0.0;   ///< not kept: the steps that contact would have lasted at the trial step
};

struct RollResult {
  RollRequest request;
  double displacement = 0.0, draft = 0.0, gm = 0.0, kgTotal = 0.0;  ///< kg, m
  double hullInertia = 0.0;            ///< kg m^2 about O
  double b1 = 0.0, b2 = 0.0, addedInertia = 0.0, r = 1.0;
  double naturalFrequency = 0.0;       ///< rad/s, linear: sqrt(K / It)
  double limitAngle = 0.0;             ///< rad
  std::string limitName;
  double sliceScale = 0.0;             ///< S (granular / packing), 0 for a block
  std::size_t particles = 0;
  RollSeries series;
  RollResponse response;
  ResidualStability residual;          ///< M1 after the simulated shift
  std::vector<HalfCycle> halfCycles;   ///< granular cargo only (empty for frozen)
  std::optional<CargoFlow> flow;       ///< granular cargo only
  std::optional<CriticalAmplitude> critical;  ///< M3
  std::optional<TrialStep> trial;      ///< granular with roll.trial_step slower than the solver's impact speed
  double wallSeconds = 0.0;
  std::vector<std::string> warnings;
  nlohmann::json toJson() const;
};

/// Runs one case (frozen or granular); writes into req.outDir if set: roll.csv,
/// roll_history.svg, energy.svg, result.json (atomic). Throws core::InputError, core::RunError,
/// Cancelled.
RollResult runRoll(const RollRequest& req, ProgressSink& progress, const CancelToken& cancel);
void writeRollOutputs(const RollResult& r, const std::string& dir);

}  // namespace bulkshift::assess

namespace bulkshift::assess {

// ---- sweeps (roll_sweep.cpp) ----------------------------------------------------------------
/// Independent roll cases over omega x amplitude x cargo, run in parallel (`jobs` at a time,
/// each case single-threaded, so results do not depend on `jobs`), resumable: a case whose
/// DIR/cases/<name>/result.json exists is read back, not rerun. Writes DIR/sweep.csv,
/// DIR/sweep.json, DIR/response_<cargo>.svg (mean amplitude and absolute peak against w per
/// amplitude), DIR/response_A<amplitude>.svg (the cargoes side by side: the seed's Fig. 5),
/// DIR/histories_A<amplitude>.svg (the roll histories) and, with critical amplitudes,
/// DIR/critical_amplitude.svg. With `tabulateOnly` it runs nothing and writes the same files
/// from the cases already finished in DIR; the others are rows with status "pending" (empty
/// fields in the CSV, nulls in the JSON, gaps in the plots) and sweep.json says
/// "complete": false. Once every case is finished the files are byte for byte a sweep's.
/// With `fills` > 1, every case whose result depends on the fill (granular cargo; frozen cargo
/// with frozen_model "packing") is run from that many fills, seeds fill.seed, fill.seed + 1,
/// ...: an ensemble over packings, since where the cargo flows one run is one draw from a
/// spread (docs/roll.md, "Ensembles over fills"). The first fill is the case itself (its folder
/// and document are those of a sweep without fills, so a finished sweep is extended, not
/// rerun); the others are in DIR/cases/<name>_seed<S>/. DIR/ensemble.csv and sweep.json's
/// "ensembles" then give, per (cargo, A, w), the mean, sample standard deviation, 95 %
/// half-width of the mean (Student's t), minimum and maximum over the finished fills; the
/// response plots show the fills' mean as the line and every fill as a dot.
struct SweepRequest {
  std::string casePath;
  std::vector<std::string> sets;
  std::vector<double> omegas, amplitudes;  ///< rad/s, m
  std::vector<CargoMode> cargoes{CargoMode::Frozen, CargoMode::Granular};
  double duration = 0.0;                   ///< s; 0: the case's
  int jobs = 1;
  bool criticalAmplitude = false;          ///< M3 at every omega and cargo (in the rows of the first amplitude)
  std::string outDir;
  double checkpointInterval = 0.0;         ///< s of wall time: each running case's periodic checkpoint (RollRequest)
  bool tabulateOnly = false;               ///< run nothing: the table and plots of the finished cases in outDir
  int fills = 1;                           ///< fills per fill-dependent case (seeds fill.seed, fill.seed + 1, ...), 1..1000
};
struct SweepRow {
  CargoMode cargo = CargoMode::Frozen;
  double omega = 0.0, amplitude = 0.0;
  int fill = 0;                             ///< 0 .. fills - 1; 0 is the case itself
  std::optional<std::uint64_t> fillSeed;    ///< the fill's seed; none for a cargo that is not poured (frozen block)
  std::string name;                         ///< the case's folder under DIR/cases
  bool resumed = false;                     ///< read back from a finished earlier run
  bool continued = false;                   ///< run from the checkpoint of an interrupted earlier run
  nlohmann::json result;                    ///< its result.json; null while the case is pending (tabulateOnly)
  bool done() const { return result.is_object(); }
};
struct SweepResult {
  std::vector<SweepRow> rows;               ///< in table order: cargo, amplitude, frequency, fill
  int fills = 1;                            ///< SweepRequest::fills
  int ran = 0, resumed = 0;
  int continued = 0;                        ///< of the `ran`, those continued from a checkpoint
  int poured = 0;                           ///< packings the `ran` poured (the others took one of them)
  int pending() const;                      ///< rows without a result (only with tabulateOnly)
  bool complete() const { return pending() == 0; }
  nlohmann::json toJson() const;
};
/// Throws core::InputError (bad case: checked once before any run), Cancelled (finished
/// cases are kept on disk), core::RunError (a failed case; the others finished are kept).
SweepResult runSweep(const SweepRequest& req, ProgressSink& progress, const CancelToken& cancel);

/// One row of the ensemble table both front ends show (`bulkshift sweep --seeds N`'s stdout,
/// the GUI's sweep page), read from SweepResult::toJson()["ensembles"]. The cells are text:
/// "mean +/- the 95 % half-width of the mean" over the finished fills ("mean" alone with one,
/// "-" with none), to 2 decimals; the worst peak is the largest peak of a fill.
struct EnsembleRow {
  std::string cargo;
  double omega = 0.0, amplitude = 0.0;  ///< rad/s, m
  int fills = 0, finished = 0, capsized = 0;
  std::string peak, worstPeak, meanAmplitude, bias;  ///< deg
  std::string shiftX;                                ///< mm, the cargo CoM's shift across the hold
};
/// The rows of `sweep` (a SweepResult::toJson()), in table order; none without "ensembles".
std::vector<EnsembleRow> ensembleTable(const nlohmann::json& sweep);

}  // namespace bulkshift::assess
