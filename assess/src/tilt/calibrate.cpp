// Calibration of mu / mu_r / e to a measured angle of repose (calibrate.hpp): a root find
// over repeated virtual tilting-box tests with common seeds.
#include "bulkshift/assess/calibrate.hpp"
#include "bulkshift/assess/output_dir.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string_view>

#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/core/checkpoint.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/core/vec.hpp"
#include "tilt_internal.hpp"
#include "../num_text.hpp"

namespace bulkshift::assess {

namespace fs = std::filesystem;
using core::kDegToRad;
using core::kRadToDeg;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The shipboard-to-tilting-box conversion, alpha_t = alpha_s + 3 deg (IMSBC App. 2, 2.2;
/// rules.md 1.8: the "+3 deg" is [R], not confirmed by any text copy).
constexpr double kShipboardOffset = 3.0 * kDegToRad;

std::string fmtNum(double x, const char* f = "%.4g") { return detail::printNum(x, f); }

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
nlohmann::json deg(double x) { return num(std::isfinite(x) ? std::round(x * kRadToDeg * 1e9) / 1e9 : x); }

/// Maps the progress of one evaluation into the whole search.
class EvalProgress final : public ProgressSink {
 public:
  EvalProgress(ProgressSink& outer, int index, int total, std::string label)
      : outer_(outer), index_(index), total_(total), label_(std::move(label)) {}
  void progress(double fraction, std::string_view stage) override {
    outer_.progress((index_ + std::clamp(fraction, 0.0, 1.0)) / total_,
                    "evaluation " + std::to_string(index_ + 1) + " (" + label_ + ") " + std::string(stage));
  }
  void warning(std::string_view message) override { outer_.warning(message); }

 private:
  ProgressSink& outer_;
  int index_, total_;
  std::string label_;
};

class Search {
 public:
  Search(const CalibrationRequest& req, ProgressSink& progress, const CancelToken& cancel)
      : req_(req), progress_(progress), cancel_(cancel) {
    r_.request = req;
    r_.targetRepose = req.measuredRepose + (req.method == ReposeMethod::Shipboard ? kShipboardOffset : 0.0);
  }

  CalibrationResult run() {
    const std::size_t nv = req_.vary.size();
    std::vector<double> x0(nv);
    for (std::size_t i = 0; i < nv; ++i)
      x0[i] = std::clamp(getCalibrationParameter(req_.tilt.base.world.materials.at(0), req_.vary[i].parameter),
                         req_.vary[i].lo, req_.vary[i].hi);
    if (nv == 1) oneDimensional(x0[0]);
    else twoDimensional(x0);
    finish();
    return std::move(r_);
  }

  /// What the search has so far (after a cancel): the best evaluation taken.
  CalibrationResult partial() {
    r_.status = "cancelled after " + std::to_string(r_.evaluations.size()) + " evaluation(s)";
    finish();
    return std::move(r_);
  }

 private:
  const CalibrationRequest& req_;
  ProgressSink& progress_;
  const CancelToken& cancel_;
  CalibrationResult r_;
  TiltResult bestTest_;
  double bestScore_ = std::numeric_limits<double>::infinity();
  std::vector<double> slope_;  // d(angle)/d(parameter) per variable, last known (1-D); or via J (2-D)
  std::array<std::array<double, 2>, 2> jInv_{};
  bool haveJInv_ = false;

  int evaluationsLeft() const { return req_.maxEvaluations - static_cast<int>(r_.evaluations.size()); }

  std::string label(const std::vector<double>& x) const {
    std::string s;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!s.empty()) s += ", ";
      s += calibrationParameterName(req_.vary[i].parameter) + " " + fmtNum(x[i]);
    }
    return s;
  }

  /// The residual of a stats object: mean - target when the angle was found in every seed;
  /// when it was found in no seed, the material held to the end of the tilt: the angle is
  /// above max_angle, so the residual counts as (max_angle - target) + 1 deg, signed right.
  double residual(const AngleStats& a, double target, std::size_t seeds) const {
    if (a.count == static_cast<int>(seeds)) return a.mean - target;
    if (a.count == 0) return req_.tilt.protocol.maxAngle - target + 1.0 * kDegToRad;
    return kNaN;  // found in some seeds only: the mean is not comparable
  }

