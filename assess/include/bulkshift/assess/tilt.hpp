#pragma once
/// \file tilt.hpp
/// The virtual IMSBC tilting-box test (IMSBC Appendix 2, 2.1; issue 3; docs/tilting-test.md).
///
/// A box (any container; the IMSBC section is core::makeTiltingBox) is filled, struck off and
/// tilted about its pivot, the far end (x = L) rising, until the material slides in bulk. Two
/// protocols: a constant rate with moving walls in the inertial frame (exact dynamics), and a
/// quasi-static step-and-relax protocol (the gravity direction is turned by a small step in
/// the box frame, then held until the kinetic energy has died away). Observables are sampled
/// against the tilt angle; the critical angles are found by documented, scale-free criteria
/// (TiltCriteria) that every result names. Repeats over seeds give mean, standard deviation
/// and a Student-t 95 % interval.
///
/// Units: SI and radians everywhere in this API; degrees only at the JSON/CLI edge.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/assess/progress.hpp"
#include "bulkshift/assess/stats.hpp"

namespace bulkshift::assess {

// ---- protocol ---------------------------------------------------------------------------
enum class TiltProtocolKind {
  Continuous,  ///< constant rate, walls moving in the inertial frame (IMSBC 2.1.4: 0.3 deg/s)
  StepRelax,   ///< turn gravity by a step in the box frame, hold until at rest, repeat
};

struct TiltProtocol {
  TiltProtocolKind kind = TiltProtocolKind::Continuous;
  double maxAngle = 50.0 * 3.14159265358979323846 / 180.0;  ///< rad, tilt to at least this (IMSBC: >= 50 deg)
  /// Stop this many rad after the repose angle is confirmed (the IMSBC test stops when
  /// bulk sliding starts); negative: always tilt to maxAngle.
  double stopAfterFailure = 5.0 * 3.14159265358979323846 / 180.0;
  // Continuous
  double rate = 0.3 * 3.14159265358979323846 / 180.0;        ///< rad/s
  double sampleAngle = 0.25 * 3.14159265358979323846 / 180.0;///< rad between samples (the window)
  /// Constant angular acceleration from rest up to `rate` over this angle (rad), so that a
  /// fast rate does not start with a jolt; 0: the rate from t = 0.
  double spinUpAngle = 0.5 * 3.14159265358979323846 / 180.0;
  // Step-and-relax
  double stepAngle = 0.25 * 3.14159265358979323846 / 180.0;  ///< rad per step (also the window)
  double stepRate = 10.0 * 3.14159265358979323846 / 180.0;   ///< rad/s at which gravity turns during a step
  /// A hold ends when the mean kinetic energy per particle (relative to the box) is below
  /// this x m_mean g d_mean (tested after minHold), or after maxHold.
  double holdKeThreshold = 1e-5;
  double minHold = 0.02;  ///< s
  double maxHold = 1.0;   ///< s
  /// Coarse steps while the bed is quiet (0: off): the tilt first tries a step of this many
  /// rad (a whole multiple of stepAngle) from a saved state; the step is kept when, over
  /// it, the mass that moved (moveDisplacement) is below coarseQuietShare x the heap
  /// threshold and nothing spilled; otherwise the state is restored and the same range is
  /// tilted in fine steps, which continue to the end. Quasi-statically the coarse step
  /// reaches the state the fine steps would (nothing moved, the contacts are loaded
  /// elastically); docs/tilting-test.md, "Coarse steps".
  double coarseStepAngle = 0.0;
  double coarseQuietShare = 0.25;
};

// ---- criteria ---------------------------------------------------------------------------
/// Detection criteria. All thresholds are relative to the particle and bed scales (d_mean,
/// sqrt(g d_mean), the bed height H and length L, the bed's mass), never absolute counts or
/// metres. The window is one sample interval (a step, or sampleAngle of continuous tilt).
struct TiltCriteria {
  /// A particle "moved" in a window when its displacement in the box frame over the window
  /// exceeds this x d_mean.
  double moveDisplacement = 0.5;
  /// A particle is "in motion" at an instant when its speed relative to the box exceeds
  /// this x sqrt(g d_mean) (curves and snapshot colours).
  double motionSpeed = 0.05;
  /// Continuous protocol (0: off): a particle also counts as moved in a window when its
  /// displacement exceeds movedSpeed sqrt(g d_mean) x the window's duration (sampleAngle /
  /// rate), i.e. the moved threshold is min(moveDisplacement d_mean, that); so at a fast rate
  /// the moved test asks for a mean speed (the in-motion speed by default), not a distance the
  /// window is too short for (docs/tilting-test.md, "Window and rate"). At the IMSBC rate the
  /// distance governs. Not used by step-and-relax.
  double movedSpeed = 0.05;
  /// Heap formation (first critical angle): the mass that moved in a window is at least
  /// this many free-surface layers' worth, i.e. heapLayers x d_mean / H of the bed's mass.
  double heapLayers = 1.0;
  /// ... sustained: over the next `sustain` rad of tilt (window included), the mean moved
  /// fraction per window stays at least sustainShare x the heap threshold, and the downhill
  /// shift of the centre of mass over that range is at least heapComShift x d_mean x d_mean/H
  /// (one surface layer moved by heapComShift grain diameters on average).
  double sustain = 1.0 * 3.14159265358979323846 / 180.0;
  double sustainShare = 0.5;
  double heapComShift = 1.0;
  /// Bulk sliding (the IMSBC angle of repose): the mass that moved in one window is at
  /// least this fraction of the bed, and the downhill shift of the centre of mass in that
  /// window is at least bulkComShift x L.
  double bulkFraction = 0.2;
  double bulkComShift = 2e-3;
  /// The surface angle after failure is the free-surface slope (to the horizontal) at the
  /// first sample this many rad past the repose angle (fit: see docs/tilting-test.md).
  double afterFailure = 2.0 * 3.14159265358979323846 / 180.0;
};

// ---- samples and angles -------------------------------------------------------------------
/// One sample of the observables, at the end of a window (box frame: x along the base from
/// the pivot end, y normal to it).
struct TiltSample {
  double angle = 0.0;          ///< rad: the top of the box to the horizontal
  double time = 0.0;           ///< s since the tilting started
  double comAlong = 0.0;       ///< m: CoM displacement along the base since the start (x; < 0: downhill)
  double comNormal = 0.0;      ///< m: CoM displacement normal to the base (y)
  double kineticEnergy = 0.0;  ///< J per slice, relative to the box, at the sample instant
  double keMaxWindow = 0.0;    ///< largest mean KE per particle in the window / (m_mean g d_mean)
  double movedFraction = 0.0;  ///< mass fraction of the bed that moved > moveDisplacement d in the window
  double inMotionFraction = 0.0;  ///< mass fraction in motion (speed criterion) at the sample instant
  double surfaceSlope = 0.0;   ///< rad: fitted free-surface slope in the box frame, atan(dh/dx) (NaN: no fit)
  double surfaceAngle = 0.0;   ///< rad: free surface to the horizontal, angle + surfaceSlope
  double spilledFraction = 0.0;///< mass fraction of the bed that has left the box (cumulative)
  double spilledMass = 0.0;    ///< kg per slice
  std::size_t particles = 0;   ///< particles left in the box
  double hold = 0.0;           ///< s held at this angle (step-and-relax), 0 for continuous
  bool settled = true;         ///< the hold ended below the KE threshold (step-and-relax)
};

/// The scales the criteria are relative to.
struct TiltScales {
  double dMean = 0.0;       ///< m
  double bedHeight = 0.0;   ///< m, H: the mean height of the struck-off bed above the floor
  double bedLength = 0.0;   ///< m, L: the interior length along the base
  double gravity = 9.81;    ///< m/s^2
};

/// One detected angle and the criterion that produced it.
struct AngleEstimate {
  bool found = false;
  double angle = 0.0;       ///< rad
  std::size_t index = 0;    ///< sample index
  std::string criterion;    ///< the criterion's name and its thresholds, in words
};

struct TiltAngles {
  AngleEstimate heapFormation, repose, surfaceAfterFailure;
};

/// Finds the angles in a curve. `complete`: the curve has ended, so a candidate whose
/// sustain range runs past the last sample is judged on the samples there are (while the
/// run goes on such a candidate is not reported yet).
TiltAngles detectAngles(const std::vector<TiltSample>& curve, const TiltCriteria& c, const TiltScales& s,
                        bool complete = true);
/// The criteria in words (for the JSON and the docs).
std::string heapCriterionText(const TiltCriteria& c);
std::string reposeCriterionText(const TiltCriteria& c);
/// Why no IMSBC angle of repose is given: `missing` of `seeds` did not slide by `maxAngle` (rad).
std::string reposeNotGivenText(std::size_t missing, std::size_t seeds, double maxAngle);
std::string surfaceCriterionText(const TiltCriteria& c);

/// The displacement (m) over a window above which a particle counts as moved:
/// moveDisplacement d_mean, or, with movedSpeed > 0 in the continuous protocol, the smaller
/// of that and movedSpeed sqrt(g d_mean) x sampleAngle / rate.
double movedThreshold(const TiltProtocol& p, const TiltCriteria& c, double dMean, double gravity);
/// The time (s) over which the bulk-slide test judges a short window together with the
/// windows after it when the moved test has its speed floor: moveDisplacement d_mean /
/// (movedSpeed sqrt(g d_mean)); 0 without it.
double bulkComSpan(const TiltCriteria& c, const TiltScales& s);
struct TiltRequest;
/// The criteria a run uses: the request's, with movedSpeed 0 for step-and-relax (whose window
/// includes the hold, so a speed floor has no meaning there).
TiltCriteria effectiveCriteria(const TiltRequest& req);
/// The continuous protocol's window is `sampleAngle` of tilt, so it lasts sampleAngle / rate
/// seconds, and a particle counts as "moved" in it only at a mean speed above
/// movedThreshold / that time. When that speed is above the "in motion" speed (motionSpeed
/// sqrt(g d_mean)), which happens at fast rates with the speed floor off, a flow that the
/// curves show as in motion can pass the moved test unseen, and the angles found grow with
/// the rate and fall with a longer window (docs/tilting-test.md, "Window and rate"). Returns
/// the warning (naming the implied speed and the shortest window that avoids it), or nothing;
/// nothing for step-and-relax, whose window includes the hold.
std::optional<std::string> windowSpeedWarning(const TiltProtocol& p, const TiltCriteria& c, double dMean,
                                              double gravity);

// ---- statistics (studentT, sampleStats: stats.hpp) ---------------------------------------

/// Statistics of one angle over the seeds (rad). Seeds where it was not found are left out
/// of the statistics and reported as missing.
struct AngleStats {
  std::vector<std::optional<double>> perSeed;
  int count = 0;             ///< seeds where the angle was found
  double mean = 0.0, stdev = 0.0;  ///< sample standard deviation (n - 1); NaN for n < 2
  double ci95Low = 0.0, ci95High = 0.0, ci95Half = 0.0;  ///< mean -/+ t s / sqrt(n); NaN for n < 2
  std::string criterion;
  nlohmann::json toJson() const;  ///< degrees
  /// Every seed found the angle (and there was at least one). A seed that never reached it
  /// by the end of its tilt has an angle above that end: the mean of the others understates
  /// the whole, so the IMSBC figure and the assessment's simulated fact need all of them.
  bool everySeed() const { return count > 0 && static_cast<std::size_t>(count) == perSeed.size(); }
  /// A lower bound of the mean over all seeds (rad): each missing seed counted at `reached`,
  /// the angle its tilt ended at. NaN when no seed is given.
  double lowerBound(double reached) const;
};
AngleStats angleStats(const std::vector<std::optional<double>>& perSeed, const std::string& criterion);

// ---- the service ------------------------------------------------------------------------
struct TiltOutputSpec {
  bool snapshots = true;   ///< SVG snapshots at the critical angles
  int vtkFrames = 0;       ///< VTK frames per seed, evenly over the tilt (0: none)
};

/// A snapshot of the particles (box frame) for the pictures.
struct TiltSnapshot {
  double angle = 0.0;                 ///< rad
  std::vector<float> x, y, r;         ///< m, box frame
  std::vector<float> ke;              ///< largest KE in the window / (m g d_mean), per particle
};

/// Watches a run as it goes (front ends' live views). Optional and additive: the run's
/// results are bit-identical with or without an observer. Seeds may run side by side on
/// several threads, so calls for different seeds can come at the same time from different
/// threads (calls for one seed come from one thread, in order); seedIndex is the seed's
/// index in TiltRequest::seeds. The observer must not block for long and must hand the data
/// to its own thread itself (a GUI marshals to the GUI thread).
struct TiltObserver {
  virtual ~TiltObserver() = default;
  /// Every sample of the curve, as it is appended (the same values the result will hold).
  virtual void sample(std::size_t /*seedIndex*/, const TiltSample&) {}
  /// The particles now (box frame; ke: the largest KE since the last sample), at most every
  /// TiltRequest::frameInterval seconds of wall time per seed.
  virtual void frame(std::size_t /*seedIndex*/, double /*angle*/, const TiltSnapshot&) {}
};

struct TiltRequest {
  CaseSpec base;                      ///< world and fill (fill.seed is replaced per seed)
  TiltProtocol protocol;
  TiltCriteria criteria;
  std::vector<std::uint64_t> seeds{1, 2, 3};
  TiltOutputSpec output;
  std::string outDir;                 ///< "" : write nothing; else result.json, CSV, SVG, ...
  std::shared_ptr<TiltObserver> observer;  ///< null: none (no cost)
  double frameInterval = 1.0 / 30;    ///< s of wall time between observer frames (per seed; throttled in the runner)
  /// Interruption and resume (docs/robustness.md, "Interruption and resume"). When the run
  /// is cancelled, every unfinished seed's state at its last sample and the finished seeds'
  /// results are written to this file (atomically; "" : none), next to the finished seeds'
  /// outputs. A run that completes removes it.
  std::string checkpointPath;
  /// Continue from this checkpoint (written by an interrupted run of the same request;
  /// "" : start afresh). The results are bit-identical to an uninterrupted run's. A
  /// checkpoint of another case or options is refused (core::InputError naming the file).
  std::string resumeFrom;
};

struct TiltSeedResult {
  std::uint64_t seed = 0;
  std::size_t particles = 0;          ///< after the strike-off
  double mass = 0.0;                  ///< kg per slice
  double packingFraction = 0.0;
  TiltScales scales;
  std::vector<TiltSample> curve;
  std::vector<std::vector<double>> profiles;  ///< free-surface height per bin (m, box frame), per sample
  std::vector<double> profileX;       ///< bin centres, m
  TiltAngles angles;
  std::optional<TiltSnapshot> heapSnapshot, reposeSnapshot;
  double wallSeconds = 0.0;
  std::uint64_t steps = 0;
  bool stoppedEarly = false;          ///< stopped stopAfterFailure past the repose angle
  std::size_t coarseSteps = 0;        ///< coarse steps kept (step-and-relax, coarse_step_deg)
  double coarseRejectedAt = -1.0;     ///< rad: the tilt from which fine steps took over (-1: never)
  /// The largest particle overlap over the tilt (pair or grain on a wall) / the smaller
  /// diameter, and the tilt when it happened (rad); the fill is not included.
  double maxOverlapRatio = 0.0;
  double maxOverlapAngle = 0.0;
  /// The fastest normal approach of a touching contact over the tilt (m/s,
  /// core::StepEvents::maxApproachSpeed; the fill not included), the tilt when it happened
  /// (rad), and the steps that contact lasts, t_c(v)/dt (core::contactTimeAt; 0 when
  /// nothing approached): the check of the step against the impacts the seed had.
  double maxApproachSpeed = 0.0;
  double maxApproachAngle = 0.0;
  double fastestContactSteps = 0.0;
};

struct TiltResult {
  TiltProtocol protocol;
  TiltCriteria criteria;
  core::MaterialSpec material, wallMaterial;
  std::string caseFile;
  nlohmann::json caseDocument;        ///< the case as run (after --set edits)
  double timeStep = 0.0;              ///< s
  double contactTime = 0.0;           ///< s: the shortest t_c at impactSpeed, the step's basis
  double impactSpeed = 0.0;           ///< m/s: solver.impact_speed_m_s
  std::vector<std::array<double, 4>> wallSegments;  ///< box frame, m: ax, ay, bx, by
  bool complete = true;               ///< false: cancelled, only the finished seeds
  std::vector<TiltSeedResult> seeds;
  AngleStats heapFormation, repose, surfaceAfterFailure;
  std::vector<std::string> warnings;
  nlohmann::json toJson() const;      ///< the result.json document
};

/// Runs the test for every seed; writes into req.outDir if it is not empty (result.json,
/// curves_seed<S>.csv, profile_seed<S>.csv, com.svg, snapshot_<heap|repose>_seed<S>.svg,
/// frames/ on request). Cancel: throws Cancelled, keeping what finished (the finished seeds'
/// CSV files). Throws core::InputError for a bad request, core::RunError if a run fails.
TiltResult runTilt(const TiltRequest& req, ProgressSink& progress, const CancelToken& cancel);

/// Writes result.json, the CSV curves and the SVG pictures of `r` into `dir`.
void writeTiltOutputs(const TiltResult& r, const std::string& dir);

// ---- case files ---------------------------------------------------------------------------
/// A tilt case: a pour case (case_io.hpp) plus a "tilt" object (docs/input-format.md,
/// "Tilt cases"). Every problem in both parts is reported at once (core::InputError).
TiltRequest parseTiltCase(const nlohmann::json& doc, const std::string& file, const std::string& baseDir);
/// Reads the file, applies the --set edits, parses.
TiltRequest loadTiltCase(const std::string& path, const std::vector<std::string>& sets = {});

/// The front ends' overrides of a tilt case (CLI --protocol/--rate/--seeds/--threads, GUI
/// fields). A rate without a protocol selects the continuous protocol; seeds N means
/// fill.seed, fill.seed+1, ...; threads also edits the case document kept for the output.
struct TiltOverrides {
  std::optional<TiltProtocolKind> protocol;
  std::optional<double> rate;     ///< rad/s
  std::optional<int> seeds;       ///< >= 1
  std::optional<int> threads;     ///< >= 1
};
void applyTiltOverrides(TiltRequest& req, const TiltOverrides& o);

}  // namespace bulkshift::assess
