#pragma once
/// \file calibrate.hpp
/// Calibration of the DEM material to a measured angle of repose (issue 3;
/// docs/tilting-test.md, "Calibration").
///
/// The virtual tilting-box test (tilt.hpp) is run over a search in one or two material
/// parameters (sliding friction mu, rolling resistance mu_r, restitution e) until the mean
/// over the seeds of its angle of repose (and, with two parameters, of its heap-formation
/// angle) is within a tolerance of the measured value. Every evaluation uses the same seeds
/// (common random numbers: the packings differ only through the material), so the angle is a
/// deterministic, piecewise-constant function of the parameters with steps of the tilt
/// resolution, and the search is a root find on it:
///  - one parameter: bracketing (steps that double until the sign changes or a bound is
///    reached) then the Illinois variant of false position;
///  - two parameters: Broyden's method from a finite-difference Jacobian, steps clipped to
///    the bounds and halved when they do not reduce the larger residual.
/// A measured shipboard (cone) angle is converted to the tilting-box value first
/// (alpha_t = alpha_s + 3 deg, IMSBC Appendix 2, 2.2: unverified, rules.md 1.8 [R]); the
/// result says so.
///
/// Units: SI and radians in this API; degrees only at the JSON/CLI edge.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bulkshift/assess/tilt.hpp"

namespace bulkshift::assess {

enum class CalibrationParameter { Friction, RollingFriction, Restitution };

/// "friction", "rolling_friction", "restitution".
std::string calibrationParameterName(CalibrationParameter p);
/// Parses one of those names; nullopt for anything else.
std::optional<CalibrationParameter> parseCalibrationParameter(const std::string& s);

enum class ReposeMethod {
  TiltingBox,  ///< IMSBC Appendix 2, 2.1: used as it is
  Shipboard,   ///< IMSBC Appendix 2, 2.2 (cone): converted, alpha_t = alpha_s + 3 deg (unverified)
};

struct CalibrationVariable {
  CalibrationParameter parameter = CalibrationParameter::RollingFriction;
  double lo = 0.0, hi = 1.0;   ///< search bounds (dimensionless)
};

struct CalibrationRequest {
  TiltRequest tilt;                       ///< the test: case, protocol, criteria, seeds; outDir unused
  double measuredRepose = 0.0;            ///< rad, as measured
  ReposeMethod method = ReposeMethod::TiltingBox;
  std::optional<double> targetHeap;       ///< rad, the heap-formation angle to match (two parameters)
  std::vector<CalibrationVariable> vary;  ///< as many as targets: one (repose) or two (repose, heap)
  double tolerance = 0.5 * 3.14159265358979323846 / 180.0;  ///< rad, on each seed-mean angle
  int maxEvaluations = 12;                ///< tilt tests (each over all seeds), >= 2
  std::string outDir;                     ///< "" : write nothing; else calibrated-material.json, calibration.json, final/
};

/// One evaluation: the parameter values and the angles it gave.
struct CalibrationEvaluation {
  std::vector<double> values;             ///< per variable
  AngleStats repose, heap;
  double reposeResidual = 0.0;            ///< rad: mean - target (NaN if not found in every seed)
  double heapResidual = 0.0;              ///< rad (two targets only)
  double wallSeconds = 0.0;
};

struct CalibrationResult {
  CalibrationRequest request;             ///< (tilt.base.document kept for the output)
  double targetRepose = 0.0;              ///< rad, tilting-box value after the conversion
  bool converged = false;                 ///< every residual within the tolerance
  std::string status;                     ///< "converged", or why not (in words)
  std::vector<CalibrationEvaluation> evaluations;
  std::size_t best = 0;                   ///< index of the evaluation taken
  core::MaterialSpec material;            ///< the calibrated particle material
  /// Uncertainty of the matched angles: the 95 % half-width of the seed mean at the best
  /// point (t s / sqrt(n)), and the parameter uncertainty it implies through the local slope
  /// d(angle)/d(parameter) of the last bracket or Jacobian (NaN when unknown).
  double reposeUncertainty = 0.0, heapUncertainty = 0.0;
  std::vector<double> parameterUncertainty;
  TiltResult finalTest;                   ///< the test at the best point
  nlohmann::json toJson() const;          ///< calibration.json (degrees)
};

/// Runs the search; writes into req.outDir when it is not empty. Throws core::InputError for
/// a bad request (the pointer names the option or field), Cancelled when cancelled (the
/// evaluations so far are written to calibration.json with "complete": false).
CalibrationResult runCalibration(const CalibrationRequest& req, ProgressSink& progress, const CancelToken& cancel);

/// Applies a parameter value to a material (friction sets mu_s = mu_d).
void setCalibrationParameter(core::MaterialSpec& m, CalibrationParameter p, double value);
double getCalibrationParameter(const core::MaterialSpec& m, CalibrationParameter p);

}  // namespace bulkshift::assess