  /// Score: the largest residual over the tolerance (<= 1: converged); NaN residuals last.
  double score(const CalibrationEvaluation& e) const {
    double s = std::fabs(e.reposeResidual);
    if (req_.targetHeap) s = std::max(s, std::fabs(e.heapResidual));
    return std::isfinite(s) ? s / req_.tolerance : std::numeric_limits<double>::infinity();
  }

  const CalibrationEvaluation& evaluate(const std::vector<double>& x) {
    if (cancel_.cancelled()) throw Cancelled{};
    TiltRequest t = req_.tilt;
    t.outDir.clear();
    auto& mats = t.base.world.materials;
    // With no wall material of its own the walls use the particle material and follow it
    // (calibration.json: walls_share_particle_material).
    for (std::size_t i = 0; i < x.size(); ++i) setCalibrationParameter(mats.at(0), req_.vary[i].parameter, x[i]);
    EvalProgress p(progress_, static_cast<int>(r_.evaluations.size()), req_.maxEvaluations, label(x));
    const auto t0 = std::chrono::steady_clock::now();
    TiltResult tr = runTilt(t, p, cancel_);
    CalibrationEvaluation e;
    e.values = x;
    e.repose = tr.repose;
    e.heap = tr.heapFormation;
    e.reposeResidual = residual(tr.repose, r_.targetRepose, tr.seeds.size());
    e.heapResidual = req_.targetHeap ? residual(tr.heapFormation, *req_.targetHeap, tr.seeds.size()) : 0.0;
    e.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r_.evaluations.push_back(e);
    const double sc = score(e);
    if (sc < bestScore_) {
      bestScore_ = sc;
      r_.best = r_.evaluations.size() - 1;
      bestTest_ = std::move(tr);
      r_.material = req_.tilt.base.world.materials.at(0);
      for (std::size_t i = 0; i < x.size(); ++i) setCalibrationParameter(r_.material, req_.vary[i].parameter, x[i]);
    }
    // An interrupted search keeps what it had: calibration.json after every evaluation.
    if (!req_.outDir.empty()) {
      fs::create_directories(req_.outDir);
      nlohmann::json j = r_.toJson();
      j["complete"] = false;
      j["status"] = "running: " + std::to_string(r_.evaluations.size()) + " evaluation(s) so far";
      core::writeFileAtomic((fs::path(req_.outDir) / "calibration.json").string(), j.dump(2) + "\n");
    }
    return r_.evaluations.back();
  }

  /// Converged: within the tolerance of every target, each angle found in every seed. An
  /// angle found in no seed is above max_angle: its made-up residual (above) steers the
  /// bracket and is never a match, however near max_angle the target lies.
  bool good(const CalibrationEvaluation& e) const {
    if (e.repose.count == 0 || (req_.targetHeap && e.heap.count == 0)) return false;
    return score(e) <= 1.0;
  }

