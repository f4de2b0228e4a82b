// The tilting-test services that the validation tests run only at full size: the
// calibration search (assess/calibrate.hpp, one and two parameters) and the rate study
// (assess/rate_study.hpp, convergence and table modes), driven end to end on a box of about
// 66 grains so that they are cheap enough for CI's sanitizer stage (label unit), where the
// validation tests that use them are too long to run (tests/CMakeLists.txt, sanitizer_long).
// With these cases, every line those validation tests execute is executed here or in another
// test of the stage (measured by scripts/sanitizer_coverage.sh: docs/robustness.md, "In CI").
//
// What is checked is the mechanics, not the physics (that is calibrate_test and
// tilt_rate_test, on the 300-grain box): the evaluation budget is kept, every evaluated value
// lies within its bounds, the best evaluation is the one with the smallest residual, the
// written files parse and say what the result says, the written material carries the best
// value, the bracket's step doubles and false position then lands inside the bracket, the
// convergence mode halves the rate, the table mode runs the given rates fastest first, and a
// cancel writes the evaluations so far marked incomplete. Each of these can fail. One case
// (the bracket) depends on where this box's angle lies against friction, which is fixed for
// a fixed seed; its messages print the path so that a change of the physics is seen as one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "bulkshift/assess/calibrate.hpp"
#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/assess/rate_study.hpp"
#include "bulkshift/core/vec.hpp"

using namespace bulkshift;
namespace fs = std::filesystem;

namespace {

std::string source(const std::string& rel) {
  const char* s = std::getenv("BULKSHIFT_SOURCE_DIR");
  return std::string(s ? s : ".") + "/" + rel;
}

/// The quick box at half its length and height (45 x 15 mm, about 66 grains of 2.5-3.5 mm),
/// softer (E = 0.2 MPa: a 1.9x longer time step) and turned twice as fast between holds,
/// one seed, 2 deg steps while the bed is quiet, tilted to 36 deg at most: about 1 s per tilting test.
assess::TiltRequest tinyBox(std::vector<std::string> sets = {}) {
  for (const char* s : {"/container/length_m=0.045", "/container/height_m=0.015", "/fill/height_m=0.015",
                        "/material/youngs_modulus_pa=2e5", "/tilt/step_rate_deg_per_s=50", "/tilt/seeds=1",
                        "/tilt/coarse_step_deg=2", "/tilt/max_angle_deg=36", "/solver/threads=1"})
    sets.emplace_back(s);
  return assess::loadTiltCase(source("examples/quick-tilt.json"), sets);
}

/// A low-friction material without rolling resistance: it fails early (about 20-30 deg
/// here), which keeps the runs short.
const std::vector<std::string> kLowFriction{"/material/friction=0.1", "/material/rolling_friction=0",
                                            "/contact/rolling=none"};

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("bulkshift-services-test-" + name);
  fs::remove_all(d);
  return d;
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream b;
  b << f.rdbuf();
  return nlohmann::json::parse(b.str());
}

double residualSize(const assess::CalibrationEvaluation& e, bool twoTargets) {
  double r = std::fabs(e.reposeResidual);
  if (twoTargets) r = std::max(r, std::fabs(e.heapResidual));
  return std::isnan(r) ? INFINITY : r;
}

