// Loading-condition files (schema "bulkshift.condition/1"): JSON -> LoadingCondition, every
// problem reported as "<file>: <pointer>: expected <what>, got <value>", all at once, in one
// core::InputError. Field by field with units: docs/loading-condition.md.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

#include "../json_util.hpp"
#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/assess/condition.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/core/vec.hpp"
#include "bulkshift/rules/formulas.hpp"

namespace bulkshift::assess {

namespace fs = std::filesystem;
using detail::ObjectReader;
using detail::Range;
using detail::Reporter;
using json = nlohmann::json;

const char* toString(Compartment c) {
  switch (c) {
    case Compartment::PartlyFilled: return "partly_filled";
    case Compartment::FilledTrimmed: return "filled_trimmed";
    case Compartment::FilledUntrimmed: return "filled_untrimmed";
  }
  return "?";
}
const char* toString(AorMethod m) {
  switch (m) {
    case AorMethod::TiltingBox: return "tilting_box";
    case AorMethod::Shipboard: return "shipboard";
    case AorMethod::Simulated: return "simulated";
  }
  return "?";
}
std::optional<SimulateMode> simulateModeFromString(const std::string& s) {
  if (s == "none") return SimulateMode::None;
  if (s == "tilt") return SimulateMode::Tilt;
  if (s == "roll") return SimulateMode::Roll;
  if (s == "all") return SimulateMode::All;
  return std::nullopt;
}
const char* toString(SimulateMode m) {
  switch (m) {
    case SimulateMode::None: return "none";
    case SimulateMode::Tilt: return "tilt";
    case SimulateMode::Roll: return "roll";
    case SimulateMode::All: return "all";
  }
  return "?";
}

std::optional<std::pair<double, double>> Voyage::regularWave() const {
  if (waveAmplitude && waveFrequency) return std::make_pair(*waveAmplitude, *waveFrequency);
  if (waveHeight && wavePeriod) return std::make_pair(0.5 * *waveHeight, 2.0 * core::kPi / *wavePeriod);
  return std::nullopt;
}

namespace {

constexpr double kTonne = 1000.0;

const json* child(const json* node, std::string_view key) {
  if (node == nullptr || !node->is_object()) return nullptr;
  const auto it = node->find(std::string(key));
  return it == node->end() ? nullptr : &*it;
}

/// Each element of an array at key; reports a non-array.
template <class F>
void forEach(ObjectReader& r, std::string_view key, bool required, const std::string& what, F f) {
  const json* a = r.get(key);
  if (a == nullptr) {
    if (required) r.reporter().expected(r.pointer(key), what, nullptr);
    return;
  }
  if (!a->is_array()) {
    r.reporter().expected(r.pointer(key), what, a);
    return;
  }
  for (std::size_t i = 0; i < a->size(); ++i) f(&(*a)[i], detail::childPointer(r.pointer(key), i), i);
}

/// A date "YYYY-MM-DD" (checked with the rules' date functions).
bool readDate(ObjectReader& r, std::string_view key, std::string& out) {
  std::string s;
  if (!r.has(key)) return false;
  if (!r.string(key, s)) return false;
  try {
    (void)rules::daysBetween(s, s);
  } catch (const std::exception&) {
    r.reporter().expected(r.pointer(key), "a date YYYY-MM-DD", r.get(key));
    return false;
  }
  out = s;
  return true;
}

/// An angle in degrees -> rad.
bool readAngle(ObjectReader& r, std::string_view key, std::optional<double>& out, const Range& degRange) {
  std::optional<double> d;
  if (!r.number(key, d, degRange)) return false;
  out = *d * core::kDegToRad;
  return true;
}

std::string resolve(const std::string& baseDir, const std::string& p) {
  const fs::path q(p);
  return (q.is_absolute() || baseDir.empty() ? q : fs::path(baseDir) / q).lexically_normal().string();
}

void readCurve(ObjectReader& r, std::string_view key, std::vector<std::pair<double, double>>& out) {
  const json* a = r.get(key);
  const std::string what = "a list of [heel_deg, value_m] pairs, heel ascending from 0, at least 3";
  if (a == nullptr) return;
  if (!a->is_array() || a->size() < 3) {
    r.reporter().expected(r.pointer(key), what, a);
    return;
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    const json& p = (*a)[i];
    const std::string ptr = detail::childPointer(r.pointer(key), i);
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
        !std::isfinite(p[0].get<double>()) || !std::isfinite(p[1].get<double>())) {
      r.reporter().expected(ptr, "[heel_deg, value_m]", &p);
      continue;
    }
    const double h = p[0].get<double>(), v = p[1].get<double>();
    if (i == 0 && h != 0.0) r.reporter().expected(ptr + "/0", "0 (the curve starts upright)", &p[0]);
    if (!out.empty() && !(h * core::kDegToRad > out.back().first))
      r.reporter().expected(ptr + "/0", "a heel above the previous point's", &p[0]);
    if (h > 180.0) r.reporter().expected(ptr + "/0", "a heel <= 180 deg", &p[0]);
    out.emplace_back(h * core::kDegToRad, v);
  }
}

void readTables(const Reporter& rep, const json* node, const std::string& ptr, HydrostaticTables& t) {
  ObjectReader r(rep, node, ptr,
                 {"displacement_t", "kg_m", "km_m", "draft_m", "draft_fore_m", "draft_aft_m", "gz_m", "kn_m",
                  "deck_edge_immersion_deg", "_source", "_notes"});
  if (!r.ok()) return;
  double disp = 0.0;
  if (r.number("displacement_t", disp, Range::gt(0.0), true)) t.displacement = disp * kTonne;
  r.number("kg_m", t.kg, Range::gt(0.0), true);
  r.number("km_m", t.km, Range::gt(0.0), true);
  r.number("draft_m", t.draftMean, Range::gt(0.0), true);
  r.number("draft_fore_m", t.draftFore, Range::gt(0.0));
  r.number("draft_aft_m", t.draftAft, Range::gt(0.0));
  std::optional<double> de;
  if (readAngle(r, "deck_edge_immersion_deg", de, Range::between(0.0, false, 90.0, true))) t.deckEdgeImmersion = *de;
  else if (!r.has("deck_edge_immersion_deg"))
    rep.expected(r.pointer("deck_edge_immersion_deg"), "the deck-edge immersion angle, deg (from the booklet)", nullptr);
  if (r.has("gz_m") == r.has("kn_m")) {
    rep.expected(ptr, "exactly one of gz_m (GZ at the condition's KG, m) or kn_m (KN cross curve, m)",
                 r.has("gz_m") ? r.get("gz_m") : nullptr);
  } else {
    t.curveIsKn = r.has("kn_m");
    readCurve(r, t.curveIsKn ? "kn_m" : "gz_m", t.curve);
  }
}

void readShip(const Reporter& rep, const json& doc, const std::string& baseDir, ShipSpec& s, core::Diagnostics& diag) {
  const json* node = child(&doc, "ship");
  ObjectReader r(rep, node, "/ship",
                 {"name", "vessel", "tables", "length_m", "breadth_m", "depth_m", "block_coefficient",
                  "bilge_keel_area_m2", "sharp_bilge", "windage_area_m2", "windage_lever_m", "flooding_angle_deg",
                  "bulk_carrier", "single_side_skin", "meets_hold_flooding_requirements",
                  "specially_fitted_for_group_a", "age_years", "deadweight_fraction", "_source", "_notes"},
                 "a ship object");
  if (!r.ok()) return;
  r.string("name", s.name);
  if (r.has("vessel") == r.has("tables")) {
    rep.expected("/ship", "exactly one of \"vessel\" (a vessel file name or an inline vessel) or \"tables\"",
                 r.has("vessel") ? r.get("vessel") : nullptr);
  } else if (r.has("vessel")) {
    const json* v = r.get("vessel");
    if (v->is_string() && !v->get<std::string>().empty()) {
      const std::string p = resolve(baseDir, v->get<std::string>());
      try {
        s.vessel = loadVessel(p);
      } catch (const core::InputError& e) {
        diag.append(e.diagnostics());
        rep.error("/ship/vessel", "the vessel file " + p + " has errors (above)");
      }
    } else if (v->is_object()) {
      try {
        s.vessel = parseVessel(*v, rep.file);
      } catch (const core::InputError& e) {
        // The vessel's pointers are relative to its object: put them under /ship/vessel.
        for (auto d : e.diagnostics().items) {
          const std::string pre = rep.file + ": ";
          if (d.path.rfind(pre, 0) == 0) d.path = pre + "/ship/vessel" + d.path.substr(pre.size());
          else if (d.path == rep.file) d.path = pre + "/ship/vessel";
          diag.items.push_back(d);
        }
      }
    } else {
      rep.expected("/ship/vessel", "a vessel file name or an inline vessel object (docs/hydrostatics.md)", v);
    }
  } else {
    HydrostaticTables t;
    readTables(rep, r.get("tables"), "/ship/tables", t);
    s.tables = t;
  }
  const bool haveVessel = s.vessel.has_value();
  if (haveVessel && s.name.empty()) s.name = s.vessel->name;
  r.number("length_m", s.length, Range::gt(0.0), !haveVessel);
  if (haveVessel && !r.has("length_m")) s.length = s.vessel->length;
  r.number("breadth_m", s.breadth, Range::gt(0.0), !haveVessel);
  if (haveVessel && !r.has("breadth_m")) s.breadth = s.vessel->hull.beam;
  r.number("depth_m", s.depth, Range::gt(0.0), !haveVessel);
  if (haveVessel && !r.has("depth_m")) s.depth = s.vessel->hull.depth;
  r.number("block_coefficient", s.blockCoefficient, Range::between(0.0, false, 1.0, true), true);
  r.number("bilge_keel_area_m2", s.bilgeKeelArea, Range::ge(0.0), true);
  r.boolean("sharp_bilge", s.sharpBilge);
  r.number("windage_area_m2", s.windageArea, Range::gt(0.0), true);
  r.number("windage_lever_m", s.windageLever, Range::gt(0.0), true);
  readAngle(r, "flooding_angle_deg", s.floodingAngle, Range::between(0.0, false, 90.0, true));
  // The checks integrate and search the curve up to 40 deg (IS Code areas) and phi2 = 50 deg
  // (weather criterion), or the flooding angle when it is smaller: a table must reach that
  // far (past its last point it would be made up).
  if (s.tables && !s.tables->curve.empty()) {
    const char* key = s.tables->curveIsKn ? "kn_m" : "gz_m";
    const json* pts = child(r.get("tables"), key);
    const double need = std::min(50.0 * core::kDegToRad, s.floodingAngle.value_or(50.0 * core::kDegToRad));
    if (pts && pts->is_array() && pts->size() == s.tables->curve.size() && s.tables->curve.back().first < need - 1e-12) {
      const std::size_t last = pts->size() - 1;
      rep.expected(detail::childPointer("/ship/tables/" + std::string(key), last) + "/0",
                   "a curve up to at least " + detail::formatNumber(need * core::kRadToDeg) +
                       " deg (the IS Code's areas to 40 deg and the weather criterion's phi2 to 50 deg, or the "
                       "flooding angle when smaller): the last point's heel",
                   &(*pts)[last][0]);
    }
  }
  auto optBool = [&](std::string_view k, std::optional<bool>& out) {
    bool b = false;
    if (r.has(k) && r.boolean(k, b)) out = b;
  };
  optBool("bulk_carrier", s.isBulkCarrier);
  optBool("single_side_skin", s.singleSideSkin);
  optBool("meets_hold_flooding_requirements", s.meetsHoldFlooding);
  optBool("specially_fitted_for_group_a", s.speciallyFittedGroupA);
  r.number("age_years", s.ageYears, Range::ge(0.0));
  r.number("deadweight_fraction", s.deadweightFraction, Range::between(0.0, true, 1.5, true));
}

void readCargo(const Reporter& rep, const json* node, const std::string& ptr, const std::string& baseDir, CargoSpec& c) {
  ObjectReader r(rep, node, ptr,
                 {"bcsn", "group", "cohesive", "grain", "bulk_density_t_per_m3", "stowage_factor_m3_per_t",
                  "angle_of_repose_deg", "aor_method", "moisture_content_pct", "tml_pct", "mc_test_date",
                  "tml_test_date", "loading_date", "rain_since_mc_test", "dem", "_source", "_notes"},
                 "a cargo object");
  if (!r.ok()) return;
  r.string("bcsn", c.bcsn, true);
  if (r.string("group", c.group, true)) {
    if (c.group == "A") c.groupA = true;
    else if (c.group == "B") c.groupB = true;
    else if (c.group == "A and B") c.groupA = c.groupB = true;
    else if (c.group != "C") rep.expected(r.pointer("group"), "\"A\", \"B\", \"C\" or \"A and B\"", r.get("group"));
  }
  r.boolean("cohesive", c.cohesive, true);
  r.boolean("grain", c.isGrain);
  if (r.has("bulk_density_t_per_m3") == r.has("stowage_factor_m3_per_t")) {
    rep.expected(ptr, "exactly one of bulk_density_t_per_m3 or stowage_factor_m3_per_t",
                 r.has("bulk_density_t_per_m3") ? r.get("bulk_density_t_per_m3") : nullptr);
  } else if (r.has("bulk_density_t_per_m3")) {
    double d = 0.0;
    if (r.number("bulk_density_t_per_m3", d, Range::between(0.0, false, 10.0, true))) c.bulkDensity = d * 1000.0;
  } else {
    double sf = 0.0;
    if (r.number("stowage_factor_m3_per_t", sf, Range::between(0.1, true, 10.0, true))) {
      c.bulkDensity = 1000.0 / sf;
      c.densityFromStowageFactor = true;
    }
  }
  readAngle(r, "angle_of_repose_deg", c.angleOfRepose, Range::between(0.0, false, 90.0, false));
  std::string m;
  if (r.string("aor_method", m)) {
    if (m == "tilting_box") c.aorMethod = AorMethod::TiltingBox;
    else if (m == "shipboard") c.aorMethod = AorMethod::Shipboard;
    else if (m == "simulated") c.aorMethod = AorMethod::Simulated;
    else rep.expected(r.pointer("aor_method"), "\"tilting_box\", \"shipboard\" or \"simulated\"", r.get("aor_method"));
  }
  if (c.angleOfRepose && !r.has("aor_method"))
    rep.expected(r.pointer("aor_method"), "the method of the angle of repose (tilting_box, shipboard, simulated)",
                 nullptr);
  if (!c.angleOfRepose && r.has("aor_method"))
    rep.expected(r.pointer("angle_of_repose_deg"), "the angle of repose its aor_method names, deg", nullptr);
  r.number("moisture_content_pct", c.moistureContentPct, Range::between(0.0, true, 100.0, false));
  r.number("tml_pct", c.tmlPct, Range::between(0.0, false, 100.0, false));
  const bool haveMc = readDate(r, "mc_test_date", c.mcTestDate);
  const bool haveTml = readDate(r, "tml_test_date", c.tmlTestDate);
  const bool haveLoad = readDate(r, "loading_date", c.loadingDate);
  if (haveLoad) {
    if (haveMc && rules::daysBetween(c.mcTestDate, c.loadingDate) < 0)
      rep.expected(r.pointer("mc_test_date"), "a date on or before the loading date " + c.loadingDate, r.get("mc_test_date"));
    if (haveTml && rules::daysBetween(c.tmlTestDate, c.loadingDate) < 0)
      rep.expected(r.pointer("tml_test_date"), "a date on or before the loading date " + c.loadingDate,
                   r.get("tml_test_date"));
  }
  bool rain = false;
  if (r.has("rain_since_mc_test") && r.boolean("rain_since_mc_test", rain)) c.rainSinceMcTest = rain;
  if (r.has("dem")) {
    const std::string dp = r.pointer("dem");
    ObjectReader d(rep, r.get("dem"), dp,
                   {"tilt_case", "heap_formation_angle_deg", "angle_of_repose_deg", "source", "material_calibrated",
                    "material_note", "_source", "_notes"},
                   "a dem object");
    if (d.ok()) {
      std::string tc;
      if (d.string("tilt_case", tc)) c.tiltCase = resolve(baseDir, tc);
      readAngle(d, "heap_formation_angle_deg", c.demHeapFormationAngle, Range::between(0.0, false, 90.0, false));
      readAngle(d, "angle_of_repose_deg", c.demAngleOfRepose, Range::between(0.0, false, 90.0, false));
      d.string("source", c.demSource);
      d.boolean("material_calibrated", c.materialCalibrated);
      d.string("material_note", c.materialNote, false, false);
    }
  }
}

void readHold(const Reporter& rep, const json* node, const std::string& ptr, const ShipSpec& ship,
              const std::string& baseDir, HoldLoading& h) {
  ObjectReader r(rep, node, ptr,
                 {"name", "vessel_hold", "section_m", "length_m", "hatch_width_m", "hatch_coaming_height_m", "fill",
                  "compartment", "trimmed", "surface_unevenness_m", "approved_trimming_equipment",
                  "max_cargo_mass_t", "grain_table_vhm_m4", "cargo", "_source", "_notes"},
                 "a hold object");
  if (!r.ok()) return;
  r.string("name", h.name, true);
  if (r.has("vessel_hold") == r.has("section_m")) {
    rep.expected(ptr, "exactly one of vessel_hold (a hold name of the vessel) or section_m (the hold polygon)",
                 r.has("vessel_hold") ? r.get("vessel_hold") : nullptr);
  } else if (r.has("vessel_hold")) {
    std::string vh;
    if (r.string("vessel_hold", vh)) {
      if (!ship.vessel) {
        rep.expected(r.pointer("vessel_hold"), "section_m (the ship is given by tables: it has no holds)", r.get("vessel_hold"));
      } else {
        bool found = false;
        std::string names;
        for (const auto& vhold : ship.vessel->holds) {
          names += (names.empty() ? "\"" : ", \"") + vhold.name + "\"";
          if (vhold.name == vh) {
            h.section = vhold.polygon;
            h.length = vhold.length;
            found = true;
          }
        }
        if (!found)
          rep.expected(r.pointer("vessel_hold"), "a hold of the vessel (" + (names.empty() ? "none" : names + "\"") + ")",
                       r.get("vessel_hold"));
      }
    }
  } else {
    std::vector<core::Vec2> pts;
    if (r.points("section_m", pts, 3)) {
      const auto problems = checkPolygon(pts);
      if (!problems.empty())
        rep.error(r.pointer("section_m"), "expected a simple polygon (hull axes, m), got " + problems.front());
      else
        h.section = std::move(pts);
    }
  }
  if (r.has("length_m")) r.number("length_m", h.length, Range::gt(0.0));
  else if (r.has("section_m")) rep.expected(r.pointer("length_m"), "the hold length, m", nullptr);
  r.number("hatch_width_m", h.hatchWidth, Range::gt(0.0));
  r.number("hatch_coaming_height_m", h.hatchCoamingHeight, Range::ge(0.0));
  {
    const std::string fp = r.pointer("fill");
    ObjectReader f(rep, r.get("fill"), fp, {"mass_t", "volume_m3", "height_m"}, "a fill object (one of mass_t, volume_m3, height_m)");
    if (!r.has("fill")) rep.expected(fp, "a fill object (one of mass_t, volume_m3, height_m)", nullptr);
    else if (f.ok()) {
      const int n = int(f.has("mass_t")) + int(f.has("volume_m3")) + int(f.has("height_m"));
      if (n != 1) rep.expected(fp, "exactly one of mass_t, volume_m3, height_m", r.get("fill"));
      else if (f.has("mass_t")) {
        double m = 0;
        if (f.number("mass_t", m, Range::gt(0.0))) { h.fillKind = FillKind::Mass; h.fillValue = m * kTonne; }
      } else if (f.has("volume_m3")) {
        if (f.number("volume_m3", h.fillValue, Range::gt(0.0))) h.fillKind = FillKind::Volume;
      } else if (f.number("height_m", h.fillValue, Range::gt(0.0))) {
        h.fillKind = FillKind::Height;
      }
    }
  }
  std::string comp;
  if (r.string("compartment", comp)) {
    if (comp == "partly_filled") h.compartment = Compartment::PartlyFilled;
    else if (comp == "filled_trimmed") h.compartment = Compartment::FilledTrimmed;
    else if (comp == "filled_untrimmed") h.compartment = Compartment::FilledUntrimmed;
    else rep.expected(r.pointer("compartment"), "\"partly_filled\", \"filled_trimmed\" or \"filled_untrimmed\"", r.get("compartment"));
  }
  r.boolean("trimmed", h.trimmed);
  r.number("surface_unevenness_m", h.surfaceUnevenness, Range::ge(0.0));
  bool ate = false;
  if (r.has("approved_trimming_equipment") && r.boolean("approved_trimming_equipment", ate)) h.approvedTrimmingEquipment = ate;
  std::optional<double> maxT;
  if (r.number("max_cargo_mass_t", maxT, Range::gt(0.0))) h.maxCargoMass = *maxT * kTonne;
  r.number("grain_table_vhm_m4", h.grainTableVhm, Range::ge(0.0));
  if (!r.has("cargo")) rep.expected(r.pointer("cargo"), "a cargo object", nullptr);
  else readCargo(rep, r.get("cargo"), r.pointer("cargo"), baseDir, h.cargo);
}

}  // namespace