  // ---- one parameter: bracket, then Illinois false position ----
  void oneDimensional(double x0) {
    const auto& v = req_.vary[0];
    slope_.assign(1, kNaN);
    double a = x0;
    double fa = evaluate({a}).reposeResidual;
    if (!std::isfinite(fa)) return fail("the angle of repose was found in only some seeds at " + label({a}));
    if (good(r_.evaluations.back())) return;
    // The angle rises with mu and mu_r and falls with e (assumed for the first step only;
    // the bracket test below uses the signs actually found).
    const bool rising = v.parameter != CalibrationParameter::Restitution;
    const double dir = (fa < 0.0) == rising ? 1.0 : -1.0;
    const double room = dir > 0 ? v.hi - a : a - v.lo;
    if (!(room > 0.0)) return fail("the target needs " + calibrationParameterName(v.parameter) + (dir > 0 ? " above " : " below ") +
                                   "the bound " + fmtNum(dir > 0 ? v.hi : v.lo));
    double h = std::min(room, std::max(0.5 * std::fabs(a), 0.1 * (v.hi - v.lo)));
    double b = a, fb = fa;
    for (;;) {
      if (evaluationsLeft() <= 0) return fail("no bracket within the evaluation budget");
      b = std::clamp(a + dir * h, v.lo, v.hi);
      fb = evaluate({b}).reposeResidual;
      if (!std::isfinite(fb)) return fail("the angle of repose was found in only some seeds at " + label({b}));
      if (good(r_.evaluations.back())) {
        slope_[0] = (fb - fa) / (b - a);
        return;
      }
      if ((fa < 0.0) != (fb < 0.0)) break;
      if (b == v.lo || b == v.hi)
        return fail("the target angle is not reached within the bounds of " + calibrationParameterName(v.parameter) +
                    " [" + fmtNum(v.lo) + ", " + fmtNum(v.hi) + "]");
      a = b;
      fa = fb;
      h *= 2.0;
    }
    slope_[0] = (fb - fa) / (b - a);
    // Illinois: false position with the stale end's residual halved.
    int side = 0;
    while (evaluationsLeft() > 0) {
      if (std::fabs(b - a) < 1e-4 * (v.hi - v.lo))
        return fail("the bracket closed on a step of the angle (resolution " +
                    fmtNum(req_.tilt.protocol.kind == TiltProtocolKind::StepRelax ? req_.tilt.protocol.stepAngle * kRadToDeg
                                                                                   : req_.tilt.protocol.sampleAngle * kRadToDeg) +
                    " deg) without meeting the tolerance");
      const double c = b - fb * (b - a) / (fb - fa);
      const double fc = evaluate({c}).reposeResidual;
      if (!std::isfinite(fc)) return fail("the angle of repose was found in only some seeds at " + label({c}));
      if (good(r_.evaluations.back())) {
        slope_[0] = (fc - fa) / (c - a);
        return;
      }
      if ((fc < 0.0) == (fb < 0.0)) {
        b = c;
        fb = fc;
        if (side == -1) fa *= 0.5;
        side = -1;
      } else {
        a = c;
        fa = fc;
        if (side == 1) fb *= 0.5;
        side = 1;
      }
      slope_[0] = (fb - fa) / (b - a);
    }
    fail("the evaluation budget (" + std::to_string(req_.maxEvaluations) + ") ran out");
  }

  // ---- two parameters: Broyden from a finite-difference Jacobian ----
  std::array<double, 2> residuals(const CalibrationEvaluation& e) const { return {e.reposeResidual, e.heapResidual}; }