/// The invariants of a finished calibration and of its files.
void expectConsistentCalibration(const assess::CalibrationRequest& req, const assess::CalibrationResult& r,
                                 const fs::path& dir) {
  ASSERT_FALSE(r.evaluations.empty());
  EXPECT_LE(static_cast<int>(r.evaluations.size()), req.maxEvaluations);
  ASSERT_LT(r.best, r.evaluations.size());
  const bool two = req.targetHeap.has_value();
  for (const auto& e : r.evaluations) {
    ASSERT_EQ(e.values.size(), req.vary.size());
    for (std::size_t i = 0; i < e.values.size(); ++i) {
      EXPECT_GE(e.values[i], req.vary[i].lo);
      EXPECT_LE(e.values[i], req.vary[i].hi);
    }
    EXPECT_LE(residualSize(r.evaluations[r.best], two), residualSize(e, two));
  }
  EXPECT_FALSE(r.status.empty());
  if (r.converged) {
    EXPECT_LE(residualSize(r.evaluations[r.best], two), req.tolerance);
  }
  // calibration.json says what the result says
  const auto j = readJson(dir / "calibration.json");
  EXPECT_EQ(j.at("complete"), true);
  EXPECT_EQ(j.at("converged"), r.converged);
  EXPECT_EQ(j.at("evaluations").size(), r.evaluations.size());
  EXPECT_EQ(j.at("best_evaluation"), r.best);
  // the written material carries the best values
  const auto mat = assess::loadMaterialFile((dir / "calibrated-material.json").string());
  for (std::size_t i = 0; i < req.vary.size(); ++i)
    EXPECT_EQ(assess::getCalibrationParameter(mat, req.vary[i].parameter), r.evaluations[r.best].values[i]);
  EXPECT_TRUE(fs::exists(dir / "final" / "result.json"));
}

/// Runs the calibration into a fresh folder `name` and checks it and its files.
assess::CalibrationResult runAndCheck(assess::CalibrationRequest& req, const std::string& name) {
  const fs::path dir = freshDir(name);
  req.outDir = dir.string();
  assess::NullProgress p;
  assess::CancelToken c;
  auto r = assess::runCalibration(req, p, c);
  expectConsistentCalibration(req, r, dir);
  return r;
}

/// Cancels the run at the first progress report whose stage starts with `prefix`.
class CancelAtStage final : public assess::ProgressSink {
 public:
  CancelAtStage(assess::CancelToken& t, std::string prefix) : token_(t), prefix_(std::move(prefix)) {}
  void progress(double, std::string_view stage) override {
    if (stage.substr(0, prefix_.size()) == prefix_) token_.cancel();
  }

 private:
  assess::CancelToken& token_;
  std::string prefix_;
};

}  // namespace

TEST(CalibrationService, OneParameterSearchKeepsItsBudgetAndWritesItsFiles) {
  assess::CalibrationRequest req;
  req.tilt = tinyBox(kLowFriction);
  req.measuredRepose = 24.0 * core::kDegToRad;
  req.vary = {{assess::CalibrationParameter::Friction, 0.0, 0.6}};
  req.maxEvaluations = 3;
  const auto r = runAndCheck(req, "one");
  EXPECT_DOUBLE_EQ(r.targetRepose, req.measuredRepose);  // a tilting-box value: not converted
}

TEST(CalibrationService, TwoParameterSearchKeepsItsBudgetAndWritesItsFiles) {
  // Broyden's method from a finite-difference Jacobian: the base point and one step per
  // parameter, then (budget allowing) Broyden steps.
  assess::CalibrationRequest req;
  req.tilt = tinyBox({"/material/friction=0.2", "/material/rolling_friction=0.02"});
  req.measuredRepose = 26.0 * core::kDegToRad;
  req.targetHeap = 22.0 * core::kDegToRad;
  req.vary = {{assess::CalibrationParameter::Friction, 0.0, 0.8},
              {assess::CalibrationParameter::RollingFriction, 0.0, 0.3}};
  req.maxEvaluations = 4;  // the Jacobian's three, then one Broyden step
  const auto r = runAndCheck(req, "two");
  EXPECT_EQ(r.parameterUncertainty.size(), 2u);
}