LoadingCondition parseCondition(const json& doc, const std::string& file, const std::string& baseDir) {
  core::Diagnostics diag;
  const Reporter rep{file, &diag};
  LoadingCondition c;
  c.source = file;
  c.baseDir = baseDir;
  c.document = doc;
  ObjectReader top(rep, &doc, "",
                   {"schema", "name", "description", "date", "ship", "loading", "holds", "voyage", "simulations",
                    "_source", "_notes"},
                   "a loading-condition object");
  if (!top.ok()) throw core::InputError(diag);
  std::string schema;
  if (top.string("schema", schema, true) && schema != "bulkshift.condition/1")
    rep.expected("/schema", "\"bulkshift.condition/1\"", top.get("schema"));
  top.string("name", c.name, true);
  top.string("description", c.description, false, false);
  if (top.has("date")) readDate(top, "date", c.date);
  if (!top.has("ship")) rep.expected("/ship", "a ship object", nullptr);
  else readShip(rep, doc, baseDir, c.ship, diag);

  // Loading: masses, free surfaces.
  if (top.has("loading")) {
    ObjectReader l(rep, top.get("loading"), "/loading",
                   {"include_hull_mass", "displacement_t", "kg_m", "masses", "free_surface", "_source", "_notes"},
                   "a loading object");
    if (l.ok()) {
      l.boolean("include_hull_mass", c.includeHullMass);
      std::optional<double> d;
      if (l.number("displacement_t", d, Range::gt(0.0))) c.displacementGiven = *d * kTonne;
      l.number("kg_m", c.kgGiven, Range::gt(0.0));
      if (c.displacementGiven.has_value() != c.kgGiven.has_value())
        rep.expected("/loading", "displacement_t and kg_m together (or neither: the mass items are summed)",
                     top.get("loading"));
      forEach(l, "masses", false, "a list of mass items {name, mass_t, kg_m, tcg_m}",
              [&](const json* n, const std::string& p, std::size_t) {
                ObjectReader m(rep, n, p, {"name", "mass_t", "kg_m", "tcg_m", "_source", "_notes"}, "a mass item");
                if (!m.ok()) return;
                MassItem it;
                double t = 0.0;
                bool good = m.string("name", it.name, true);
                good = m.number("mass_t", t, Range::gt(0.0), true) && good;
                good = m.number("kg_m", it.kg, Range::any(), true) && good;
                m.number("tcg_m", it.tcg, Range::any());
                it.mass = t * kTonne;
                if (good) c.masses.push_back(it);
              });
      forEach(l, "free_surface", false, "a list of tanks {name, moment_t_m}",
              [&](const json* n, const std::string& p, std::size_t) {
                ObjectReader m(rep, n, p, {"name", "moment_t_m", "_source"}, "a tank {name, moment_t_m}");
                if (!m.ok()) return;
                std::string name;
                double fsm = 0.0;
                bool good = m.string("name", name, true);
                good = m.number("moment_t_m", fsm, Range::ge(0.0), true) && good;
                if (good) c.freeSurfaceMoments.emplace_back(name, fsm * kTonne);
              });
    }
  }
  if (c.ship.tables && (top.has("loading") && (c.kgGiven || !c.masses.empty())))
    rep.expected("/loading", "nothing with ship tables (their displacement_t and kg_m are the condition's), except free_surface",
                 top.get("loading"));

  // Holds.
  std::set<std::string> names;
  forEach(top, "holds", true, "a list of holds", [&](const json* n, const std::string& p, std::size_t) {
    HoldLoading h;
    readHold(rep, n, p, c.ship, baseDir, h);
    if (!h.name.empty() && !names.insert(h.name).second)
      rep.expected(p + "/name", "a hold name not used before", child(n, "name"));
    c.holds.push_back(std::move(h));
  });

  if (top.has("voyage")) {
    ObjectReader v(rep, top.get("voyage"), "/voyage",
                   {"description", "wave_height_m", "wave_period_s", "wave_amplitude_m", "wave_frequency_rad_per_s",
                    "beam_seas", "_source", "_notes"},
                   "a voyage object");
    if (v.ok()) {
      v.string("description", c.voyage.description, false, false);
      v.number("wave_height_m", c.voyage.waveHeight, Range::ge(0.0));
      v.number("wave_period_s", c.voyage.wavePeriod, Range::gt(0.0));
      v.number("wave_amplitude_m", c.voyage.waveAmplitude, Range::ge(0.0));
      v.number("wave_frequency_rad_per_s", c.voyage.waveFrequency, Range::gt(0.0));
      v.boolean("beam_seas", c.voyage.beamSeas);
      if (v.has("wave_height_m") != v.has("wave_period_s"))
        rep.expected("/voyage", "wave_height_m and wave_period_s together", top.get("voyage"));
      if (v.has("wave_amplitude_m") != v.has("wave_frequency_rad_per_s"))
        rep.expected("/voyage", "wave_amplitude_m and wave_frequency_rad_per_s together", top.get("voyage"));
    }
  }
  if (top.has("simulations")) {
    ObjectReader s(rep, top.get("simulations"), "/simulations", {"mode", "roll_case", "roll_hold", "tilt_seeds", "_source", "_notes"},
                   "a simulations object");
    if (s.ok()) {
      std::string m;
      if (s.string("mode", m)) {
        if (const auto mode = simulateModeFromString(m)) c.simulate.mode = *mode;
        else rep.expected("/simulations/mode", "\"none\", \"tilt\", \"roll\" or \"all\"", s.get("mode"));
      }
      std::string rc;
      if (s.string("roll_case", rc)) c.simulate.rollCase = resolve(baseDir, rc);
      if (s.string("roll_hold", c.simulate.rollHold) && !names.count(c.simulate.rollHold))
        rep.expected("/simulations/roll_hold", "the name of one of the condition's holds", s.get("roll_hold"));
      s.integer("tilt_seeds", c.simulate.tiltSeeds, 1, 100);
    }
  }
  if (diag.hasErrors()) throw core::InputError(diag);
  return c;
}

LoadingCondition loadCondition(const std::string& path, const std::vector<std::string>& sets) {
  json doc = loadJsonDocument(path);
  applySets(doc, sets, path);
  return parseCondition(doc, path, fs::path(path).parent_path().string());
}

}  // namespace bulkshift::assess