  std::vector<double> clip(std::vector<double> x) const {
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], req_.vary[i].lo, req_.vary[i].hi);
    return x;
  }

  void twoDimensional(std::vector<double> x) {
    auto e0 = evaluate(x);
    auto f = residuals(e0);
    if (!std::isfinite(f[0]) || !std::isfinite(f[1])) return fail("an angle was found in only some seeds at " + label(x));
    if (good(e0)) return;
    std::array<std::array<double, 2>, 2> J{};
    for (std::size_t i = 0; i < 2; ++i) {
      const auto& v = req_.vary[i];
      double h = std::max(0.25 * std::fabs(x[i]), 0.1 * (v.hi - v.lo));
      bool ok = false;
      double last = kNaN;
      for (int attempt = 0; attempt < 2 && !ok; ++attempt, h *= 2.0) {
        if (evaluationsLeft() <= 0) return fail("the evaluation budget ran out while estimating the Jacobian");
        auto xi = x;
        // Up by h, else down by h, else (h wider than the room on both sides) to the bound
        // with more room: a probe is a candidate for the result, so it stays within the bounds.
        xi[i] = x[i] + h <= v.hi ? x[i] + h : x[i] - h >= v.lo ? x[i] - h : v.hi - x[i] >= x[i] - v.lo ? v.hi : v.lo;
        if (xi[i] == last || xi[i] == x[i]) break;  // the same probe again, or no room at all
        last = xi[i];
        const auto& ei = evaluate(xi);
        const auto fi = residuals(ei);
        if (!std::isfinite(fi[0]) || !std::isfinite(fi[1])) return fail("an angle was found in only some seeds at " + label(xi));
        if (good(ei)) return;
        const double d = xi[i] - x[i];
        J[0][i] = (fi[0] - f[0]) / d;
        J[1][i] = (fi[1] - f[1]) / d;
        ok = std::fabs(J[0][i]) + std::fabs(J[1][i]) > 0.0;
      }
      if (!ok) return fail("the angles do not change with " + calibrationParameterName(v.parameter));
    }
    while (evaluationsLeft() > 0) {
      const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
      if (!(std::fabs(det) > 0.0)) return fail("the two angles respond to the two parameters in the same proportion (singular Jacobian)");
      jInv_ = {{{J[1][1] / det, -J[0][1] / det}, {-J[1][0] / det, J[0][0] / det}}};
      haveJInv_ = true;
      std::vector<double> dx{-(jInv_[0][0] * f[0] + jInv_[0][1] * f[1]), -(jInv_[1][0] * f[0] + jInv_[1][1] * f[1])};
      const double fmax = std::max(std::fabs(f[0]), std::fabs(f[1]));
      bool improved = false;
      std::vector<double> xn;
      std::array<double, 2> fn{};
      for (int halving = 0; halving < 3 && evaluationsLeft() > 0; ++halving) {
        xn = clip({x[0] + dx[0], x[1] + dx[1]});
        if (xn == x) break;
        const auto& en = evaluate(xn);
        fn = residuals(en);
        if (!std::isfinite(fn[0]) || !std::isfinite(fn[1])) return fail("an angle was found in only some seeds at " + label(xn));
        if (good(en)) return;
        if (std::max(std::fabs(fn[0]), std::fabs(fn[1])) < fmax) {
          improved = true;
          break;
        }
        dx[0] *= 0.5;
        dx[1] *= 0.5;
      }
      if (!improved) return fail("no step reduced the residuals (the search stalled at " + label(x) + ")");
      // Broyden's rank-one update with the step taken.
      const std::array<double, 2> s{xn[0] - x[0], xn[1] - x[1]};
      const std::array<double, 2> y{fn[0] - f[0], fn[1] - f[1]};
      const double ss = s[0] * s[0] + s[1] * s[1];
      if (ss > 0.0)
        for (int i = 0; i < 2; ++i) {
          const double js = J[i][0] * s[0] + J[i][1] * s[1];
          for (int k = 0; k < 2; ++k) J[i][k] += (y[i] - js) * s[k] / ss;
        }
      x = xn;
      f = fn;
    }
    fail("the evaluation budget (" + std::to_string(req_.maxEvaluations) + ") ran out");
  }

  void fail(const std::string& why) { r_.status = why; }

  void finish() {
    if (r_.evaluations.empty()) return;
    const auto& b = r_.evaluations[r_.best];
    r_.converged = good(b);
    if (r_.converged) r_.status = "converged";
    r_.material = req_.tilt.base.world.materials.at(0);
    for (std::size_t i = 0; i < b.values.size(); ++i) setCalibrationParameter(r_.material, req_.vary[i].parameter, b.values[i]);
    r_.reposeUncertainty = b.repose.ci95Half;
    r_.heapUncertainty = req_.targetHeap ? b.heap.ci95Half : kNaN;
    r_.parameterUncertainty.assign(b.values.size(), kNaN);
    if (b.values.size() == 1 && std::isfinite(slope_.at(0)) && slope_[0] != 0.0)
      r_.parameterUncertainty[0] = r_.reposeUncertainty / std::fabs(slope_[0]);
    if (b.values.size() == 2 && haveJInv_)
      for (int i = 0; i < 2; ++i)
        r_.parameterUncertainty[static_cast<std::size_t>(i)] =
            std::fabs(jInv_[static_cast<std::size_t>(i)][0]) * r_.reposeUncertainty +
            std::fabs(jInv_[static_cast<std::size_t>(i)][1]) * r_.heapUncertainty;
    r_.finalTest = std::move(bestTest_);
  }
};

