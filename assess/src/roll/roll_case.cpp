// Roll cases: the JSON file (vessel reference, cargo, wave, roll settings, margins), the
// glue between the Vessel (hull.hpp) and the roll dynamics (roll.hpp), and runRoll.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <tuple>

#include "../json_util.hpp"
#include "../num_text.hpp"
#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/assess/roll.hpp"
#include "bulkshift/assess/output_dir.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "../wall_interval.hpp"
#include "roll_resume.hpp"

namespace bulkshift::assess {

namespace fs = std::filesystem;
using core::kDegToRad;
using core::kPi;
using detail::json;
using detail::ObjectReader;
using detail::Range;
using detail::Reporter;

namespace {

constexpr const char* kRollSchema = "bulkshift.roll/1";

// The most samples one run's history may keep (roll.duration_s and each critical-amplitude
// run's duration_s, over roll.sample_interval_s): beyond it the history would exhaust the memory.
constexpr double kMaxSamples = 1e7;
// The most steps of a given roll.time_step_s in one run (a frozen roll's step costs about a
// microsecond: 1e9 is a quarter of an hour).
constexpr double kMaxSteps = 1e9;
constexpr double kMaxDuration = 1e5;  // s, one run

bool degrees(ObjectReader& r, std::string_view key, double& rad, const Range& range) {
  double d = rad / kDegToRad;
  if (!r.number(key, d, range)) return false;
  rad = d * kDegToRad;
  return true;
}

void readCoefficients(ObjectReader& r, RollCoefficients& c) {
  auto opt = [&](std::string_view key, std::optional<double>& out, const Range& range) {
    std::optional<double> v;
    if (r.number(key, v, range) && v) out = v;
  };
  opt("added_inertia_kg_m2", c.addedInertia, Range::ge(0));
  std::optional<double> b1, zeta;
  r.number("linear_damping_n_m_s_per_rad", b1, Range::ge(0));
  r.number("damping_ratio", zeta, Range::between(0, true, 1, false));
  if (b1 && zeta) {
    r.reporter().expected(r.pointer("damping_ratio"), "nothing (linear_damping_n_m_s_per_rad is given; give one of the two)",
                          r.get("damping_ratio"));
  } else if (b1) {
    c.linearDamping = b1;
    c.dampingRatio.reset();
  } else if (zeta) {
    c.dampingRatio = zeta;
    c.linearDamping.reset();
  }
  opt("quadratic_damping_n_m_s2_per_rad2", c.quadraticDamping, Range::ge(0));
  opt("wave_slope_coefficient", c.waveSlopeCoefficient, Range::gt(0));
}

void readRoll(const Reporter& rep, const json* node, RollRequest& q) {
  ObjectReader r(rep, node, "/roll",
                 {"axis", "limit", "limit_deg", "added_inertia_kg_m2", "linear_damping_n_m_s_per_rad", "damping_ratio",
                  "quadratic_damping_n_m_s2_per_rad2", "wave_slope_coefficient", "duration_s", "time_step_s",
                  "initial_heel_deg", "initial_rate_deg_per_s", "sample_interval_s", "steady_periods",
                  "flow_shift_diameters", "stop_at_capsize", "prescribed", "fill_step", "trial_step"},
                 "a roll object");
  if (!r.ok()) return;
  if (const json* v = r.get("axis")) {
    if (*v == "fixed") q.axis = RollAxis::FixedAxis;
    else if (*v == "free_floating") q.axis = RollAxis::FreeFloating;
    else rep.expected(r.pointer("axis"), "one of \"fixed\", \"free_floating\"", v);
  }
  if (const json* v = r.get("limit")) {
    if (*v == "smallest") q.limit = LimitKind::Smallest;
    else if (*v == "downflooding") q.limit = LimitKind::Downflooding;
    else if (*v == "deck_edge") q.limit = LimitKind::DeckEdge;
    else if (*v == "vanishing_stability") q.limit = LimitKind::VanishingStability;
    else if (*v == "angle") q.limit = LimitKind::Angle;
    else if (*v == "none") q.limit = LimitKind::None;
    else
      rep.expected(r.pointer("limit"),
                   "one of \"smallest\", \"downflooding\", \"deck_edge\", \"vanishing_stability\", \"angle\", \"none\"", v);
  }
  if (q.limit == LimitKind::Angle) {
    if (!r.has("limit_deg")) rep.expected(r.pointer("limit_deg"), "a number in (0, 180] (limit is \"angle\")", nullptr);
    else degrees(r, "limit_deg", q.limitAngle, Range::between(0, false, 180, true));
  } else {
    r.reject("limit_deg", "limit is not \"angle\"");
  }
  readCoefficients(r, q.coefficients);
  // At most 1e5 s (28 h of roll; a Fig. 5 case is 50 s): beyond, a run takes weeks at any step.
  r.number("duration_s", q.run.duration, Range::between(0, false, kMaxDuration, true));
  r.number("time_step_s", q.run.timeStep, Range::ge(0));
  if (r.has("fill_step")) {
    ObjectReader f(rep, r.get("fill_step"), std::string(r.pointer("fill_step")), {"impact_speed_m_s", "contact_time_fraction"},
                   "a fill_step object (impact_speed_m_s, contact_time_fraction)");
    if (f.ok()) {
      f.number("impact_speed_m_s", q.fillImpactSpeed, Range::gt(0));
      f.number("contact_time_fraction", q.fillContactTimeFraction, Range::gt(0));
    }
  }
  if (r.has("trial_step") && !r.get("trial_step")->is_null()) {  // null: none
    ObjectReader t(rep, r.get("trial_step"), std::string(r.pointer("trial_step")), {"impact_speed_m_s", "min_contact_steps"},
                   "a trial_step object (impact_speed_m_s, min_contact_steps)");
    if (t.ok()) {
      t.number("impact_speed_m_s", q.trialImpactSpeed, Range::gt(0), true);
      // Below the safe limit a kept trial would hold contacts the step check warns about.
      t.number("min_contact_steps", q.trialMinContactSteps, Range::ge(core::kSafeContactTimeFraction));
    }
  }
  degrees(r, "initial_heel_deg", q.run.phi0, Range::between(-90, true, 90, true));
  degrees(r, "initial_rate_deg_per_s", q.run.rate0, Range::any());
  r.number("sample_interval_s", q.run.sampleInterval, Range::gt(0));
  // The history keeps a sample every sample_interval_s: refuse a run whose history would
  // exhaust the memory (or that would run for days) up front.
  if (q.run.duration / q.run.sampleInterval > kMaxSamples) {
    const std::string_view key = r.has("duration_s") ? "duration_s" : "sample_interval_s";
    rep.expected(r.pointer(key),
                 "at most 1e7 samples (duration_s / sample_interval_s; " + detail::formatNumber(q.run.duration) + " s / " +
                     detail::formatNumber(q.run.sampleInterval) + " s)",
                 r.get(key));
  }
  // A given step (frozen cargo; a granular roll takes the DEM's): a run of days is refused.
  if (q.run.timeStep > 0.0 && q.run.duration / q.run.timeStep > kMaxSteps)
    rep.expected(r.pointer("time_step_s"),
                 "at most 1e9 steps (duration_s / time_step_s; " + detail::formatNumber(q.run.duration) + " s / " +
                     detail::formatNumber(q.run.timeStep) + " s)",
                 r.get("time_step_s"));
  r.number("steady_periods", q.steady.periods, Range::gt(0));
  r.number("flow_shift_diameters", q.flowShiftDiameters, Range::gt(0));
  r.boolean("stop_at_capsize", q.run.stopAtCapsize);
  // A prescribed roll of the hold (docs/roll.md, "Prescribed roll").
  if (const json* pv = r.get("prescribed")) {
    ObjectReader p(rep, pv, r.pointer("prescribed"), {"amplitude_deg", "ramp_s", "growth_deg_per_period"},
                   "a prescribed-roll object");
    if (p.ok()) {
      PrescribedRoll& d = q.run.prescribed;
      if (!p.has("amplitude_deg")) rep.expected(p.pointer("amplitude_deg"), "a number in (0, 90) (deg)", nullptr);
      else degrees(p, "amplitude_deg", d.amplitude, Range::between(0, false, 90, false));
      std::optional<double> ramp;
      if (p.number("ramp_s", ramp, Range::ge(0)) && ramp) q.prescribedRamp = ramp;
      degrees(p, "growth_deg_per_period", d.growthPerPeriod, Range::ge(0));
      // The law starts upright and at rest: an initial heel or rate other than 0 is refused.
      if (q.run.phi0 != 0.0)
        rep.expected(r.pointer("initial_heel_deg"), "0 or nothing (the roll is prescribed: it starts upright)",
                     r.get("initial_heel_deg"));
      if (q.run.rate0 != 0.0)
        rep.expected(r.pointer("initial_rate_deg_per_s"), "0 or nothing (the roll is prescribed: it starts at rest)",
                     r.get("initial_rate_deg_per_s"));
    }
  }
}

void readWave(const Reporter& rep, const json* node, RollRequest& q) {
  ObjectReader r(rep, node, "/wave", {"omega_rad_per_s", "amplitude_m", "phase_deg", "ramp_s"}, "a wave object");
  if (!r.ok()) return;
  r.number("omega_rad_per_s", q.wave.omega, Range::gt(0));
  r.number("amplitude_m", q.wave.amplitude, Range::ge(0));
  degrees(r, "phase_deg", q.wave.phase, Range::any());
  r.number("ramp_s", q.wave.rampTime, Range::ge(0));
}

void readMargins(const Reporter& rep, const json* node, RollRequest& q) {
  ObjectReader r(rep, node, "/margins", {"length_scale", "critical_amplitude"}, "a margins object");
  if (!r.ok()) return;
  r.number("length_scale", q.lengthScale, Range::gt(0));
  ObjectReader c(rep, r.get("critical_amplitude"), "/margins/critical_amplitude",
                 {"enabled", "a_min_m", "a_max_m", "scan_points", "tolerance_m", "duration_s", "phases_deg"},
                 "a critical_amplitude object");
  if (!c.ok()) return;
  auto& s = q.critical;
  c.boolean("enabled", q.criticalAmplitude);
  c.number("a_min_m", s.aMin, Range::gt(0));
  c.number("a_max_m", s.aMax, Range::gt(0));
  if (s.aMax <= s.aMin)
    rep.expected(c.pointer("a_max_m"), "a number > a_min_m (" + detail::formatNumber(s.aMin) + ")", c.get("a_max_m"));
  c.integer("scan_points", s.scanPoints, 2, 1000);
  c.number("tolerance_m", s.tolerance, Range::gt(0));
  c.number("duration_s", s.duration, Range::between(0, false, kMaxDuration, true));
  // Each bisection run keeps its history too (roll.sample_interval_s, read before).
  if (s.duration / q.run.sampleInterval > kMaxSamples)
    rep.expected(c.pointer("duration_s"),
                 "at most 1e7 samples (duration_s / roll.sample_interval_s; " + detail::formatNumber(s.duration) + " s / " +
                     detail::formatNumber(q.run.sampleInterval) + " s)",
                 c.get("duration_s"));
  if (q.run.timeStep > 0.0 && s.duration / q.run.timeStep > kMaxSteps)
    rep.expected(c.pointer("duration_s"),
                 "at most 1e9 steps (duration_s / roll.time_step_s; " + detail::formatNumber(s.duration) + " s / " +
                     detail::formatNumber(q.run.timeStep) + " s)",
                 c.get("duration_s"));
  if (const json* v = c.get("phases_deg")) {
    std::vector<double> ph;
    bool good = v->is_array() && !v->empty();
    if (good)
      for (const auto& e : *v) {
        if (!e.is_number() || !std::isfinite(e.get<double>())) good = false;
        else ph.push_back(e.get<double>() * kDegToRad);
      }
    if (good) s.phases = ph;
    else rep.expected(c.pointer("phases_deg"), "a non-empty array of numbers (deg)", v);
  }
}

void readCargo(const Reporter& rep, const json* node, RollRequest& q, bool& frozenModelGiven) {
  ObjectReader r(rep, node, "/cargo", {"mode", "mass_kg", "scaling", "frozen_model"}, "a cargo object");
  if (!r.ok()) return;
  if (const json* v = r.get("mode")) {
    if (*v == "granular") q.cargo = CargoMode::Granular;
    else if (*v == "frozen") q.cargo = CargoMode::Frozen;
    else rep.expected(r.pointer("mode"), "one of \"granular\", \"frozen\"", v);
  }
  std::optional<double> m;
  if (r.number("mass_kg", m, Range::gt(0)) && m) q.cargoMass = m;
  if (const json* v = r.get("scaling")) {
    if (*v == "mass") q.sliceScaling = false;
    else if (*v == "slice_thickness") q.sliceScaling = true;
    else rep.expected(r.pointer("scaling"), "one of \"mass\", \"slice_thickness\"", v);
  }
  if (q.sliceScaling && q.cargoMass)
    rep.expected(r.pointer("mass_kg"), "nothing (scaling \"slice_thickness\" sets the mass from the packing)",
                 r.get("mass_kg"));
  if (const json* v = r.get("frozen_model")) {
    frozenModelGiven = true;
    if (*v == "block") q.frozenModel = FrozenModel::Block;
    else if (*v == "packing") q.frozenModel = FrozenModel::Packing;
    else rep.expected(r.pointer("frozen_model"), "one of \"block\", \"packing\"", v);
  }
}

/// Area, centroid and polar second moment about `o` of a polygon (shoelace).
void polygonMoments(const std::vector<Vec2>& p, const Vec2& o, double& area, Vec2& centroid, double& polar) {
  area = 0.0;
  double cx = 0, cy = 0, ixx = 0, iyy = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2 a = p[k] - o, b = p[(k + 1) % p.size()] - o;
    const double c = a.x() * b.y() - b.x() * a.y();
    area += 0.5 * c;
    cx += (a.x() + b.x()) * c;
    cy += (a.y() + b.y()) * c;
    ixx += (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) * c;
    iyy += (a.x() * a.x() + a.x() * b.x() + b.x() * b.x()) * c;
  }
  centroid = area != 0 ? Vec2(cx / (6 * area), cy / (6 * area)) : Vec2(0, 0);
  polar = (ixx + iyy) / 12.0;
  if (area < 0) {
    area = -area;
    polar = -polar;
  }
}

std::vector<Vec2> clipBelow(const std::vector<Vec2>& poly, double h) {
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Vec2& a = poly[k];
    const Vec2& b = poly[(k + 1) % poly.size()];
    const bool ina = a.y() <= h, inb = b.y() <= h;
    if (ina) out.push_back(a);
    if (ina != inb) out.push_back(a + (h - a.y()) / (b.y() - a.y()) * (b - a));
  }
  return out;
}

