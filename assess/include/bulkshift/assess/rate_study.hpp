#pragma once
/// \file rate_study.hpp
/// The tilting test against the tilt rate (issue 3; docs/tilting-test.md, "Rate study").
///
/// The same test (case, seeds, criteria) is run with the continuous protocol at several
/// rates, optionally with the step-and-relax protocol as the quasi-static limit, and the
/// angles and the flow after the first critical angle are compared: the seed's Fig. 2 shows
/// more flow after the heap-formation angle at fast rates. In convergence mode the rate is
/// halved from the first one until both seed-mean angles change by less than a tolerance
/// between successive rates.
///
/// Units: SI and radians; degrees only at the JSON/CLI edge.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bulkshift/assess/tilt.hpp"

namespace bulkshift::assess {

struct RateStudyRequest {
  TiltRequest base;                 ///< the test; its protocol settings other than kind/rate are kept
  std::vector<double> rates;        ///< rad/s (run fastest first); convergence mode: the first only
  bool converge = false;            ///< halve the rate until the angles settle
  double tolerance = 0.5 * 3.14159265358979323846 / 180.0;  ///< rad, convergence on both seed-mean angles
  double minRate = 0.05 * 3.14159265358979323846 / 180.0;   ///< rad/s, convergence mode stops here
  int maxRates = 8;                 ///< convergence mode: at most this many rates
  bool includeStep = false;         ///< also run the step-and-relax protocol (the quasi-static limit)
  /// Flow after the first critical angle: the downhill CoM shift (along the base) between
  /// the heap-formation angle and this many rad past it, per seed, in d_mean.
  double flowWindow = 3.0 * 3.14159265358979323846 / 180.0;
  std::string outDir;               ///< "" : nothing written; else rate_study.json/.csv, rate_com.svg, rate_angles.svg
};

struct RatePoint {
  double rate = 0.0;                ///< rad/s; 0: step-and-relax
  AngleStats heap, repose, surface;
  std::vector<double> flowPerSeed;  ///< d_mean; NaN where the heap angle was not found
  double flowMean = 0.0;            ///< d_mean, over the seeds where it was found (NaN if none)
  TiltResult result;                ///< the curves (for the plots)
};

struct RateStudyResult {
  std::vector<RatePoint> points;    ///< in the order run
  bool converge = false;
  bool converged = false;           ///< convergence mode: the last two rates agree within the tolerance
  double convergedRate = 0.0;       ///< rad/s: the faster of the two that agree (NaN if not converged)
  std::string status;
  double tolerance = 0.0;
  nlohmann::json toJson() const;    ///< rate_study.json (degrees)
};

RateStudyResult runRateStudy(const RateStudyRequest& req, ProgressSink& progress, const CancelToken& cancel);

/// The downhill CoM shift along the base between angle a and angle a + window, d_mean units
/// (linear interpolation of the curve; NaN when the curve does not reach a + window).
double flowAfter(const TiltSeedResult& s, double a, double window);

}  // namespace bulkshift::assess