void validate(const CalibrationRequest& r) {
  core::Diagnostics d;
  const double maxA = r.tilt.protocol.maxAngle;
  // The test's target: a shipboard value is compared as its tilting-box equivalent (+3 deg),
  // which must lie below max_angle too.
  const double boxTarget = r.measuredRepose + (r.method == ReposeMethod::Shipboard ? kShipboardOffset : 0.0);
  if (!(r.measuredRepose > 0.0) || !(boxTarget < maxA))
    d.error("--target-repose", "expected an angle > 0 and < max_angle_deg (" + fmtNum(maxA * kRadToDeg) + " deg" +
                                   (r.method == ReposeMethod::Shipboard ? " as its tilting-box value, shipboard + 3 deg" : "") +
                                   "), got " + fmtNum(r.measuredRepose * kRadToDeg) + " deg" +
                                   (r.method == ReposeMethod::Shipboard
                                        ? " (" + fmtNum(boxTarget * kRadToDeg) + " deg tilting-box)"
                                        : std::string()));
  if (r.targetHeap && (!(*r.targetHeap > 0.0) || !(*r.targetHeap < maxA)))
    d.error("--target-heap", "expected an angle > 0 and < max_angle_deg, got " + fmtNum(*r.targetHeap * kRadToDeg) + " deg");
  const std::size_t targets = r.targetHeap ? 2 : 1;
  if (r.vary.size() != targets)
    d.error("--vary", "expected " + std::to_string(targets) + " parameter(s), one per target angle (" +
                          (targets == 2 ? "repose and heap formation" : "repose; add --target-heap to fit two") + "), got " +
                          std::to_string(r.vary.size()));
  for (std::size_t i = 0; i < r.vary.size(); ++i) {
    const auto& v = r.vary[i];
    const std::string name = calibrationParameterName(v.parameter);
    const double cap = v.parameter == CalibrationParameter::Restitution ? 1.0 : 10.0;
    if (!(v.lo >= 0.0) || !(v.hi > v.lo) || !(v.hi <= cap) ||
        (v.parameter == CalibrationParameter::Restitution && !(v.lo > 0.0)))
      d.error("--bounds", name + ": expected 0 " + (v.parameter == CalibrationParameter::Restitution ? "<" : "<=") +
                              " LO < HI <= " + fmtNum(cap) + ", got " + fmtNum(v.lo) + ":" + fmtNum(v.hi));
    for (std::size_t k = 0; k < i; ++k)
      if (r.vary[k].parameter == v.parameter) d.error("--vary", name + " is given twice");
  }
  if (!(r.tolerance > 0.0)) d.error("--tolerance", "expected an angle > 0, got " + fmtNum(r.tolerance * kRadToDeg) + " deg");
  if (r.maxEvaluations < 2) d.error("--max-evaluations", "expected at least 2, got " + std::to_string(r.maxEvaluations));
  if (d.hasErrors()) throw core::InputError(d);
}

void writeOutputs(const CalibrationResult& r, bool complete) {
  const std::string& dir = r.request.outDir;
  if (dir.empty()) return;
  fs::create_directories(dir);
  nlohmann::json j = r.toJson();
  j["complete"] = complete;
  core::writeFileAtomic((fs::path(dir) / "calibration.json").string(), j.dump(2) + "\n");
  if (!complete || r.evaluations.empty()) return;
  nlohmann::json m = materialToJson(r.material);
  const auto& b = r.evaluations[r.best];
  std::string d = "Calibrated by 'bulkshift calibrate' on " + r.request.tilt.base.source + ": virtual tilting-box angle of repose " +
                  fmtNum(b.repose.mean * kRadToDeg, "%.2f") + " deg against a target of " +
                  fmtNum(r.targetRepose * kRadToDeg, "%.2f") + " deg";
  if (r.request.method == ReposeMethod::Shipboard)
    d += " (shipboard " + fmtNum(r.request.measuredRepose * kRadToDeg, "%.2f") + " deg + 3 deg, an UNVERIFIED conversion)";
  if (r.request.targetHeap)
    d += ", heap formation " + fmtNum(b.heap.mean * kRadToDeg, "%.2f") + " deg against " +
         fmtNum(*r.request.targetHeap * kRadToDeg, "%.2f") + " deg";
  d += ", over " + std::to_string(b.repose.perSeed.size()) + " seeds; " + (r.converged ? "converged" : "NOT converged: " + r.status) +
       ". See calibration.json beside this file.";
  m["description"] = d;
  core::writeFileAtomic((fs::path(dir) / "calibrated-material.json").string(), m.dump(2) + "\n");
  if (!r.finalTest.seeds.empty()) writeTiltOutputs(r.finalTest, (fs::path(dir) / "final").string());
}

}  // namespace

std::string calibrationParameterName(CalibrationParameter p) {
  switch (p) {
    case CalibrationParameter::Friction: return "friction";
    case CalibrationParameter::RollingFriction: return "rolling_friction";
    case CalibrationParameter::Restitution: return "restitution";
  }
  return "?";
}

std::optional<CalibrationParameter> parseCalibrationParameter(const std::string& s) {
  if (s == "friction") return CalibrationParameter::Friction;
  if (s == "rolling_friction") return CalibrationParameter::RollingFriction;
  if (s == "restitution") return CalibrationParameter::Restitution;
  return std::nullopt;
}

void setCalibrationParameter(core::MaterialSpec& m, CalibrationParameter p, double value) {
  switch (p) {
    case CalibrationParameter::Friction: m.frictionStatic = m.frictionDynamic = value; break;
    case CalibrationParameter::RollingFriction: m.rollingFriction = value; break;
    case CalibrationParameter::Restitution: m.restitution = value; break;
  }
}