double holdBottom(const Hold& h) {
  double y = 1e300;
  for (const auto& p : h.polygon) y = std::min(y, p.y());
  return y;
}
double holdTop(const Hold& h) {
  double y = -1e300;
  for (const auto& p : h.polygon) y = std::max(y, p.y());
  return y;
}

}  // namespace

RollRequest parseRollCase(const nlohmann::json& doc, const std::string& file, const std::string& baseDir) {
  RollRequest q;
  core::Diagnostics diag;
  const Reporter rep{file, &diag};
  q.caseFile = file;
  q.document = doc;
  q.inputFiles = namedFilesDigest(doc, baseDir, {"vessel", "material", "wall_material"});
  if (!doc.is_object()) {
    rep.expected("", "a roll case object", &doc);
    throw core::InputError(std::move(diag));
  }
  static const std::vector<std::string_view> own{"schema", "description", "vessel", "hold", "cargo", "wave", "roll", "margins"};
  static const std::vector<std::string_view> dem{"material", "wall_material", "contact", "particles", "solver", "fill", "output"};
  std::vector<std::string_view> known = own;
  known.insert(known.end(), dem.begin(), dem.end());
  {
    ObjectReader top(rep, &doc, "", known, "a roll case object");
    if (const json* v = top.get("schema"); v && (!v->is_string() || *v != kRollSchema))
      rep.expected("/schema", json(kRollSchema).dump(), v);
    std::string ignored;
    top.string("description", ignored, false, false);
  }
  // The vessel.
  bool vesselOk = false;
  if (const auto it = doc.find("vessel"); it == doc.end() || !it->is_string() || it->get<std::string>().empty()) {
    rep.expected("/vessel", "the vessel file name (relative to the case file)", it == doc.end() ? nullptr : &*it);
  } else {
    fs::path p = it->get<std::string>();
    if (p.is_relative()) p = fs::path(baseDir) / p;
    try {
      q.vessel = loadVessel(p.string());
      vesselOk = true;
    } catch (const core::InputError& e) {
      diag.append(e.diagnostics());
    }
  }
  if (vesselOk) {
    q.coefficients = q.vessel.roll;
    if (q.vessel.holds.empty()) rep.error("/vessel", "the vessel " + q.vessel.source + " has no hold for the cargo");
  }
  if (const auto it = doc.find("hold"); it != doc.end() && vesselOk && !q.vessel.holds.empty()) {
    bool found = false;
    if (it->is_string()) {
      for (std::size_t k = 0; k < q.vessel.holds.size(); ++k)
        if (q.vessel.holds[k].name == it->get<std::string>()) {
          q.hold = k;
          found = true;
        }
    } else if (it->is_number_integer() && it->get<long long>() >= 0 &&
               it->get<long long>() < static_cast<long long>(q.vessel.holds.size())) {
      q.hold = static_cast<std::size_t>(it->get<long long>());
      found = true;
    }
    if (!found) {
      std::string names;
      for (const auto& h : q.vessel.holds) names += (names.empty() ? "\"" : ", \"") + h.name + "\"";
      rep.expected("/hold", "a hold name of the vessel (" + names + ") or an index 0.." +
                                std::to_string(q.vessel.holds.size() - 1), &*it);
    }
  }
  bool frozenModelGiven = false;
  readCargo(rep, doc.contains("cargo") ? &doc["cargo"] : nullptr, q, frozenModelGiven);
  readWave(rep, doc.contains("wave") ? &doc["wave"] : nullptr, q);
  readRoll(rep, doc.contains("roll") ? &doc["roll"] : nullptr, q);
  readMargins(rep, doc.contains("margins") ? &doc["margins"] : nullptr, q);
  // The DEM part through the pour-case reader (same keys, same messages).
  json rest = json::object();
  for (auto it = doc.begin(); it != doc.end(); ++it)
    if (std::find(dem.begin(), dem.end(), it.key()) != dem.end()) rest[it.key()] = it.value();
  // The hold's bounding box stands in for the container, so that the pour reader checks the
  // fill height against the hold (the walls themselves are the hold polygon, set in runRoll).
  if (vesselOk && !q.vessel.holds.empty()) {
    const Hold& h = q.vessel.holds[q.hold];
    double x0 = 1e300, x1 = -1e300;
    for (const auto& p : h.polygon) {
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
    }
    rest["container"] = {{"type", "box"}, {"width_m", x1 - x0}, {"height_m", holdTop(h) - holdBottom(h)}};
  }
  try {
    const CaseSpec c = parseCase(rest, file, baseDir);
    q.world = c.world;
    q.packing = c.packing;
    q.csvInterval = c.output.csvInterval;
  } catch (const core::InputError& e) {
    diag.append(e.diagnostics());
  }
  // A prescribed roll: what it needs of the rest of the case.
  if (q.run.prescribed.active()) {
    auto at = [&](const char* ptr) -> const json* {
      const json::json_pointer jp(ptr);
      return doc.contains(jp) ? &doc.at(jp) : nullptr;
    };
    if (q.cargo != CargoMode::Granular)
      rep.expected("/cargo/mode", "\"granular\" (roll.prescribed drives a granular cargo; a frozen one has nothing to predict)",
                   at("/cargo/mode"));
    if (q.criticalAmplitude)
      rep.expected("/margins/critical_amplitude/enabled", "false (the roll is prescribed: there is no capsize to search for)",
                   at("/margins/critical_amplitude/enabled"));
    if (!(q.wave.omega > 0.0)) {
      rep.expected("/wave/omega_rad_per_s", "a frequency > 0 (the prescribed roll's, rad/s)", at("/wave/omega_rad_per_s"));
    } else {
      const PrescribedRoll& d = q.run.prescribed;
      const double ramp = q.prescribedRampTime();
      const double last = d.amplitude + d.growthPerPeriod * std::max(0.0, q.run.duration - ramp) * q.wave.omega / (2.0 * kPi);
      const char* culprit = d.growthPerPeriod > 0 ? "/roll/prescribed/growth_deg_per_period" : "/roll/prescribed/amplitude_deg";
      if (!(last < 0.5 * kPi))
        rep.expected(culprit,
                     "an amplitude below 90 deg at the end of the run (it reaches " + detail::formatNumber(last / kDegToRad) +
                         " deg after " + detail::formatNumber(q.run.duration) + " s)",
                     at(culprit));
    }
  }
  if (!frozenModelGiven) q.frozenModel = q.packing.fillHeight > 0.0 ? FrozenModel::Block : FrozenModel::Packing;
  if (q.frozenModel == FrozenModel::Block && !(q.packing.fillHeight > 0.0) && doc.contains("fill"))
    rep.expected("/fill/height_m", "a fill height (cargo.frozen_model \"block\" needs it)", nullptr);
  if (diag.hasErrors()) throw core::InputError(std::move(diag));
  return q;
}

