#pragma once
/// \file tilt_session.hpp
/// The tilting-box test run seed by seed, for front ends that show results as they come
/// (bulkshift-gui's tilting-box page) and keep what finished when the user cancels.
///
/// Each seed's run depends only on the request and its seed (runTilt compiles the same
/// model for every seed; the seed index only labels the progress), so running the seeds
/// one at a time gives the same per-seed results as one runTilt over all of them; the
/// statistics are then taken over the seeds that finished.
#include <functional>
#include <optional>

#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/rules/svg_plot.hpp"

namespace bulkshift::assess {

/// Called after every finished seed with the result so far (statistics over the finished
/// seeds, complete = false until the last one).
using TiltSeedCallback = std::function<void(const TiltResult& soFar)>;

/// Runs req.seeds one at a time (runTilt with one seed each), calling onSeed after each.
/// Progress fractions and "seed k/n ..." stage labels cover the whole run. On cancel it
/// returns the finished seeds (complete = false, possibly none) instead of throwing
/// Cancelled; `cancelled` (if given) is set. Writes into req.outDir at the end if it is not
/// empty (also a partial result). Throws core::InputError / core::RunError as runTilt.
TiltResult runTiltBySeed(const TiltRequest& req, ProgressSink& progress, const CancelToken& cancel,
                         const TiltSeedCallback& onSeed = {}, bool* cancelled = nullptr);

/// The CoM displacement against tilt angle of every finished seed (the plot of com.svg,
/// seed paper Fig. 2): downhill along the base solid, normal to it dashed, in mm, with
/// markers at the mean heap-formation and repose angles and, if given, at `currentAngle`
/// (rad; the angle a running seed has reached).
rules::svg::LinePlot tiltComPlot(const TiltResult& r, std::optional<double> currentAngle = std::nullopt);

/// The parts of a result.json document (TiltResult::toJson) a front end shows again after
/// reopening a saved project: protocol, per-seed curves (angle, time, CoM, kinetic energy,
/// moved and in-motion fractions, surface angle, particles) and angles, the statistics
/// (recomputed), warnings. Snapshots, profiles and wall segments are not in the document.
/// Throws core::InputError naming the pointer of a malformed part.
TiltResult tiltResultFromJson(const nlohmann::json& j);

}  // namespace bulkshift::assess