double getCalibrationParameter(const core::MaterialSpec& m, CalibrationParameter p) {
  switch (p) {
    case CalibrationParameter::Friction: return m.frictionStatic;
    case CalibrationParameter::RollingFriction: return m.rollingFriction;
    case CalibrationParameter::Restitution: return m.restitution;
  }
  return kNaN;
}

nlohmann::json CalibrationResult::toJson() const {
  const auto& q = request;
  nlohmann::json j;
  j["schema"] = "bulkshift.calibration/1";
  j["case"] = q.tilt.base.source;
  j["measured_repose_deg"] = deg(q.measuredRepose);
  j["measured_method"] = q.method == ReposeMethod::Shipboard ? "shipboard" : "tilting_box";
  j["target_repose_deg"] = deg(targetRepose);
  if (q.method == ReposeMethod::Shipboard)
    j["conversion"] = "tilting-box value = shipboard value + 3 deg (IMSBC Appendix 2, 2.2); UNVERIFIED: the +3 deg is not "
                      "confirmed by any text copy (rules.md 1.8, tag [R])";
  j["target_heap_formation_deg"] = q.targetHeap ? deg(*q.targetHeap) : nlohmann::json(nullptr);
  j["tolerance_deg"] = deg(q.tolerance);
  j["max_evaluations"] = q.maxEvaluations;
  j["protocol"] = protocolName(q.tilt.protocol.kind);
  j["seeds"] = q.tilt.seeds;
  j["walls_share_particle_material"] = q.tilt.base.world.materials.size() == 1;
  nlohmann::json vary = nlohmann::json::array();
  for (const auto& v : q.vary) vary.push_back({{"parameter", calibrationParameterName(v.parameter)}, {"lo", v.lo}, {"hi", v.hi}});
  j["vary"] = vary;
  j["method"] = q.vary.size() == 1 ? "bracket + Illinois false position on the seed-mean repose angle"
                                   : "Broyden from a finite-difference Jacobian on the seed-mean repose and heap angles";
  nlohmann::json evs = nlohmann::json::array();
  for (const auto& e : evaluations) {
    nlohmann::json v;
    for (std::size_t i = 0; i < e.values.size() && i < q.vary.size(); ++i) v[calibrationParameterName(q.vary[i].parameter)] = e.values[i];
    evs.push_back({{"values", v},
                   {"repose_angle_deg", e.repose.toJson()},
                   {"heap_formation_angle_deg", e.heap.toJson()},
                   {"repose_residual_deg", deg(e.reposeResidual)},
                   {"heap_residual_deg", q.targetHeap ? deg(e.heapResidual) : nlohmann::json(nullptr)},
                   {"wall_seconds", e.wallSeconds}});
  }
  j["evaluations"] = evs;
  j["converged"] = converged;
  j["status"] = status;
  if (!evaluations.empty()) {
    const auto& b = evaluations[best];
    j["best_evaluation"] = best;
    nlohmann::json v, u;
    for (std::size_t i = 0; i < b.values.size() && i < q.vary.size(); ++i) {
      v[calibrationParameterName(q.vary[i].parameter)] = b.values[i];
      u[calibrationParameterName(q.vary[i].parameter)] =
          i < parameterUncertainty.size() ? num(parameterUncertainty[i]) : nlohmann::json(nullptr);
    }
    j["calibrated"] = v;
    j["parameter_uncertainty_95"] = u;
    j["repose_residual_deg"] = deg(b.reposeResidual);
    j["repose_uncertainty_95_deg"] = deg(reposeUncertainty);
    j["heap_residual_deg"] = q.targetHeap ? deg(b.heapResidual) : nlohmann::json(nullptr);
    j["heap_uncertainty_95_deg"] = q.targetHeap ? deg(heapUncertainty) : nlohmann::json(nullptr);
    j["material"] = materialToJson(material);
  }
  return j;
}

CalibrationResult runCalibration(const CalibrationRequest& req, ProgressSink& progress, const CancelToken& cancel) {
  validate(req);
  prepareOutputDir(req.outDir, progress);
  Search s(req, progress, cancel);
  try {
    CalibrationResult r = s.run();
    writeOutputs(r, true);
    progress.progress(1.0, "done");
    return r;
  } catch (const Cancelled&) {
    writeOutputs(s.partial(), false);
    throw;
  }
}

}  // namespace bulkshift::assess