TEST(CalibrationService, CancelledSearchWritesTheEvaluationsSoFarMarkedIncomplete) {
  // A shipboard (cone) measurement, converted first: alpha_t = alpha_s + 3 deg (IMSBC
  // Appendix 2, 2.2; unverified, rules.md 1.8 [R]).
  assess::CalibrationRequest req;
  req.tilt = tinyBox(kLowFriction);
  req.measuredRepose = 21.0 * core::kDegToRad;
  req.method = assess::ReposeMethod::Shipboard;
  req.vary = {{assess::CalibrationParameter::Friction, 0.0, 0.6}};
  req.maxEvaluations = 6;
  const fs::path dir = freshDir("cancel");
  req.outDir = dir.string();
  assess::CancelToken c;
  CancelAtStage p(c, "evaluation 2 ");  // the first evaluation finished, the second begun
  EXPECT_THROW(assess::runCalibration(req, p, c), assess::Cancelled);
  const auto j = readJson(dir / "calibration.json");
  EXPECT_EQ(j.at("complete"), false);
  EXPECT_EQ(j.at("evaluations").size(), 1u);
  EXPECT_EQ(j.at("measured_method"), "shipboard");
  EXPECT_NEAR(j.at("target_repose_deg").get<double>(), 24.0, 1e-9);
  EXPECT_TRUE(j.contains("conversion"));
  EXPECT_FALSE(fs::exists(dir / "calibrated-material.json"));  // nothing that looks finished
}