RollRequest loadRollCase(const std::string& path, const std::vector<std::string>& sets) {
  json doc = loadJsonDocument(path);
  applySets(doc, sets, path);
  return parseRollCase(doc, path, fs::path(path).parent_path().string());
}

// ---- the service ------------------------------------------------------------------------------

RollResult runRoll(const RollRequest& req, ProgressSink& progress, const CancelToken& cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  prepareOutputDir(req.outDir, progress);
  // Interruption and resume (docs/robustness.md): the checkpoint read, and the one a cancel writes.
  // The document and the files it names (an edited vessel file is another case).
  const std::uint64_t fingerprint = resume::fingerprint(req.document, "roll" + req.inputFiles);
  std::optional<rollresume::Data> resumed;
  if (!req.resumeFrom.empty())
    resumed = rollresume::decode(resume::read(req.resumeFrom, "roll", fingerprint), req.resumeFrom);
  auto corrupt = [&](const std::string& what) {
    core::Diagnostics d;
    d.error(req.resumeFrom, "corrupt resume checkpoint (" + what + ")");
    throw core::InputError(d);
  };
  rollresume::Data save;
  auto elapsed = [&] {
    return (resumed ? resumed->wallSeconds : 0.0) + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  auto writeCheckpoint = [&] {
    save.wallSeconds = elapsed();
    resume::write(req.checkpointPath, "roll", fingerprint, rollresume::encode(save));
  };
  RollResult res;
  res.request = req;
  const Vessel& v = req.vessel;
  const double g = v.gravity;
  const Hold& hold = v.holds.at(req.hold);
  auto warn = [&](const std::string& w) {
    res.warnings.push_back(w);
    progress.warning(w);
  };
  core::Diagnostics bad;
  // A request built in code (a front end setting the cargo after the parse) gets the parse's check.
  if (req.run.prescribed.active() && req.cargo != CargoMode::Granular)
    bad.error(detail::locate(req.caseFile, "/roll/prescribed"), "expected a granular cargo (a prescribed roll drives the grains; "
                                                               "a frozen cargo has nothing to predict)");
  if (req.wave.amplitude > 0.0 && !(req.wave.omega > 0.0))
    bad.error(detail::locate(req.caseFile, "/wave/omega_rad_per_s"), "expected a wave frequency > 0 (an amplitude is given)");
  if (bad.hasErrors()) throw core::InputError(bad);

  // Cargo mass: given, or what brings the vessel to its design draft.
  double cargoMass = 0.0;
  if (req.cargoMass) cargoMass = *req.cargoMass;
  else if (!req.sliceScaling) {
    const double designDisp = v.massPerArea() * immersedSection(v.hull, v.draft, 0.0, 0.0).area;
    cargoMass = designDisp - v.hullMass;
    if (!(cargoMass > 0.0)) {
      core::Diagnostics d;
      d.error(detail::locate(req.caseFile, "/cargo/mass_kg"),
              "expected a cargo mass: the vessel's hull mass already reaches its design draft");
      throw core::InputError(d);
    }
  }

  // A provisional O for the DEM pivot: the draft for hull + cargo (the slice-thickness
  // scaling only knows the mass after the pour: O is then fixed from it below, before the
  // roll starts).
  const bool needPour = req.cargo == CargoMode::Granular || req.frozenModel == FrozenModel::Packing;
  RigidCargo cargo;
  GranularCargo gran;
  double draft = cargoMass > 0 ? draftForDisplacement(v, v.hullMass + cargoMass) : v.draft;
  auto holdWorld = [&](double t) {
    core::WorldSpec w = req.world;
    core::Polyline pl;
    pl.points = hold.polygon;
    pl.closed = true;
    pl.name = hold.name.empty() ? "hold" : hold.name;
    w.container.walls = {pl};
    w.container.interior = hold.polygon;
    w.container.pivot = {0.0, t};
    w.container.wallMaterial = 1;
    w.gravity = {0.0, -g};
    return w;
  };
  if (resumed && resumed->hasPacking != needPour) corrupt("packing");
  if (needPour) {
    core::PackingSpec ps = req.packing;
    // A packing this run's sweep has poured already (RollRequest::packingCache), or none.
    const std::string cacheKey = req.packingCache ? packingKey(req.document) : std::string();
    const auto poured = req.packingCache && !resumed ? req.packingCache->find(cacheKey) : nullptr;
    auto startFrom = [&](const core::WorldSpec& world, const core::State& packed, double scale, double motionSpeed) {
      core::Diagnostics w;
      gran.model = core::compile(world, &w);
      for (const auto& x : w.items) progress.warning(x.path.empty() ? x.message : x.path + ": " + x.message);
      gran.state = packed;
      gran.ws = core::makeWorkspace(*gran.model);
      gran.scale = scale;
      gran.motionSpeed = motionSpeed;
    };
    if (resumed) {  // the packing the interrupted run settled (the pour is not repeated)
      startFrom(holdWorld(draft), resumed->packed, resumed->scale, resumed->motionSpeed);
    } else {
      core::WorldSpec fw = holdWorld(draft);
      if (req.fillImpactSpeed > 0.0) fw.solver.impactSpeed = req.fillImpactSpeed;
      if (req.fillContactTimeFraction > 0.0) fw.solver.contactTimeFraction = req.fillContactTimeFraction;
      if (poured) {  // as the pour left it: the state and its workspace (the lists, the predictions)
        startFrom(fw, poured->state, poured->scale, poured->motionSpeed);
        gran.ws = core::copyWorkspace(*poured->ws);
      } else {
        gran.fill(fw, ps, req.sliceScaling ? 0.0 : cargoMass, hold.length, progress, cancel);
        if (req.packingCache)
          req.packingCache->poured(cacheKey, {gran.state, core::copyWorkspace(*gran.ws), gran.scale, gran.motionSpeed});
      }
      if (req.fillImpactSpeed > 0.0 || req.fillContactTimeFraction > 0.0) {
        // The roll takes the solver's step: the packing moves to the roll's model and starts
        // with its forces recomputed there, whatever the two steps (so that a run from the
        // packing at any step, a trial step's included, is this command's run).
        core::Diagnostics w;
        auto rollModel = core::compile(holdWorld(draft), &w);
        if (rollModel->dt != gran.model->dt)
          for (const auto& x : w.items) progress.warning(x.path.empty() ? x.message : x.path + ": " + x.message);
        gran.model = std::move(rollModel);
        gran.ws = core::makeWorkspace(*gran.model);
        gran.state.forcesValid = false;
      }
    }
    if (req.packingCache) req.packingCache->release(cacheKey);
    if (!req.checkpointPath.empty()) {
      save.hasPacking = true;
      save.packed = gran.state;
      save.scale = gran.scale;
      save.motionSpeed = gran.motionSpeed;
    }
    if (req.sliceScaling) {
      cargoMass = gran.scale * core::totalMass(gran.state);
      const double d2 = draftForDisplacement(v, v.hullMass + cargoMass);
      // Move the world so that its origin is the new O (a translation: the packing is unchanged).
      const double dy = draft - d2;
      core::State& s = gran.state;
      for (std::size_t k = 0; k < s.size(); ++k) s.y[k] += dy;
      // The pivot is part of the compiled model: recompile with the new O and a fresh workspace.
      gran.model = core::compile(holdWorld(d2));
      gran.ws = core::makeWorkspace(*gran.model);
      s.forcesValid = false;
      draft = d2;
    }
    cargo = gran.rigidEquivalent();
    res.sliceScale = gran.scale;
    res.particles = gran.state.size();
  } else {
    const std::vector<Vec2> below = clipBelow(hold.polygon, holdBottom(hold) + req.packing.fillHeight);
    double area = 0, polar = 0;
    Vec2 c{0, 0};
    polygonMoments(below, {0.0, draft}, area, c, polar);
    cargo.mass = cargoMass;
    cargo.com = c;
    cargo.inertia = area > 0 ? cargoMass * polar / area : 0.0;
  }
  const double disp = v.hullMass + cargoMass;
  res.displacement = disp;
  res.draft = draft;
  if (v.kg && std::abs(draft - v.draft) > 0.01 * v.draft)
    warn("the calm draft for hull + cargo (" + detail::formatNumber(draft) + " m) differs from the vessel's draft_m (" +
         detail::formatNumber(v.draft) + " m) by more than 1 %");
  const Vec2 O{0.0, draft};
  const Vec2 gTotal = (v.hullMass * v.hullCentreOfGravity + cargoMass * (cargo.com + O)) / disp;
  res.kgTotal = gTotal.y();
  const GzCurve gz = gzCurve(v, disp, gTotal.y());
  res.gm = gz.gm;

  HullRoll hull;
  hull.inertia = v.hullInertiaAbout(O);
  res.hullInertia = hull.inertia;
  const RollAxis axis = req.axis;
  hull.restoring = [&v, axis, disp](double p) { return hullRestoringMoment(v, p, axis, disp); };
  const RollCoefficients& rc = req.coefficients;
  hull.addedInertia = rc.addedInertia.value_or(0.0);
  hull.b2 = rc.quadraticDamping.value_or(0.0);
  const double itAll = hull.inertia + hull.addedInertia + cargo.inertia;
  const RestoringMoment totalIntact = [&](double p) { return hull.restoring(p) - cargo.weightMoment(p, g); };
  const double k = linearStiffness(totalIntact);
  if (rc.linearDamping) hull.b1 = *rc.linearDamping;
  else if (rc.dampingRatio) hull.b1 = dampingFromRatio(*rc.dampingRatio, k, itAll);
  res.b1 = hull.b1;
  res.b2 = hull.b2;
  res.addedInertia = hull.addedInertia;
  res.naturalFrequency = k > 0 ? std::sqrt(k / itAll) : 0.0;
  if (!(k > 0)) warn("the loaded vessel has no positive initial stiffness (GM " + detail::formatNumber(res.gm) + " m)");

  Excitation wave = req.wave;
  wave.displacement = disp;
  wave.gm = res.gm;
  wave.r = rc.waveSlopeCoefficient.value_or(1.0);
  wave.gravity = g;
  res.r = wave.r;

  // The limiting angle, from the hydrostatics of the formulation in use.
  const CriticalAngles& ca = axis == RollAxis::FixedAxis ? gz.fixedAxis : gz.freeFloating;
  auto pick = [&](LimitKind kind) -> std::optional<std::pair<double, std::string>> {
    switch (kind) {
      case LimitKind::Downflooding:
        if (ca.downflooding) return std::make_pair(*ca.downflooding, "downflooding (" + ca.downfloodingPoint + ")");
        return std::nullopt;
      case LimitKind::DeckEdge:
        if (ca.deckEdgeImmersion) return std::make_pair(*ca.deckEdgeImmersion, std::string("deck-edge immersion"));
        return std::nullopt;
      case LimitKind::VanishingStability:
        if (ca.vanishingStability) return std::make_pair(*ca.vanishingStability, std::string("vanishing stability"));
        return std::nullopt;
      default: return std::nullopt;
    }
  };
  if (req.limit == LimitKind::Angle) {
    res.limitAngle = req.limitAngle;
    res.limitName = "given angle";
  } else if (req.limit == LimitKind::Smallest) {
    for (LimitKind kk : {LimitKind::Downflooding, LimitKind::DeckEdge, LimitKind::VanishingStability})
      if (auto p = pick(kk); p && (res.limitAngle == 0.0 || p->first < res.limitAngle)) {
        res.limitAngle = p->first;
        res.limitName = p->second;
      }
    if (res.limitAngle == 0.0) warn("no limiting angle (no downflooding point, deck edge or vanishing stability up to 180 deg): capsize is never detected");
  } else if (req.limit != LimitKind::None) {
    if (auto p = pick(req.limit)) {
      res.limitAngle = p->first;
      res.limitName = p->second;
    } else {
      core::Diagnostics d;
      d.error(detail::locate(req.caseFile, "/roll/limit"), "expected a limit the vessel has: this angle is not reached up to 180 deg");
      throw core::InputError(d);
    }
  }

  RollRunSettings set = req.run;
  set.limitAngle = res.limitAngle;
  if (set.prescribed.active()) {  // the hold is driven: no capsize (the limit still serves M1)
    set.prescribed.omega = wave.omega;
    set.prescribed.rampTime = req.prescribedRampTime();
    set.limitAngle = 0.0;
    if (wave.amplitude > 0.0)
      warn("wave.amplitude_m (" + detail::formatNumber(wave.amplitude) + " m) is not used: the roll is prescribed");
  }
  GranularCargo* gp = req.cargo == CargoMode::Granular ? &gran : nullptr;
  // roll.trial_step (docs/roll.md, "A trial step"): the roll first at the step of a slower
  // impact speed, guarded by a least number of steps per contact; stopped, it runs again at
  // the solver's step. Both runs start from the packing with its forces recomputed.
  std::shared_ptr<const core::Model> fineModel = gp ? gran.model : nullptr, trialModel;
  std::optional<TrialStep> trial;
  if (gp && req.trialImpactSpeed > 0.0) {
    core::WorldSpec tw = holdWorld(draft);
    tw.solver.impactSpeed = req.trialImpactSpeed;
    auto m = core::compile(tw);
    if (m->dt > fineModel->dt) {
      trialModel = std::move(m);
      trial = TrialStep{};
      trial->impactSpeed = req.trialImpactSpeed;
      trial->timeStep = trialModel->dt;
      // Given, or as many steps as the solver's step resolves its reference impact in.
      trial->contactSteps =
          req.trialMinContactSteps > 0.0 ? req.trialMinContactSteps : fineModel->timeStep.contactTime / fineModel->dt;
    } else {
      warn("roll.trial_step.impact_speed_m_s (" + detail::formatNumber(req.trialImpactSpeed) +
           " m/s) gives no coarser step than solver.impact_speed_m_s (" +
           detail::formatNumber(fineModel->spec.solver.impactSpeed) + " m/s): no trial, the roll runs at the solver's step");
    }
  }
  // 0: no trial; 1: the trial is the main run; 2: it was stopped, the main run is at the solver's step.
  std::uint64_t trialPhase = trialModel ? 1 : 0;
  if (resumed) {
    if ((resumed->trialPhase != 0) != (trialModel != nullptr)) corrupt("trial step");
    if (trialModel) {
      trialPhase = resumed->trialPhase;
      // A main run that finished in phase 1 (the checkpoint is of the critical amplitudes) kept its trial.
      trial->kept = trialPhase == 1 && resumed->phase == rollresume::Data::Critical;
      trial->steps = resumed->trialSteps;
      trial->stoppedAt = resumed->trialStoppedAt;
      trial->approachSpeed = resumed->trialApproachSpeed;
      if (trialPhase == 2) trial->approachSteps = core::contactTimeAt(*trialModel, trial->approachSpeed) / trialModel->dt;
    }
  }
  auto noteTrial = [&] {  // into the checkpoint
    save.trialPhase = trialPhase;
    if (trial) {
      save.trialSteps = trial->steps;
      save.trialStoppedAt = trial->stoppedAt;
      save.trialApproachSpeed = trial->approachSpeed;
    }
  };
  noteTrial();
  // The settled packing, for the critical-amplitude runs and a trial (each starts from it).
  const core::State packed = (req.criticalAmplitude || trialModel) && gp ? gran.state : core::State{};
  auto startFromPacking = [&](const std::shared_ptr<const core::Model>& m) {
    gran.model = m;
    gran.state = packed;
    gran.ws = core::makeWorkspace(*gran.model);
    gran.state.forcesValid = false;
  };
  RollCheckpoint ck;
  if (!req.checkpointPath.empty() || resumed) set.checkpoint = &ck;
  // Periodic checkpoints of the main run: the same file a cancel writes.
  if (!req.checkpointPath.empty() && req.checkpointInterval > 0.0) {
    set.autosaveInterval = req.checkpointInterval;
    set.autosave = [&](const RollCheckpoint& c) {
      save.phase = rollresume::Data::MainRun;
      save.hasDem = gp != nullptr;
      if (gp) save.dem = gran.state;
      save.sim = c;
      writeCheckpoint();
    };
  }
  if (resumed && resumed->phase == rollresume::Data::Critical) {
    res.series = resumed->sim.series;  // the main run had finished
    if (gp && trialPhase == 1) gran.model = trialModel;  // its step: the kept trial's
  } else {
    if (trialPhase == 1 && !resumed) startFromPacking(trialModel);
    if (resumed) {
      ck = resumed->sim;
      if (resumed->hasDem != (gp != nullptr)) corrupt("DEM state");
      if (gp) {
        if (trialPhase == 1) gran.model = trialModel;
        gran.state = resumed->dem;
        gran.ws = core::makeWorkspace(*gran.model);
      }
    }
    auto mainRun = [&] {
      try {
        res.series = simulateRoll(hull, wave, cargo, gp, set, progress, cancel, g);
      } catch (const Cancelled&) {
        if (!req.checkpointPath.empty() && ck.valid) {
          save.phase = rollresume::Data::MainRun;
          save.hasDem = gp != nullptr;
          if (gp) save.dem = gran.state;
          save.sim = std::move(ck);
          writeCheckpoint();
        }
        throw;
      }
    };
    set.stopBelowContactSteps = trialPhase == 1 ? trial->contactSteps : 0.0;
    mainRun();
    if (trialPhase == 1) {
      trial->steps = res.series.steps;
      trial->kept = !res.series.approachStop;
      noteTrial();  // the steps it ran, for a checkpoint of what follows
      if (!trial->kept) {
        trial->stoppedAt = res.series.maxApproachTime;
        trial->approachSpeed = res.series.maxApproachSpeed;
        trial->approachSteps = core::contactTimeAt(*trialModel, trial->approachSpeed) / trialModel->dt;
        progress.warning("trial step stopped at t = " + detail::printNum(trial->stoppedAt, "%.4g") + " s: an approach at " +
                         detail::printNum(trial->approachSpeed, "%.3g") + " m/s would last " +
                         detail::printNum(trial->approachSteps, "%.3g") + " steps, fewer than " +
                         detail::formatNumber(trial->contactSteps) + "; the roll runs again at the solver's step (dt " +
                         detail::printNum(fineModel->dt, "%.4g") + " s)");
        trialPhase = 2;
        noteTrial();
        startFromPacking(fineModel);
        ck = RollCheckpoint{};  // the run starts afresh
        set.stopBelowContactSteps = 0.0;
        mainRun();
      }
    }
  }
  res.trial = trial;
  set.checkpoint = nullptr;
  set.autosave = nullptr;
  res.response = analyseResponse(res.series, wave.omega, req.steady);
  res.residual = residualStability(totalIntact, disp, cargoMass, res.response.comShift, res.limitAngle, req.lengthScale, g);
  res.response.shiftHeel = res.residual.heel;
  if (gp) {
    res.halfCycles = halfCycles(res.series);
    res.flow = cargoFlow(res.halfCycles, req.flowShiftDiameters * gran.model->dMean);
    const double limit = gran.model->spec.solver.overlapWarning;
    if (res.series.maxOverlapRatio > limit)
      warn(detail::overlapWarningText(res.series.maxOverlapRatio,
                                      "at t = " + detail::printNum(res.series.maxOverlapTime, "%.4g") + " s", limit));
    RollSeries& rs = res.series;
    if (rs.maxApproachSpeed > 0.0) {
      rs.fastestContactSteps = core::contactTimeAt(*gran.model, rs.maxApproachSpeed) / gran.model->dt;
      if (rs.fastestContactSteps < core::kSafeContactTimeFraction)
        warn(detail::approachWarningText(rs.maxApproachSpeed, "at t = " + detail::printNum(rs.maxApproachTime, "%.4g") + " s",
                                         rs.fastestContactSteps, core::kSafeContactTimeFraction,
                                         gran.model->spec.solver.impactSpeed));
    }
  }

  if (req.criticalAmplitude) {
    if (req.cargo == CargoMode::Granular)
      warn("critical amplitude with granular cargo: every bisection step is a full DEM run from the same packing");
    CriticalAmplitudeSpec cs = req.critical;
    // The runs done (for a checkpoint), and those an interrupted run had done (replayed).
    std::vector<std::tuple<double, double, bool>> runsDone;
    const std::vector<std::tuple<double, double, bool>> none;
    const auto& replay = resumed && resumed->phase == rollresume::Data::Critical ? resumed->criticalRuns : none;
    auto capsRun = [&](double a, double phase) {
      Excitation w = wave;
      w.amplitude = a;
      w.phase = phase;
      RollRunSettings s2 = set;
      s2.observer.reset();  // the bisection runs are not shown
      s2.checkpoint = nullptr;
      s2.duration = cs.duration;
      s2.stopAtCapsize = true;
      s2.phi0 = 0.0;
      s2.rate0 = 0.0;
      NullProgress quiet;
      if (gp) {
        GranularCargo g2;
        g2.model = fineModel;  // the solver's step, whatever the main run's (a trial's)
        g2.state = packed;
        g2.ws = core::makeWorkspace(*g2.model);
        g2.state.forcesValid = false;
        g2.scale = gran.scale;
        g2.motionSpeed = gran.motionSpeed;
        return simulateRoll(hull, w, cargo, &g2, s2, quiet, cancel, g).capsized;
      }
      return simulateRoll(hull, w, cargo, nullptr, s2, quiet, cancel, g).capsized;
    };
    // The checkpoint of this phase: the finished main series and the runs done so far
    // (written on a cancel, and every checkpointInterval s between runs).
    auto saveCritical = [&] {
      save.phase = rollresume::Data::Critical;
      save.hasDem = false;
      save.dem = core::State{};
      save.sim = RollCheckpoint{};
      save.sim.series = res.series;
      save.criticalRuns = runsDone;
      writeCheckpoint();
    };
    detail::WallInterval criticalSave(req.checkpointInterval);
    auto caps = [&](double a, double phase) {
      const std::size_t done = runsDone.size();
      bool capsized;
      if (done < replay.size() && std::get<0>(replay[done]) == a && std::get<1>(replay[done]) == phase)
        capsized = std::get<2>(replay[done]);
      else
        capsized = capsRun(a, phase);
      runsDone.emplace_back(a, phase, capsized);
      if (!req.checkpointPath.empty() && req.checkpointInterval > 0.0 && criticalSave.due()) saveCritical();
      return capsized;
    };
    if (res.limitAngle > 0.0) {
      try {
        res.critical = criticalAmplitude(wave.omega, caps, cs, progress, cancel);
      } catch (const Cancelled&) {
        if (!req.checkpointPath.empty()) saveCritical();
        throw;
      }
    } else {
      warn("critical amplitude skipped: no limiting angle");
    }
  }
  res.wallSeconds = elapsed();
  if (!req.outDir.empty()) writeRollOutputs(res, req.outDir);
  // Complete: a checkpoint left from an interrupted run is spent.
  std::error_code ec;
  if (!req.checkpointPath.empty()) fs::remove(req.checkpointPath, ec);
  if (!req.resumeFrom.empty()) fs::remove(req.resumeFrom, ec);
  return res;
}

}  // namespace bulkshift::assess
