// The assessment service: facts from a loading condition (hydrostatics, IS Code, weather
// criterion, Grain Code, IMSBC cargo facts, simulations), the rules, the report model and
// its files. Facts are computed here; the rule files decide (docs/rules.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../json_util.hpp"
#include "bulkshift/assess/assessment.hpp"
#include "bulkshift/assess/output_dir.hpp"
#include "bulkshift/assess/roll.hpp"
#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/core/vec.hpp"
#include "bulkshift/rules/atomic_write.hpp"
#include "bulkshift/rules/catalogue.hpp"
#include "bulkshift/rules/engine.hpp"
#include "bulkshift/rules/formulas.hpp"
#include "bulkshift/rules/hash.hpp"
#include "bulkshift/rules/svg_plot.hpp"
#include "../num_text.hpp"

namespace bulkshift::assess {

namespace fs = std::filesystem;
using rules::Provenance;

namespace {

constexpr double kDeg = core::kDegToRad;
constexpr double kRad = core::kRadToDeg;

std::string fmt(double x, const char* f = "%.4g") { return detail::printNum(x + 0.0, f, "-"); }  // + 0.0: no "-0"
std::string fdeg(double rad) { return fmt(rad * kRad, "%.2f"); }
/// A declared angle (read in degrees, kept in rad) back in degrees as it was written: the rad
/// round trip alone moves some (30 deg comes back 29.999999999999996, 12 deg 12.000000000000002)
/// to the other side of a rule's exact limit. Rounded to 1e-9 deg, far below any declared digit.
double declaredDeg(double rad) { return std::round(rad * kRad * 1e9) / 1e9; }

/// Linear interpolation in a (heel, value) table; odd continuation below 0.
double tableAt(const std::vector<std::pair<double, double>>& t, double phi) {
  if (phi < 0.0) return -tableAt(t, -phi);
  if (phi >= t.back().first) return t.back().second;
  const auto it = std::upper_bound(t.begin(), t.end(), phi, [](double p, const auto& e) { return p < e.first; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  return a.second + (b.second - a.second) * (phi - a.first) / (b.first - a.first);
}

/// Whether a hold's cargo is carried under the grain provisions (Grain Code; IMSBC 5.3.2).
bool underGrainProvisions(const CargoSpec& c, std::optional<double> aorTiltingBox) {
  return c.isGrain || (!c.cohesive && aorTiltingBox && *aorTiltingBox <= 30.0 * kDeg + 1e-12);
}

std::optional<double> tiltingBoxAor(const CargoSpec& c) {
  if (!c.angleOfRepose) return std::nullopt;
  if (c.aorMethod == AorMethod::Shipboard) return rules::tiltingBoxFromShipboardDeg(*c.angleOfRepose * kRad) * kDeg;
  return c.angleOfRepose;
}

}  // namespace

AssessmentResult computeFacts(const LoadingCondition& c, const std::string& catalogueRoot) {
  AssessmentResult res;
  AssessmentDetails& d = res.details;
  rules::FactSheet& s = res.facts;
  const ShipSpec& ship = c.ship;
  const std::string src = c.source.empty() ? std::string("condition") : fs::path(c.source).filename().string();
  auto decl = [&](const std::string& ptr) { return src + " " + ptr; };

  // Holds: the fill.
  for (std::size_t i = 0; i < c.holds.size(); ++i)
    d.fills.push_back(resolveFill(c.holds[i], c.source, "/holds/" + std::to_string(i) + "/fill"));

  // Displacement, KG, draft, GM.
  double tcg = 0.0;
  const double g = ship.vessel ? ship.vessel->gravity : 9.81;
  if (ship.tables) {
    const auto& t = *ship.tables;
    d.displacement = t.displacement;
    d.kgSolid = t.kg;
    d.draft = t.draftMean;
    d.gmSolid = t.km - t.kg;
  } else {
    const Vessel& v = *ship.vessel;
    if (c.displacementGiven) {
      d.displacement = *c.displacementGiven;
      d.kgSolid = *c.kgGiven;
      d.notes.push_back("displacement and KG as given in /loading (the hold cargo is taken as included)");
    } else {
      double m = 0.0, mz = 0.0, mx = 0.0;
      auto add = [&](double mass, double kg, double x) {
        m += mass;
        mz += mass * kg;
        mx += mass * x;
      };
      if (c.includeHullMass) add(v.hullMass, v.hullCentreOfGravity.y(), v.hullCentreOfGravity.x());
      for (const auto& f : d.fills) add(f.mass, f.centroid.y(), f.centroid.x());
      for (const auto& it : c.masses) add(it.mass, it.kg, it.tcg);
      if (!(m > 0.0)) {
        core::Diagnostics dg;
        dg.error(detail::locate(c.source, "/loading"), "expected mass items: the condition weighs nothing");
        throw core::InputError(dg);
      }
      d.displacement = m;
      d.kgSolid = mz / m;
      tcg = mx / m;
    }
    d.draft = draftForDisplacement(v, d.displacement);
    d.gmSolid = uprightHydrostatics(v, d.draft).km - d.kgSolid;
  }
  for (const auto& t : c.freeSurfaceMoments) d.freeSurfaceMoment += t.second;
  const double fsc = d.freeSurfaceMoment / d.displacement;  // virtual rise of G, m
  d.kgFluid = d.kgSolid + fsc;
  d.gmFluid = d.gmSolid - fsc;

  // The GZ curve at the fluid KG, on the side the ship lists to.
  const double tcgZero = ship.vessel ? 1e-9 * ship.vessel->hull.beam : 0.0;  // m: G on the centreplane
  const bool listsToPlusX = !ship.tables && tcg > tcgZero;
  Vessel mirror;  // the ship mirrored, when it lists to +x
  StabilityCurve curve;
  curve.gm0 = d.gmFluid;
  if (ship.tables) {
    const auto& t = *ship.tables;
    const auto pts = t.curve;
    const bool kn = t.curveIsKn;
    const double kgF = d.kgFluid;
    curve.gz = [pts, kn, kgF, fsc](double p) {
      const double v = tableAt(pts, p);
      return kn ? v - kgF * std::sin(p) : v - fsc * std::sin(p);
    };
    curve.maxHeel = pts.back().first;
    curve.deckEdgeImmersion = t.deckEdgeImmersion;
    curve.floodingAngle = ship.floodingAngle;
    for (const auto& p : pts) d.curve.emplace_back(p.first, curve.gz(p.first));
  } else {
    // The side the ship lists to (docs/loading-condition.md, "The heel side"): a positive heel
    // immerses -x, so with G to +x the criteria are taken on the mirrored ship, whose positive
    // heel is the vessel's heel to +x (its downflooding points and holds mirrored with it).
    if (listsToPlusX) {
      mirror = mirroredVessel(*ship.vessel);
      d.notes.push_back("G lies " + fmt(tcg, "%.4f") +
                        " m to +x: the criteria are taken for a heel to +x, the side the ship lists to (the ship "
                        "mirrored; angles are heels to +x)");
    } else if (tcg < 0.0 && std::fabs(tcg) > tcgZero) {
      d.notes.push_back("G lies " + fmt(-tcg, "%.4f") +
                        " m to -x: the criteria are taken for a heel to -x, the side the ship lists to");
    }
    const Vessel& v = listsToPlusX ? mirror : *ship.vessel;
    const double sideTcg = listsToPlusX ? -tcg : tcg;
    GzOptions o;
    o.maxHeel = 90.0 * kDeg;
    o.step = 1.0 * kDeg;
    o.tcg = sideTcg;
    const GzCurve gc = gzCurve(v, d.displacement, d.kgFluid, o);
    const double disp = d.displacement;
    const Vec2 gpt(sideTcg, d.kgFluid);
    const Vessel* vp = &v;
    curve.gz = [vp, disp, gpt](double p) { return gzAt(*vp, p, RollAxis::FreeFloating, disp, gpt); };
    curve.maxHeel = o.maxHeel;
    curve.deckEdgeImmersion = gc.freeFloating.deckEdgeImmersion.value_or(90.0 * kDeg);
    if (!gc.freeFloating.deckEdgeImmersion) d.notes.push_back("the deck edge does not immerse up to 90 deg");
    curve.floodingAngle = ship.floodingAngle ? ship.floodingAngle : gc.freeFloating.downflooding;
    if (!ship.floodingAngle && gc.freeFloating.downflooding)
      d.notes.push_back("flooding angle " + fdeg(*gc.freeFloating.downflooding) + " deg: the vessel's downflooding point \"" +
                        gc.freeFloating.downfloodingPoint + "\"");
    for (const auto& p : gc.points) d.curve.emplace_back(p.heel, p.gzFree);
  }
  d.deckEdgeImmersion = curve.deckEdgeImmersion;
  d.floodingAngle = curve.floodingAngle;
  if (!curve.floodingAngle)
    d.notes.push_back("no flooding angle (none given" + std::string(ship.tables ? "" : ", and the vessel has no downflooding point") +
                      "): the areas run to 40 deg and the weather criterion's phi2 to 50 deg as if no opening "
                      "immersed before; give ship.flooding_angle_deg if one does");
  d.isCode = isCodeCriteria(curve);

  // The weather criterion.
  {
    const rules::Catalogue cat =
        rules::Catalogue::load(catalogueRoot.empty() ? rules::Catalogue::defaultRoot() : fs::path(catalogueRoot));
    const rules::WeatherTables wt = rules::WeatherTables::fromCatalogue(cat);
    rules::RollAngleInputs in;
    in.breadth_m = ship.breadth;
    in.draught_m = d.draft;
    in.lengthWaterline_m = ship.length;
    in.blockCoefficient = ship.blockCoefficient;
    in.bilgeKeelArea_m2 = ship.bilgeKeelArea;
    in.kg_m = d.kgSolid;
    in.gm_m = d.gmFluid;
    in.sharpBilge = ship.sharpBilge;
    if (d.gmFluid > 0.0) {
      const rules::RollAngleResult ra = rules::rollAngle(wt, in);
      d.phi1 = ra.phi1_deg * kDeg;
      d.rollPeriod = ra.rollPeriod_s;
      d.weather = weatherCriterion(curve, ship.windageArea, ship.windageLever, d.displacement, g, d.phi1);
    } else {
      d.warnings.push_back("GM0 " + fmt(d.gmFluid) + " m is not positive: no roll period, no weather criterion");
    }
  }

  // The Grain Code: VHM per hold under the grain provisions.
  double hmSum = 0.0;  // sum VHM / SF, m^4 t/m^3 = t m
  bool grainAny = false, grainKnown = true;
  for (std::size_t i = 0; i < c.holds.size(); ++i) {
    const HoldLoading& h = c.holds[i];
    VolumetricHeelingMoment vh;
    const bool grain = underGrainProvisions(h.cargo, tiltingBoxAor(h.cargo));
    if (h.grainTableVhm) {
      vh.vhm = *h.grainTableVhm;
      d.notes.push_back(h.name + ": VHM " + fmt(vh.vhm) + " m4 from the ship's grain tables");
    } else if (h.compartment == Compartment::FilledUntrimmed) {
      if (grain) {
        grainKnown = false;
        d.notes.push_back(h.name + ": filled untrimmed: give grain_table_vhm_m4 (the Part B void geometry is not modelled)");
      }
    } else {
      const bool partly = h.compartment == Compartment::PartlyFilled;
      const double angle = (partly ? 25.0 : 15.0) * kDeg;
      // The cargo shifts to the side the criteria heel to (-x; +x on a ship that lists to +x).
      vh = surfaceShiftVhm(listsToPlusX ? mirroredPolygon(h.section) : h.section, h.length, d.fills[i].height, angle);
      const double factor = partly ? 1.12 : 1.06;
      vh.vhm *= factor;
      double xMin = 0.0, xMax = 0.0;
      for (const auto& q : h.section) {
        xMin = std::min(xMin, q.x());
        xMax = std::max(xMax, q.x());
      }
      // No shift beyond round-off (a full section moves its cargo by ~1e-15 of its breadth).
      if (grain && !partly && !(std::fabs(vh.shiftX) > 1e-9 * (xMax - xMin))) {
        // Full to the deck: the assumed shift is that of the voids under the deck and hatch
        // (Grain Code Part B), which are not modelled; a VHM of 0 would pass A 7 unearned.
        grainKnown = false;
        d.notes.push_back(h.name + ": filled trimmed to the deck: give grain_table_vhm_m4 (the voids under the deck "
                                   "and hatch, Grain Code Part B, are not modelled)");
      } else if (grain)
        d.notes.push_back(h.name + ": VHM " + fmt(vh.vhm) + " m4 from the hold section, surface shifted " +
                          fmt(angle * kRad, "%.0f") + " deg (Grain Code Part B), times " + fmt(factor, "%.2f") +
                          " for the vertical shift with the actual cargo KG (B 1.3, [S] in rules.md 3.3: to verify)");
    }
    d.vhm.push_back(vh);
    if (grain) {
      grainAny = true;
      hmSum += vh.vhm * h.cargo.bulkDensity / 1000.0;
    }
  }
  const double dispT = d.displacement / 1000.0;
  if (grainAny && grainKnown) {
    const rules::GrainHeelingArms arms = rules::grainHeelingArms(hmSum, 1.0, dispT);
    d.grain = grainHeel(curve, arms.lambda0_m, arms.lambda40_m);
  }

  // ---- facts: ship ----
  s.setNumber("ship.length_m", ship.length, "m", Provenance::Declared,
              decl("/ship/length_m (or the vessel's length_m)"));
  s.setNumber("ship.breadth_m", ship.breadth, "m", Provenance::Declared, decl("/ship/breadth_m"));
  s.setNumber("ship.draught_m", d.draft, "m", ship.tables ? Provenance::Declared : Provenance::Computed,
              ship.tables ? decl("/ship/tables/draft_m") : "hydrostatics: draft for the displacement");
  s.setNumber("ship.kg_m", d.kgSolid, "m", c.kgGiven || ship.tables ? Provenance::Declared : Provenance::Computed,
              c.kgGiven || ship.tables ? decl("kg_m") : "mass items");
  s.setNumber("ship.gm0_m", d.gmFluid, "m", Provenance::Computed, "KM - KG - FSM/Delta");
  s.setNumber("ship.deck_edge_immersion_deg", ship.tables ? declaredDeg(d.deckEdgeImmersion) : d.deckEdgeImmersion * kRad, "deg",
              ship.tables ? Provenance::Declared : Provenance::Computed,
              ship.tables ? decl("/ship/tables/deck_edge_immersion_deg") : "hydrostatics (free floating)");
  if (d.floodingAngle)
    s.setNumber("ship.flooding_angle_deg", ship.floodingAngle ? declaredDeg(*d.floodingAngle) : *d.floodingAngle * kRad, "deg",
                ship.floodingAngle ? Provenance::Declared : Provenance::Computed,
                ship.floodingAngle ? decl("/ship/flooding_angle_deg") : "vessel downflooding points");
  if (ship.isBulkCarrier) s.setBool("ship.is_bulk_carrier", *ship.isBulkCarrier, Provenance::Declared, decl("/ship/bulk_carrier"));
  if (ship.singleSideSkin) s.setBool("ship.single_side_skin", *ship.singleSideSkin, Provenance::Declared, decl("/ship/single_side_skin"));
  if (ship.meetsHoldFlooding)
    s.setBool("ship.meets_hold_flooding_requirements", *ship.meetsHoldFlooding, Provenance::Declared,
              decl("/ship/meets_hold_flooding_requirements"));
  if (ship.speciallyFittedGroupA)
    s.setBool("ship.specially_fitted_for_group_a", *ship.speciallyFittedGroupA, Provenance::Declared,
              decl("/ship/specially_fitted_for_group_a"));
  if (ship.ageYears) s.setNumber("ship.age_years", *ship.ageYears, "year", Provenance::Declared, decl("/ship/age_years"));
  if (ship.deadweightFraction)
    s.setNumber("condition.deadweight_fraction", *ship.deadweightFraction, "1", Provenance::Declared,
                decl("/ship/deadweight_fraction"));
  s.setNumber("gz.area_0_30_m_rad", d.isCode.area0to30, "m.rad", Provenance::Computed, "GZ curve");
  s.setNumber("gz.area_0_40_m_rad", d.isCode.area0to40, "m.rad", Provenance::Computed,
              "GZ curve, 0 to " + fdeg(d.isCode.upper40) + " deg");
  s.setNumber("gz.area_30_40_m_rad", d.isCode.area30to40, "m.rad", Provenance::Computed,
              "GZ curve, 30 to " + fdeg(d.isCode.upper40) + " deg");
  s.setNumber("gz.max_gz_from_30_m", d.isCode.maxGzFrom30, "m", Provenance::Computed, "GZ curve");
  s.setNumber("gz.angle_of_max_gz_deg", d.isCode.maxGzAngle * kRad, "deg", Provenance::Computed, "GZ curve");
  if (d.rollPeriod > 0.0) {
    s.setNumber("weather.phi1_deg", d.phi1 * kRad, "deg", Provenance::Computed, "IS Code 2.3.4, rules::rollAngle()");
    s.setNumber("weather.roll_period_s", d.rollPeriod, "s", Provenance::Computed, "IS Code 2.3.4, T = 2 C B / sqrt(GM)");
    s.setNumber("roll.expected_amplitude_deg", d.phi1 * kRad, "deg", Provenance::Computed,
                "weather criterion phi1 (no coupled roll run)");
  }
  if (d.weather.found) {
    s.setNumber("weather.phi0_deg", d.weather.phi0 * kRad, "deg", Provenance::Computed, "lw1 against GZ");
    s.setNumber("weather.area_a_m_rad", d.weather.areaA, "m.rad", Provenance::Computed, "weather criterion");
    s.setNumber("weather.area_b_m_rad", d.weather.areaB, "m.rad", Provenance::Computed, "weather criterion");
  } else if (d.rollPeriod > 0.0) {
    d.warnings.push_back("the wind lever lw1 or lw2 never meets the GZ curve up to " + fdeg(curve.maxHeel) +
                         " deg: no weather-criterion areas");
  }
  if (grainAny && grainKnown) {
    s.setNumber("grain.lambda0_m", d.grain.lambda0, "m", Provenance::Computed, "sum VHM / (SF Delta)");
    s.setNumber("grain.lambda40_m", d.grain.lambda40, "m", Provenance::Computed, "0.8 lambda0");
    if (d.grain.found) {
      s.setNumber("grain.heel_deg", d.grain.heel * kRad, "deg", Provenance::Computed, "grain heeling arm against GZ");
      s.setNumber("grain.residual_area_m_rad", d.grain.residualArea, "m.rad", Provenance::Computed,
                  "to " + fdeg(d.grain.areaTo) + " deg");
    } else {
      d.warnings.push_back("the grain heeling arm stays above the GZ curve: the ship would capsize in the assumed shift");
      s.setNumber("grain.heel_deg", curve.maxHeel * kRad, "deg", Provenance::Computed,
                  "no equilibrium up to the curve's end (capsize in the assumed shift)");
      s.setNumber("grain.residual_area_m_rad", 0.0, "m.rad", Provenance::Computed, "no equilibrium");
    }
  }

  // ---- facts: holds ----
  for (std::size_t i = 0; i < c.holds.size(); ++i) {
    const HoldLoading& h = c.holds[i];
    const CargoSpec& cg = h.cargo;
    const std::string hp = "/holds/" + std::to_string(i);
    auto& hf = s.hold(h.name).facts;
    auto num = [&](const char* name, double v, const char* unit, Provenance p, std::string source) {
      hf[name] = rules::FactValue{v, unit, p, std::move(source)};
    };
    auto flag = [&](const char* name, bool v, Provenance p, std::string source) {
      hf[name] = rules::FactValue{v, "", p, std::move(source)};
    };
    flag("cargo.group_a", cg.groupA, Provenance::Declared, decl(hp + "/cargo/group"));
    flag("cargo.group_b", cg.groupB, Provenance::Declared, decl(hp + "/cargo/group"));
    flag("cargo.is_grain", cg.isGrain, Provenance::Declared, decl(hp + "/cargo/grain"));
    flag("cargo.cohesive", cg.cohesive, Provenance::Declared, decl(hp + "/cargo/cohesive"));
    num("cargo.bulk_density_t_per_m3", cg.bulkDensity / 1000.0, "t/m3", Provenance::Declared,
        decl(hp + (cg.densityFromStowageFactor ? "/cargo/stowage_factor_m3_per_t" : "/cargo/bulk_density_t_per_m3")));
    num("cargo.stowage_factor_m3_per_t", 1000.0 / cg.bulkDensity, "m3/t", Provenance::Declared,
        decl(hp + (cg.densityFromStowageFactor ? "/cargo/stowage_factor_m3_per_t" : "/cargo/bulk_density_t_per_m3")));
    const auto aor = tiltingBoxAor(cg);
    if (aor) {
      num("cargo.angle_of_repose_deg", cg.aorMethod == AorMethod::Simulated ? *aor * kRad : declaredDeg(*aor),
          "deg",
          cg.aorMethod == AorMethod::Simulated ? Provenance::Simulated : Provenance::Declared,
          cg.aorMethod == AorMethod::Shipboard ? "shipboard value + 3 deg (IMSBC App. 2 2.2, to verify)"
                                               : decl(hp + "/cargo/angle_of_repose_deg"));
      hf["cargo.aor_method"] = rules::FactValue{std::string(toString(*cg.aorMethod)), "", Provenance::Declared,
                                                decl(hp + "/cargo/aor_method")};
      if (cg.aorMethod == AorMethod::Shipboard)
        num("cargo.aor_shipboard_deg", declaredDeg(*cg.angleOfRepose), "deg", Provenance::Declared,
            decl(hp + "/cargo/angle_of_repose_deg"));
    }
    if (cg.moistureContentPct) num("cargo.moisture_content_pct", *cg.moistureContentPct, "pct", Provenance::Declared, decl(hp + "/cargo/moisture_content_pct"));
    if (cg.tmlPct) num("cargo.tml_pct", *cg.tmlPct, "pct", Provenance::Declared, decl(hp + "/cargo/tml_pct"));
    if (!cg.loadingDate.empty()) {
      if (!cg.tmlTestDate.empty())
        num("cargo.tml_test_age_months", rules::monthsBetween(cg.tmlTestDate, cg.loadingDate), "month",
            Provenance::Computed, cg.tmlTestDate + " to " + cg.loadingDate);
      if (!cg.mcTestDate.empty())
        num("cargo.mc_test_age_days", rules::daysBetween(cg.mcTestDate, cg.loadingDate), "day", Provenance::Computed,
            cg.mcTestDate + " to " + cg.loadingDate);
    }
    if (cg.rainSinceMcTest) flag("cargo.rain_since_mc_test", *cg.rainSinceMcTest, Provenance::Declared, decl(hp + "/cargo/rain_since_mc_test"));
    if (h.approvedTrimmingEquipment)
      flag("hold.approved_trimming_equipment", *h.approvedTrimmingEquipment, Provenance::Declared,
           decl(hp + "/approved_trimming_equipment"));
    if (h.maxCargoMass)
      num("hold.cargo_mass_fraction_of_max", d.fills[i].mass / *h.maxCargoMass, "1", Provenance::Computed,
          "cargo mass / " + decl(hp + "/max_cargo_mass_t"));
    if (h.surfaceUnevenness) {
      num("hold.surface_unevenness_m", *h.surfaceUnevenness, "m", Provenance::Declared, decl(hp + "/surface_unevenness_m"));
    } else if (!h.trimmed && !cg.cohesive && aor) {
      // An untrimmed heap at its angle of repose over half the surface breadth.
      const double dh = 0.5 * d.fills[i].surfaceBreadth * std::tan(*aor);
      num("hold.surface_unevenness_m", dh, "m", Provenance::Computed,
          "untrimmed heap: half the surface breadth x tan(angle of repose)");
      d.notes.push_back(h.name + ": delta h " + fmt(dh) + " m estimated for an untrimmed heap (no surface_unevenness_m)");
    }
    if (cg.demHeapFormationAngle)
      num("tilt.heap_formation_angle_deg", *cg.demHeapFormationAngle * kRad, "deg", Provenance::Simulated,
          cg.demSource.empty() ? decl(hp + "/cargo/dem") : cg.demSource);
    if (cg.demAngleOfRepose)
      num("tilt.angle_of_repose_deg", *cg.demAngleOfRepose * kRad, "deg", Provenance::Simulated,
          cg.demSource.empty() ? decl(hp + "/cargo/dem") : cg.demSource);
  }
  return res;
}

// ---- the GZ plot ----------------------------------------------------------------------------

std::string gzCriteriaSvg(const AssessmentDetails& d, const std::vector<std::pair<double, double>>& curve) {
  rules::svg::LinePlot p;
  p.title = "GZ curve with the IS Code and Grain Code criteria";
  p.xLabel = "heel (deg)";
  p.yLabel = "GZ, heeling arm (m)";
  rules::svg::Series gz{"GZ (free floating, fluid KG)", {}, {}, "#1f77b4", false};
  for (const auto& [h, v] : curve) {
    gz.x.push_back(h * kRad);
    gz.y.push_back(v);
  }
  p.series.push_back(gz);
  const double xmax = curve.empty() ? 90.0 : curve.back().first * kRad;
  if (d.weather.found) {
    p.series.push_back({"lw1 (steady wind)", {0.0, xmax}, {d.weather.lw1, d.weather.lw1}, "#ff7f0e", true});
    p.series.push_back({"lw2 = 1.5 lw1 (gust)", {d.weather.rollBack * kRad, xmax}, {d.weather.lw2, d.weather.lw2}, "#d62728", true});
  }
  if (d.grain.lambda0 > 0.0)
    p.series.push_back({"grain heeling arm (lambda0 to lambda40)", {0.0, 40.0, xmax},
                        {d.grain.lambda0, d.grain.lambda40, d.grain.lambda0 + (d.grain.lambda40 - d.grain.lambda0) * xmax / 40.0},
                        "#2ca02c", true});
  p.markers.push_back({30.0, "30 deg", "#777777"});
  p.markers.push_back({d.isCode.upper40 * kRad, "40 deg or flooding", "#777777"});
  p.markers.push_back({d.deckEdgeImmersion * kRad, "deck edge", "#8c564b"});
  if (d.floodingAngle) p.markers.push_back({*d.floodingAngle * kRad, "flooding", "#e377c2"});
  if (d.weather.found) {
    p.markers.push_back({d.weather.phi0 * kRad, "phi0", "#ff7f0e"});
    p.markers.push_back({d.weather.rollBack * kRad, "phi0 - phi1", "#d62728"});
    p.markers.push_back({d.weather.phi2 * kRad, "phi2", "#d62728"});
  }
  if (d.grain.found) p.markers.push_back({d.grain.heel * kRad, "grain heel", "#2ca02c"});
  return p.render();
}

// ---- the service ------------------------------------------------------------------------------

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void addSections(rules::Report& r, const LoadingCondition& c, const AssessmentResult& a,
                 const std::vector<std::pair<double, double>>& curve) {
  const AssessmentDetails& d = a.details;
  {
    rules::ReportSection sec;
    sec.title = "Loading condition";
    if (!c.description.empty()) sec.paragraphs.push_back(c.description);
    if (!c.voyage.description.empty()) sec.paragraphs.push_back("Voyage: " + c.voyage.description);
    if (const auto w = c.voyage.regularWave())
      sec.paragraphs.push_back("Design sea: regular wave amplitude " + fmt(w->first) + " m, frequency " + fmt(w->second) +
                               " rad/s (period " + fmt(2.0 * core::kPi / w->second) + " s)" +
                               (c.voyage.beamSeas ? ", beam seas." : "."));
    rules::ReportTable t{"Mass items", {"item", "mass (t)", "KG (m)", "TCG (m)"}, {}};
    if (c.ship.vessel && !c.displacementGiven && c.includeHullMass)
      t.rows.push_back({"hull (lightship, vessel file)", fmt(c.ship.vessel->hullMass / 1000.0, "%.1f"),
                        fmt(c.ship.vessel->hullCentreOfGravity.y(), "%.3f"), fmt(c.ship.vessel->hullCentreOfGravity.x(), "%.3f")});
    for (std::size_t i = 0; i < c.holds.size(); ++i)
      t.rows.push_back({"cargo, " + c.holds[i].name, fmt(d.fills[i].mass / 1000.0, "%.1f"), fmt(d.fills[i].centroid.y(), "%.3f"),
                        fmt(d.fills[i].centroid.x(), "%.3f")});
    for (const auto& m : c.masses) t.rows.push_back({m.name, fmt(m.mass / 1000.0, "%.1f"), fmt(m.kg, "%.3f"), fmt(m.tcg, "%.3f")});
    if (!c.ship.tables) sec.tables.push_back(t);
    for (const auto& n : d.notes) sec.paragraphs.push_back("Note: " + n);
    for (const auto& w : d.warnings) sec.paragraphs.push_back("Warning: " + w);
    r.sections.push_back(sec);
  }
  {
    rules::ReportSection sec;
    sec.title = "Cargo per hold";
    rules::ReportTable t{"Cargo",
                         {"hold", "BCSN", "group", "cohesive", "mass (t)", "volume (m3)", "level (m)", "filled (%)",
                          "SF (m3/t)", "AoR, tilting box (deg)", "method", "MC / TML (%)", "TML age (months)",
                          "MC age (days)", "trimming category", "delta h limit (m)", "compartment", "VHM (m4)"},
                         {}};
    for (std::size_t i = 0; i < c.holds.size(); ++i) {
      const auto& h = c.holds[i];
      const auto& cg = h.cargo;
      const auto aor = tiltingBoxAor(cg);
      std::string cat = "cohesive (IMSBC 5.1)", limit = "-";
      if (!cg.cohesive) {
        if (!aor) cat = "non-cohesive, angle of repose missing";
        else if (*aor <= 30.0 * kDeg + 1e-12) cat = "AoR <= 30 deg: grain provisions";
        else if (*aor <= 35.0 * kDeg + 1e-12) { cat = "30 < AoR <= 35 deg"; limit = fmt(std::min(c.ship.breadth / 10.0, 1.5)); }
        else { cat = "AoR > 35 deg"; limit = fmt(std::min(c.ship.breadth / 10.0, 2.0)); }
      }
      const auto& hf = a.facts.holds[i].facts;
      auto factNum = [&](const char* n) {
        const auto it = hf.find(n);
        return it == hf.end() ? std::string("-") : fmt(std::get<double>(it->second.value), "%.2f");
      };
      t.rows.push_back({h.name, cg.bcsn, cg.group, cg.cohesive ? "yes" : "no", fmt(d.fills[i].mass / 1000.0, "%.1f"),
                        fmt(d.fills[i].volume, "%.1f"), fmt(d.fills[i].height, "%.3f"),
                        fmt(100.0 * d.fills[i].volume / d.fills[i].holdVolume, "%.1f"), fmt(1000.0 / cg.bulkDensity, "%.3f"),
                        aor ? fmt(*aor * kRad, "%.1f") : "-", cg.aorMethod ? toString(*cg.aorMethod) : "-",
                        (cg.moistureContentPct ? fmt(*cg.moistureContentPct) : "-") + " / " + (cg.tmlPct ? fmt(*cg.tmlPct) : "-"),
                        factNum("cargo.tml_test_age_months"), factNum("cargo.mc_test_age_days"), cat, limit,
                        toString(h.compartment), fmt(d.vhm[i].vhm, "%.1f")});
    }
    sec.tables.push_back(t);
    for (const auto& h : c.holds)
      if (!h.cargo.materialNote.empty()) sec.paragraphs.push_back(h.name + " DEM material: " + h.cargo.materialNote);
    r.sections.push_back(sec);
  }
  {
    rules::ReportSection sec;
    sec.title = "Stability summary";
    rules::ReportTable t{"Condition", {"quantity", "value", "unit"}, {}};
    t.rows.push_back({"displacement", fmt(d.displacement / 1000.0, "%.1f"), "t"});
    t.rows.push_back({"mean draught", fmt(d.draft, "%.3f"), "m"});
    if (c.ship.tables && c.ship.tables->draftFore) t.rows.push_back({"draught fore", fmt(*c.ship.tables->draftFore, "%.3f"), "m"});
    if (c.ship.tables && c.ship.tables->draftAft) t.rows.push_back({"draught aft", fmt(*c.ship.tables->draftAft, "%.3f"), "m"});
    t.rows.push_back({"KG (solid)", fmt(d.kgSolid, "%.3f"), "m"});
    t.rows.push_back({"free-surface moment", fmt(d.freeSurfaceMoment / 1000.0, "%.1f"), "t m"});
    t.rows.push_back({"free-surface correction FSM / Delta", fmt(d.freeSurfaceMoment / d.displacement, "%.3f"), "m"});
    t.rows.push_back({"KG (fluid)", fmt(d.kgFluid, "%.3f"), "m"});
    t.rows.push_back({"GM (solid)", fmt(d.gmSolid, "%.3f"), "m"});
    t.rows.push_back({"GM0 (fluid)", fmt(d.gmFluid, "%.3f"), "m"});
    t.rows.push_back({"deck-edge immersion", fdeg(d.deckEdgeImmersion), "deg"});
    t.rows.push_back({"flooding angle", d.floodingAngle ? fdeg(*d.floodingAngle) : "none", "deg"});
    sec.tables.push_back(t);
    r.sections.push_back(sec);
  }
  {
    rules::ReportSection sec;
    sec.title = "GZ curve";
    sec.paragraphs.push_back("Free floating (constant displacement) at the fluid KG; the areas are m rad.");
    rules::ReportTable t{"GZ", {"heel (deg)", "GZ (m)"}, {}};
    std::vector<double> at{0, 5, 10, 12, 15, 20, 25, 30, 40, 50, 60, 70, 80, 90};
    if (d.floodingAngle) at.push_back(*d.floodingAngle * kRad);
    std::sort(at.begin(), at.end());
    for (double h : at) {
      if (curve.empty() || h * kDeg > curve.back().first + 1e-9) continue;
      t.rows.push_back({fmt(h, "%.2f"), fmt(tableAt(curve, h * kDeg), "%.4f")});
    }
    sec.tables.push_back(t);
    rules::ReportTable k{"IS Code 2008 Part A 2.2 and 2.3 quantities", {"quantity", "value", "unit"}, {}};
    k.rows.push_back({"area 0-30 deg", fmt(d.isCode.area0to30), "m rad"});
    k.rows.push_back({"area 0-" + fdeg(d.isCode.upper40) + " deg", fmt(d.isCode.area0to40), "m rad"});
    k.rows.push_back({"area 30-" + fdeg(d.isCode.upper40) + " deg", fmt(d.isCode.area30to40), "m rad"});
    k.rows.push_back({"largest GZ at 30 deg or more", fmt(d.isCode.maxGzFrom30), "m"});
    k.rows.push_back({"angle of maximum GZ", fdeg(d.isCode.maxGzAngle), "deg"});
    if (d.rollPeriod > 0.0) {
      k.rows.push_back({"roll period T (2.3.4)", fmt(d.rollPeriod), "s"});
      k.rows.push_back({"phi1 (2.3.4, tables to verify)", fdeg(d.phi1), "deg"});
    }
    if (d.weather.found) {
      k.rows.push_back({"lw1 = P A Z / (1000 g Delta), P = 504 Pa", fmt(d.weather.lw1), "m"});
      k.rows.push_back({"lw2 = 1.5 lw1", fmt(d.weather.lw2), "m"});
      k.rows.push_back({"phi0", fdeg(d.weather.phi0), "deg"});
      k.rows.push_back({"phi0 - phi1", fdeg(d.weather.rollBack), "deg"});
      k.rows.push_back({"phi2 = min(50 deg, flooding, phi_c)", fdeg(d.weather.phi2), "deg"});
      k.rows.push_back({"area a", fmt(d.weather.areaA), "m rad"});
      k.rows.push_back({"area b", fmt(d.weather.areaB), "m rad"});
    }
    if (d.grain.lambda0 > 0.0) {
      k.rows.push_back({"grain lambda0", fmt(d.grain.lambda0), "m"});
      k.rows.push_back({"grain lambda40", fmt(d.grain.lambda40), "m"});
      if (d.grain.found) {
        k.rows.push_back({"grain heel", fdeg(d.grain.heel), "deg"});
        k.rows.push_back({"grain residual area to " + fdeg(d.grain.areaTo) + " deg", fmt(d.grain.residualArea), "m rad"});
      }
    }
    sec.tables.push_back(k);
    sec.figures.push_back({"GZ curve", "GZ at the fluid KG with the wind levers lw1, lw2, the grain heeling arm and the angles "
                                       "the criteria use.",
                           gzCriteriaSvg(d, curve)});
    r.sections.push_back(sec);
  }
}

/// N/A findings of the tool's own criteria whose simulation fact is missing become MANUAL:
/// the criterion was not checked, which the report must say.
void markNotSimulated(std::vector<rules::Finding>& fs, const rules::FactSheet& sheet, bool rollRan) {
  static const std::vector<std::pair<std::string, std::string>> needs{
      {"bulkshift.m1_residual", "capsize.m1_margin"},
      {"bulkshift.m2_energy", "capsize.m2_energy_margin_min"},
      {"bulkshift.m3_amplitude", "capsize.m3_amplitude_ratio_min"},
      {"bulkshift.shift_heel", "roll.shift_heel_deg"},
      {"bulkshift.roll_vs_heap_formation", "tilt.heap_formation_angle_deg"},
      {"bulkshift.roll_vs_repose", "tilt.angle_of_repose_deg"}};
  for (auto& f : fs) {
    if (f.verdict != rules::Verdict::NotApplicable) continue;
    for (const auto& [id, fact] : needs) {
      if (f.ruleId != id) continue;
      bool present = sheet.ship.count(fact) > 0;
      for (const auto& h : sheet.holds)
        if (h.name == f.subject && h.facts.count(fact)) present = true;
      if (present) continue;
      f.verdict = rules::Verdict::Manual;
      f.missing = {fact};
      f.message = "not simulated: " + fact + " comes from " +
                  (fact.rfind("tilt.", 0) == 0 ? std::string("a virtual tilting test (--simulate tilt, or /holds/i/cargo/dem)")
                   : rollRan && fact == "capsize.m3_amplitude_ratio_min"
                       ? std::string("the critical-amplitude search, which the roll case does not enable "
                                     "(/margins/critical_amplitude/enabled)")
                   : rollRan ? std::string("a coupled roll run, which did not give it (see the warnings)")
                             : std::string("a coupled roll run (--simulate roll)")) +
                  "; this criterion was not checked";
    }
  }
}

}  // namespace

void setRollFacts(const RollResult& rol, const std::string& srcR, rules::FactSheet& s, std::vector<std::string>& warnings) {
  // A number that is not finite is no fact: it is left out (its rules are then MANUAL) and said.
  auto finite = [&](double x, const char* what) {
    if (std::isfinite(x)) return true;
    warnings.push_back(std::string("the coupled roll gave no finite ") + what + ": its rules are left to a manual check");
    return false;
  };
  const double amp = rol.response.valid ? rol.response.meanAmplitude : rol.series.maxAbsRoll;
  if (finite(amp, "roll amplitude"))
    s.setNumber("roll.expected_amplitude_deg", amp * kRad, "deg", Provenance::Simulated,
                srcR + (rol.response.valid ? " (mean amplitude)" : " (largest roll; window too short)"));
  // With no equilibrium below the limiting angle the shift capsizes the ship: the heel is
  // the limit and M1 is -1 (residualStability), a FAIL, not a fact left unknown.
  const std::string srcM1 =
      srcR + (rol.residual.found ? "" : " (no equilibrium below the limiting angle: capsize in the simulated shift)");
  if (!rol.residual.found)
    warnings.push_back("the simulated cargo shift leaves no equilibrium below the limiting angle (" +
                       fdeg(std::fabs(rol.residual.heel)) + " deg): the ship would capsize in it");
  if (finite(rol.residual.heel, "heel after the cargo shift"))
    s.setNumber("roll.shift_heel_deg", std::fabs(rol.residual.heel) * kRad, "deg", Provenance::Simulated, srcM1);
  if (finite(rol.residual.margin, "residual-stability margin M1"))
    s.setNumber("capsize.m1_margin", rol.residual.margin, "1", Provenance::Simulated, srcM1);
  if (std::isfinite(rol.series.minEnergyMargin))
    s.setNumber("capsize.m2_energy_margin_min", rol.series.minEnergyMargin, "1", Provenance::Simulated, srcR);
  if (rol.critical && rol.request.wave.amplitude > 0.0) {
    const double ratio = (rol.critical->found ? rol.critical->amplitude : rol.request.critical.aMax) / rol.request.wave.amplitude;
    if (finite(ratio, "critical-amplitude ratio M3"))
      s.setNumber("capsize.m3_amplitude_ratio_min", ratio, "1", Provenance::Simulated,
                  srcR + (rol.critical->found ? "" : " (no capsize up to the scan's top: a lower bound)"));
  }
}

AssessmentResult runAssessment(const AssessmentRequest& req, ProgressSink& progress, const CancelToken& cancel) {
  for (const auto f : req.formats)
    if (f == ReportFormat::Pdf) {
      core::Diagnostics d;
      d.error("--format pdf", "PDF is not available in this build: it is rendered through Qt (the desktop "
                              "application, not built here); use html or json");
      throw core::InputError(d);
    }
  const LoadingCondition& c = req.condition;
  progress.progress(0.0, "facts");
  AssessmentResult res = computeFacts(c, req.catalogueRoot);
  AssessmentDetails& d = res.details;
  rules::FactSheet& s = res.facts;
  if (cancel.cancelled()) throw Cancelled{};
  const fs::path out(req.outDir);
  prepareOutputDir(out, progress);

  rules::Report& r = res.report;
  std::vector<rules::ReportSection> simSections;
  rules::ReportSection sim;
  sim.title = "Simulations";
  const bool doTilt = req.simulate == SimulateMode::Tilt || req.simulate == SimulateMode::All;
  const bool doRoll = req.simulate == SimulateMode::Roll || req.simulate == SimulateMode::All;
  if (!doTilt && !doRoll)
    sim.paragraphs.push_back("No simulation was run (--simulate none): the tilting-test angles are the declared ones "
                             "(if any), the expected roll amplitude is the weather criterion's phi1, and the capsize "
                             "margins M1-M3 are not checked.");
  if (doTilt) {
    bool any = false;
    for (std::size_t i = 0; i < c.holds.size(); ++i) {
      const HoldLoading& h = c.holds[i];
      if (h.cargo.tiltCase.empty()) continue;
      any = true;
      TiltRequest tr = loadTiltCase(h.cargo.tiltCase);
      if (c.simulate.tiltSeeds > 0 && !tr.seeds.empty()) {
        const std::uint64_t first = tr.seeds.front();
        tr.seeds.clear();
        for (int k = 0; k < c.simulate.tiltSeeds; ++k) tr.seeds.push_back(first + std::uint64_t(k));
      }
      if (!req.outDir.empty()) tr.outDir = (out / ("tilt-" + std::to_string(i))).string();
      progress.progress(0.05, "tilt " + h.name);
      const TiltResult t = runTilt(tr, progress, cancel);
      r.header.seeds.insert(r.header.seeds.end(), tr.seeds.begin(), tr.seeds.end());
      auto& hf = s.hold(h.name).facts;
      const std::string srcT = "virtual tilting test " + h.cargo.tiltCase;
      // A fact needs every seed: a seed that never reached the angle has it above the end of
      // its tilt, and the mean of the others would understate the material's (AngleStats::everySeed).
      if (t.heapFormation.everySeed())
        hf["tilt.heap_formation_angle_deg"] = {t.heapFormation.mean * kRad, "deg", Provenance::Simulated, srcT};
      else if (t.heapFormation.count > 0)
        d.warnings.push_back("tilt " + h.name + ": heap formation found in " + std::to_string(t.heapFormation.count) +
                             " of " + std::to_string(t.seeds.size()) + " seeds; tilt.heap_formation_angle_deg is not set");
      if (t.repose.everySeed())
        hf["tilt.angle_of_repose_deg"] = {t.repose.mean * kRad, "deg", Provenance::Simulated, srcT};
      else if (!t.repose.perSeed.empty())
        d.warnings.push_back("tilt " + h.name + ": " +
                             reposeNotGivenText(t.repose.perSeed.size() - static_cast<std::size_t>(t.repose.count),
                                                t.repose.perSeed.size(), t.protocol.maxAngle) +
                             "; tilt.angle_of_repose_deg is not set");
      sim.paragraphs.push_back(h.name + ": virtual tilting test (" + std::to_string(t.seeds.size()) +
                               " seeds): heap formation " + (t.heapFormation.everySeed() ? fdeg(t.heapFormation.mean) : "-") +
                               " deg, angle of repose " + (t.repose.everySeed() ? fdeg(t.repose.mean) : "-") + " deg.");
      if (!req.outDir.empty() && fs::exists(fs::path(tr.outDir) / "com.svg"))
        sim.figures.push_back({h.name + ": tilting test", "the cargo's centre of mass during the tilt",
                               readFile((fs::path(tr.outDir) / "com.svg").string())});
      for (const auto& w : t.warnings) d.warnings.push_back("tilt " + h.name + ": " + w);
    }
    if (!any) {
      d.warnings.push_back("--simulate tilt: no hold names a tilt case (/holds/i/cargo/dem/tilt_case); the tilt facts are the declared ones");
      sim.paragraphs.push_back("Tilt requested, but no hold names a tilt case.");
    }
  }
  bool rollRan = false;
  if (doRoll) {
    if (c.simulate.rollCase.empty()) {
      d.warnings.push_back("--simulate roll: the condition names no roll case (/simulations/roll_case); M1-M3 not checked");
      sim.paragraphs.push_back("Roll requested, but the condition names no roll case.");
    } else {
      std::vector<std::string> sets;
      const auto w = c.voyage.regularWave();
      char b[96];
      if (w) {
        std::snprintf(b, sizeof b, "+/wave/amplitude_m=%.17g", w->first);
        sets.push_back(b);
        std::snprintf(b, sizeof b, "+/wave/omega_rad_per_s=%.17g", w->second);
        sets.push_back(b);
      }
      if (req.threads > 0) sets.push_back("+/solver/threads=" + std::to_string(req.threads));
      RollRequest rr = loadRollCase(c.simulate.rollCase, sets);
      if (rr.run.prescribed.active()) {  // the margins need the hull's own roll
        core::Diagnostics dg;
        dg.error(detail::locate(c.source, "/simulations/roll_case"),
                 "expected a coupled roll case, got " + c.simulate.rollCase +
                     ", which prescribes the roll (roll.prescribed): the condition's roll, shift heel and capsize margins "
                     "need the hull's response");
        throw core::InputError(dg);
      }
      if (!req.outDir.empty()) rr.outDir = (out / "roll").string();
      progress.progress(0.5, "roll");
      const RollResult rol = runRoll(rr, progress, cancel);
      rollRan = true;
      const std::string srcR = "coupled roll " + c.simulate.rollCase;
      setRollFacts(rol, srcR, s, d.warnings);
      sim.paragraphs.push_back("Coupled roll (" + std::string(rr.cargo == CargoMode::Granular ? "granular" : "frozen") +
                               " cargo): wave A = " + fmt(rr.wave.amplitude) + " m, omega = " + fmt(rr.wave.omega) +
                               " rad/s; largest roll " + fdeg(rol.series.maxAbsRoll) + " deg, mean amplitude " +
                               fdeg(rol.response.meanAmplitude) + " deg; " +
                               (rol.series.capsized ? "CAPSIZED at " + fmt(rol.series.capsizeTime) + " s" : "no capsize") +
                               "; M1 " + fmt(rol.residual.margin) + ", M2 " + fmt(rol.series.minEnergyMargin) + ".");
      if (!req.outDir.empty() && fs::exists(out / "roll" / "roll_history.svg"))
        sim.figures.push_back({"Roll history", "roll angle against time", readFile((out / "roll" / "roll_history.svg").string())});
      for (const auto& wn : rol.warnings) d.warnings.push_back("roll: " + wn);
    }
  }
  if (cancel.cancelled()) throw Cancelled{};
  progress.progress(0.9, "rules");

  const rules::Catalogue cat =
      rules::Catalogue::load(req.catalogueRoot.empty() ? rules::Catalogue::defaultRoot() : fs::path(req.catalogueRoot));
  std::vector<rules::Finding> findings = rules::evaluate(cat, s);
  markNotSimulated(findings, s, rollRan);

  r.header.ship = c.ship.name.empty() ? "(unnamed ship)" : c.ship.name;
  r.header.condition = c.name;
  r.header.date = !req.date.empty() ? req.date : (!c.date.empty() ? c.date : "not stated");
  r.header.toolVersion = req.toolVersion;
  r.header.inputFile = c.source.empty() ? "(in memory)" : c.source;
  r.header.inputHash = rules::hex64(rules::fnv1a64(c.source.empty() ? c.document.dump() : readFile(c.source)));
  const auto& curve = d.curve;
  addSections(r, c, res, curve);
  r.sections.push_back(sim);
  rules::summarise(r, cat, findings);
  // Voyage-specific advice the rules do not carry.
  if (const auto w = c.voyage.regularWave(); w && d.rollPeriod > 0.0 && c.voyage.beamSeas) {
    const double tw = 2.0 * core::kPi / w->second;
    if (std::fabs(tw - d.rollPeriod) <= 0.3 * d.rollPeriod)
      r.recommendations.push_back("Avoid beam seas near the roll resonance: the design wave period " + fmt(tw) +
                                  " s is within 30 % of the roll period " + fmt(d.rollPeriod) +
                                  " s (IS Code 2.3.4); alter course or speed to change the encounter period.");
  }
  if (c.ship.vessel && c.ship.vessel->length < 24.0)
    r.recommendations.push_back("Model scale (L = " + fmt(c.ship.vessel->length) +
                                " m): the IS Code applies from 24 m and the Grain Code and IMSBC limits are full-scale "
                                "figures; read those findings as illustrations, not as compliance.");

  if (!req.outDir.empty()) {
    for (const auto f : req.formats) {
      if (f == ReportFormat::Json) {
        rules::writeFileAtomic(out / "report.json", rules::renderJson(r));
        res.written.push_back((out / "report.json").string());
      } else if (f == ReportFormat::Html) {
        rules::writeFileAtomic(out / "report.html", rules::renderHtml(r));
        res.written.push_back((out / "report.html").string());
      }
    }
    rules::writeFileAtomic(out / "gz.svg", gzCriteriaSvg(d, curve));
    res.written.push_back((out / "gz.svg").string());
    // An earlier run's report in a format not asked for this time would sit beside this one
    // and disagree with it: it is removed, and the result says so.
    const std::pair<ReportFormat, const char*> reports[] = {
        {ReportFormat::Html, "report.html"}, {ReportFormat::Json, "report.json"}, {ReportFormat::Pdf, "report.pdf"}};
    for (const auto& [f, name] : reports) {
      std::error_code ec;
      const bool asked = std::find(req.formats.begin(), req.formats.end(), f) != req.formats.end() ||
                         (f == ReportFormat::Pdf && req.callerWritesPdf);
      if (asked || !fs::exists(out / name, ec)) continue;
      if (fs::remove(out / name, ec)) res.removed.push_back((out / name).string());
      else d.warnings.push_back("an earlier run's " + (out / name).string() + " could not be removed (" + ec.message() +
                                "): it is not this run's report");
    }
  }
  progress.progress(1.0, "done");
  return res;
}

}  // namespace bulkshift::assess