TEST(RateStudyService, ConvergenceModeHalvesTheRateAndWritesItsFiles) {
  assess::RateStudyRequest req;
  req.base = tinyBox(kLowFriction);
  req.rates = {32.0 * core::kDegToRad};
  req.converge = true;
  req.maxRates = 2;
  req.includeStep = true;
  const fs::path dir = freshDir("rate");
  req.outDir = dir.string();
  assess::NullProgress p;
  assess::CancelToken c;
  const auto r = assess::runRateStudy(req, p, c);
  ASSERT_EQ(r.points.size(), 3u);  // 32 and 16 deg/s, then the step-and-relax limit
  EXPECT_DOUBLE_EQ(r.points[0].rate, 32.0 * core::kDegToRad);
  EXPECT_DOUBLE_EQ(r.points[1].rate, 16.0 * core::kDegToRad);
  EXPECT_EQ(r.points[2].rate, 0.0);
  EXPECT_TRUE(r.converge);
  if (r.converged) {
    EXPECT_LE(std::fabs(r.points[0].repose.mean - r.points[1].repose.mean), req.tolerance);
    EXPECT_DOUBLE_EQ(r.convergedRate, r.points[0].rate);
  } else {
    EXPECT_TRUE(std::isnan(r.convergedRate));
  }
  for (const auto& pt : r.points) {
    ASSERT_EQ(pt.flowPerSeed.size(), 1u);
    ASSERT_EQ(pt.result.seeds.size(), 1u);
  }
  const auto j = readJson(dir / "rate_study.json");
  EXPECT_EQ(j.at("converged"), r.converged);
  for (const char* f : {"rate_study.csv", "rate_com.svg", "rate_angles.svg"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
}

TEST(CalibrationService, OneParameterBracketDoublesItsStepThenFalsePositionMeetsTheTolerance) {
  // A target the first steps do not reach: the bracket search doubles its step until the
  // residual changes sign, then false position (Illinois) narrows the bracket to the
  // tolerance. Friction starts at 0.02 in [0, 0.2], so the first step is
  // h = max(0.5 x 0.02, 0.1 x 0.2) = 0.02 and the next 0.04. The tolerance is wide (2 deg)
  // because a 66-grain angle moves in steps of the tilt step and with the packing; what is
  // checked is the path the search takes, which is deterministic for a fixed seed (the
  // messages print it: friction -> angle of repose of every evaluation).
  assess::CalibrationRequest req;
  req.tilt = tinyBox({"/material/friction=0.02", "/material/rolling_friction=0", "/contact/rolling=none"});
  req.measuredRepose = 24.0 * core::kDegToRad;
  req.tolerance = 2.0 * core::kDegToRad;
  req.vary = {{assess::CalibrationParameter::Friction, 0.0, 0.2}};
  req.maxEvaluations = 10;
  const auto r = runAndCheck(req, "bracket");
  std::string path;  // mu -> repose angle of every evaluation, for the failure messages
  for (const auto& ev : r.evaluations)
    path += " " + std::to_string(ev.values[0]) + " -> " + std::to_string(ev.repose.mean * core::kRadToDeg) + " deg;";
  ASSERT_GE(r.evaluations.size(), 4u) << r.status << ":" << path;
  const auto& e = r.evaluations;
  // The first two evaluations fall short of the target on the same side: the step doubles.
  ASSERT_LT(e[0].reposeResidual, 0.0) << "the target must lie beyond the first step for this test:" << path;
  ASSERT_LT(e[1].reposeResidual, 0.0) << "the target must lie beyond the first step for this test:" << path;
  EXPECT_NEAR(e[1].values[0] - e[0].values[0], 0.02, 1e-12);
  EXPECT_NEAR(e[2].values[0] - e[1].values[0], 0.04, 1e-12);
  // The evaluation that brackets the target, then a point strictly inside the bracket.
  std::size_t k = 2;
  while (k < e.size() && e[k].reposeResidual < 0.0) ++k;
  ASSERT_LT(k + 1, e.size()) << "no bracket then false-position step: " << r.status << ":" << path;
  EXPECT_GT(e[k + 1].values[0], e[k - 1].values[0]);
  EXPECT_LT(e[k + 1].values[0], e[k].values[0]);
  EXPECT_TRUE(r.converged) << r.status << ":" << path;
  EXPECT_EQ(r.status, "converged");
  ASSERT_EQ(r.parameterUncertainty.size(), 1u);
}

TEST(RateStudyService, TableModeRunsTheGivenRatesFastestFirst) {
  // Without the convergence mode the study runs exactly the rates given, fastest first
  // whatever their order on the command line, and says "done".
  assess::RateStudyRequest req;
  req.base = tinyBox(kLowFriction);
  req.rates = {16.0 * core::kDegToRad, 32.0 * core::kDegToRad};
  const fs::path dir = freshDir("rate-table");
  req.outDir = dir.string();
  assess::NullProgress p;
  assess::CancelToken c;
  const auto r = assess::runRateStudy(req, p, c);
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_DOUBLE_EQ(r.points[0].rate, 32.0 * core::kDegToRad);
  EXPECT_DOUBLE_EQ(r.points[1].rate, 16.0 * core::kDegToRad);
  EXPECT_FALSE(r.converge);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.status, "done");
  const auto j = readJson(dir / "rate_study.json");
  ASSERT_EQ(j.at("points").size(), 2u);
  EXPECT_EQ(j.at("status"), "done");
}

// A study of one rate draws that rate's angles as dots in rate_angles.svg (one per angle
// found); a line through one point draws nothing, and the plot used to be empty.
TEST(RateStudyService, ASingleRateIsPlottedAsDots) {
  assess::RateStudyRequest req;
  req.base = tinyBox(kLowFriction);
  req.rates = {32.0 * core::kDegToRad};
  const fs::path dir = freshDir("rate-one");
  req.outDir = dir.string();
  assess::NullProgress p;
  assess::CancelToken c;
  const auto r = assess::runRateStudy(req, p, c);
  ASSERT_EQ(r.points.size(), 1u);
  const int found = (r.points[0].heap.count > 0) + (r.points[0].repose.count > 0);
  ASSERT_GT(found, 0) << "the tiny low-friction box must find an angle for this test";
  std::ifstream in(dir / "rate_angles.svg");
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  int dots = 0;
  for (std::size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) ++dots;
  EXPECT_EQ(dots, found) << svg;
}

// Each seed's largest overlap over the tilt (TiltSeedResult::maxOverlapRatio) goes to
// result.json with the tilt it happened at, and a warning says so above
// /solver/overlap_warning, on either side of the threshold.
TEST(TiltService, ReportsEachSeedsLargestOverlap) {
  auto run = [](const std::string& name, std::vector<std::string> sets) {
    assess::TiltRequest req = tinyBox(std::move(sets));
    req.outDir = freshDir(name).string();
    assess::NullProgress p;
    assess::CancelToken c;
    assess::TiltResult r = assess::runTilt(req, p, c);  // before the file is read
    return std::make_pair(std::move(r), readJson(fs::path(req.outDir) / "result.json"));
  };
  auto warned = [](const assess::TiltResult& r) {
    for (const auto& w : r.warnings)
      if (w.find("max overlap ") != std::string::npos) return true;
    return false;
  };
  std::vector<std::string> sets = kLowFriction;
  const auto [r, j] = run("overlap", sets);
  ASSERT_EQ(r.seeds.size(), 1u);
  const auto& s = r.seeds[0];
  EXPECT_GT(s.maxOverlapRatio, 0.0);
  EXPECT_LT(s.maxOverlapRatio, 0.5);
  EXPECT_GE(s.maxOverlapAngle, 0.0);
  EXPECT_LE(s.maxOverlapAngle, s.curve.back().angle + 1e-12);
  EXPECT_EQ(j.at("seeds").at(0).at("max_overlap_ratio").get<double>(), s.maxOverlapRatio);
  EXPECT_NEAR(j.at("seeds").at(0).at("max_overlap_angle_deg").get<double>(), s.maxOverlapAngle * core::kRadToDeg, 1e-8);
  const bool above = s.maxOverlapRatio > 0.04;  // the quick box's own threshold
  EXPECT_EQ(warned(r), above);
  sets.push_back("/solver/overlap_warning=" + std::to_string(above ? 0.5 : 0.5 * s.maxOverlapRatio));
  const auto [r2, j2] = run("overlap-other-side", sets);
  EXPECT_EQ(r2.seeds.at(0).maxOverlapRatio, s.maxOverlapRatio) << "the threshold changes the warning only";
  EXPECT_EQ(warned(r2), !above);
  std::printf("largest overlap %.3e of a diameter at %.2f deg (warned at 0.04: %d)\n", s.maxOverlapRatio,
              s.maxOverlapAngle * core::kRadToDeg, above ? 1 : 0);
  // The fastest approach of a contact over the tilt, with its tilt, and the steps that contact
  // lasts: t_c(v)/dt, t_c(v) = t_c(v_ref) (v/v_ref)^-1/5 (tolerance 1e-9 relative: rounding).
  // The quick box keeps the automatic step (t_c(1 m/s)/50, Rayleigh-capped or not): the
  // steps are checked against the model's own t_c and dt, as recompiled here.
  const auto& sj = j.at("seeds").at(0);
  ASSERT_GT(s.maxApproachSpeed, 0.0);
  EXPECT_LT(s.maxApproachSpeed, 1.0) << "a slow tilt of a small box";
  EXPECT_EQ(sj.at("max_approach_speed_m_s").get<double>(), s.maxApproachSpeed);
  EXPECT_NEAR(sj.at("max_approach_angle_deg").get<double>(), s.maxApproachAngle * core::kRadToDeg, 1e-8);
  EXPECT_LE(s.maxApproachAngle, s.curve.back().angle + 1e-12);
  const double tc = r.contactTime * std::pow(s.maxApproachSpeed / r.impactSpeed, -0.2);
  EXPECT_NEAR(s.fastestContactSteps, tc / r.timeStep, 1e-9 * s.fastestContactSteps);
  EXPECT_EQ(sj.at("fastest_contact_steps").get<double>(), s.fastestContactSteps);
  bool approachWarned = false;
  for (const auto& w : r.warnings) approachWarned |= w.find("fastest approach ") != std::string::npos;
  EXPECT_EQ(approachWarned, s.fastestContactSteps < core::kSafeContactTimeFraction);
  std::printf("fastest approach %.3g m/s at %.2f deg: %.1f steps a contact\n", s.maxApproachSpeed,
              s.maxApproachAngle * core::kRadToDeg, s.fastestContactSteps);
}
