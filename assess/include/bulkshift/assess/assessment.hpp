#pragma once
/// \file assessment.hpp
/// The assessment service: a loading condition in, the facts the rule catalogue names
/// computed (hydrostatics, IS Code, weather criterion, Grain Code, IMSBC cargo facts, and,
/// when simulated, the virtual tilting test and the coupled roll), the rules evaluated, the
/// report model out, written as report.html and report.json (docs/user-guide.md,
/// docs/loading-condition.md).
#include <string>
#include <vector>

#include "bulkshift/assess/condition.hpp"
#include "bulkshift/assess/progress.hpp"
#include "bulkshift/rules/facts.hpp"
#include "bulkshift/rules/report.hpp"

namespace bulkshift::assess {

enum class ReportFormat { Html, Json, Pdf };

struct AssessmentRequest {
  LoadingCondition condition;
  std::vector<ReportFormat> formats{ReportFormat::Html, ReportFormat::Json};
  SimulateMode simulate = SimulateMode::None;
  std::string outDir;                  ///< "" : write nothing
  std::string catalogueRoot;           ///< "" : rules::Catalogue::defaultRoot()
  std::string toolVersion = "unknown";
  std::string date;                    ///< report date ("" : the condition's date, else "not stated")
  int threads = 0;                     ///< DEM threads for simulations (0: the cases')
  bool callerWritesPdf = false;        ///< report.pdf is the caller's (rendered through Qt): not removed as stale
};

/// What the computation found besides the report (for the CLI summary and the tests).
struct AssessmentDetails {
  double displacement = 0.0;           ///< kg
  double draft = 0.0;                  ///< m
  double kgSolid = 0.0, kgFluid = 0.0; ///< m
  double gmSolid = 0.0, gmFluid = 0.0; ///< m
  double freeSurfaceMoment = 0.0;      ///< kg m
  double deckEdgeImmersion = 0.0;      ///< rad
  std::optional<double> floodingAngle; ///< rad
  IsCodeCriteria isCode;
  WeatherCriterion weather;
  double phi1 = 0.0, rollPeriod = 0.0; ///< rad, s (rules::rollAngle)
  GrainHeel grain;
  std::vector<HoldFill> fills;         ///< per hold
  std::vector<VolumetricHeelingMoment> vhm;  ///< per hold (vhm 0 when none is assumed)
  std::vector<std::pair<double, double>> curve;  ///< (heel rad, GZ m) every 1 deg (or the tables' points)
  std::vector<std::string> notes;      ///< what was assumed, per fact
  std::vector<std::string> warnings;
};

struct AssessmentResult {
  rules::Report report;
  rules::FactSheet facts;
  AssessmentDetails details;
  std::vector<std::string> written;    ///< files written
  std::vector<std::string> removed;    ///< an earlier run's reports in formats not asked for, removed
};

/// The facts and details of a condition without simulations or rules (what the tests check).
/// The weather criterion's tables come from the catalogue at catalogueRoot ("" : the default),
/// the one whose rules the assessment evaluates. Throws core::InputError for an impossible
/// condition (e.g. a displacement the hull cannot float).
AssessmentResult computeFacts(const LoadingCondition& c, const std::string& catalogueRoot = "");

struct RollResult;

/// The facts a coupled roll gives the rules: roll.expected_amplitude_deg (its mean amplitude),
/// roll.shift_heel_deg and capsize.m1_margin (M1 after the simulated shift; with no
/// equilibrium below the limiting angle, the limit and -1: a capsize in the shift),
/// capsize.m2_energy_margin_min and capsize.m3_amplitude_ratio_min. A value that is not finite
/// is left out (its rules then MANUAL) with a warning; `source` names the run in each fact.
void setRollFacts(const RollResult& roll, const std::string& source, rules::FactSheet& facts,
                  std::vector<std::string>& warnings);

/// Runs the assessment; writes the requested formats into req.outDir (atomically). PDF is
/// not available in this build (throws core::InputError saying so before any work). Throws
/// core::InputError, core::RunError, rules::CatalogueError, Cancelled.
AssessmentResult runAssessment(const AssessmentRequest& req, ProgressSink& progress, const CancelToken& cancel);

/// An SVG plot of the GZ curve with lw1, lw2, the grain heeling-arm line and the IS Code
/// angles (30, 40 deg, theta_f, phi0, phi2) marked.
std::string gzCriteriaSvg(const AssessmentDetails& d, const std::vector<std::pair<double, double>>& curve);

}  // namespace bulkshift::assess
