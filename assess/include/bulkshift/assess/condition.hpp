#pragma once
/// \file condition.hpp
/// The loading condition (schema "bulkshift.condition/1", docs/loading-condition.md): the
/// ship (a vessel file or inline vessel, or hydrostatic tables), the mass items, the tank
/// free-surface moments, the holds with their fill and cargo, the voyage and the
/// simulations to run; and the geometry and stability computations the assessment's facts
/// come from (hold fill, Grain Code volumetric heeling moment, IS Code criteria, weather
/// criterion, grain heel).
///
/// SI inside (kg, m, rad, s); the JSON carries tonnes, degrees and dates at the edge, each
/// field's unit in its name. Every problem of a document is reported at once as
/// "file: /json/pointer: expected ..., got ..." in one core::InputError.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bulkshift/assess/hull.hpp"
#include "bulkshift/core/vec.hpp"

namespace bulkshift::assess {

enum class FillKind { Mass, Volume, Height };
/// Grain Code A 2 compartment categories (Part B shift angles: 15 deg filled trimmed, 25 deg
/// partly filled; filled untrimmed needs the ship's grain tables).
enum class Compartment { PartlyFilled, FilledTrimmed, FilledUntrimmed };
enum class AorMethod { TiltingBox, Shipboard, Simulated };
const char* toString(Compartment c);
const char* toString(AorMethod m);

/// The cargo in one hold, as the shipper declares it (IMSBC 4.2) plus DEM results.
struct CargoSpec {
  std::string bcsn;                       ///< Bulk Cargo Shipping Name
  bool groupA = false, groupB = false;    ///< IMSBC groups ("A", "B", "C", "A and B")
  std::string group;                      ///< as written
  bool cohesive = false;
  bool isGrain = false;                   ///< grain in the sense of the Grain Code
  double bulkDensity = 0.0;               ///< kg/m^3 (from bulk_density_t_per_m3 or stowage_factor_m3_per_t)
  bool densityFromStowageFactor = false;
  std::optional<double> angleOfRepose;    ///< rad, the value as measured by aorMethod
  std::optional<AorMethod> aorMethod;
  std::optional<double> moistureContentPct, tmlPct;  ///< % of the total wet mass
  std::string mcTestDate, tmlTestDate, loadingDate;  ///< YYYY-MM-DD ("" absent)
  std::optional<bool> rainSinceMcTest;
  /// Declared results of an earlier virtual tilting test (bulkshift tilt / calibrate), rad.
  std::optional<double> demHeapFormationAngle, demAngleOfRepose;
  std::string demSource;                  ///< where those came from (text)
  std::string tiltCase;                   ///< tilt case file for --simulate tilt (resolved path, "" none)
  bool materialCalibrated = false;        ///< the DEM material is calibrated to this cargo
  std::string materialNote;
};

struct HoldLoading {
  std::string name;
  std::vector<core::Vec2> section;        ///< hull axes, m, counter-clockwise (the vessel's hold, or inline)
  double length = 0.0;                    ///< m along the ship
  std::optional<double> hatchWidth, hatchCoamingHeight;  ///< m (informational)
  FillKind fillKind = FillKind::Height;
  double fillValue = 0.0;                 ///< kg, m^3 or m (hull axes height of the level surface)
  Compartment compartment = Compartment::PartlyFilled;
  bool trimmed = true;                    ///< surface trimmed (levelled)
  std::optional<double> surfaceUnevenness;///< delta h, m (declared)
  std::optional<bool> approvedTrimmingEquipment;
  std::optional<double> maxCargoMass;     ///< kg, the loading manual's maximum for this hold
  std::optional<double> grainTableVhm;    ///< m^4, from the ship's grain tables (overrides the geometry)
  CargoSpec cargo;
};

struct MassItem {
  std::string name;
  double mass = 0.0;                      ///< kg
  double kg = 0.0;                        ///< m above base
  double tcg = 0.0;                       ///< m, + to starboard (+x)
};

/// Hydrostatic tables instead of a hull section: the condition's displacement, KG and
/// draughts with the GZ (or KN) curve and the critical angles read from the booklet.
struct HydrostaticTables {
  double displacement = 0.0;              ///< kg
  double kg = 0.0;                        ///< m, solid
  double km = 0.0;                        ///< m (GM solid = KM - KG)
  double draftMean = 0.0;                 ///< m
  std::optional<double> draftFore, draftAft;
  std::vector<std::pair<double, double>> curve;  ///< (heel rad, GZ or KN m), ascending, from 0
  bool curveIsKn = false;                 ///< KN: GZ = KN - KG sin(phi)
  double deckEdgeImmersion = 0.0;         ///< rad
};

struct ShipSpec {
  std::string name;
  std::optional<Vessel> vessel;           ///< a hull section (vessel file or inline)
  std::optional<HydrostaticTables> tables;
  double length = 0.0;                    ///< m, for applicability and the weather criterion (L_wl)
  double breadth = 0.0, depth = 0.0;      ///< m
  double blockCoefficient = 0.0;          ///< C_B
  double bilgeKeelArea = 0.0;             ///< m^2, A_k
  bool sharpBilge = false;
  double windageArea = 0.0;               ///< m^2, A: lateral area above the waterline
  double windageLever = 0.0;              ///< m, Z: centre of A to the centre of the underwater lateral area (about T/2)
  std::optional<double> floodingAngle;    ///< rad, theta_f (declared; else from the vessel's downflooding points)
  std::optional<bool> isBulkCarrier, singleSideSkin, meetsHoldFlooding, speciallyFittedGroupA;
  std::optional<double> ageYears, deadweightFraction;
};

struct Voyage {
  std::string description;
  std::optional<double> waveHeight, wavePeriod;       ///< m, s (H and T of the design sea)
  std::optional<double> waveAmplitude, waveFrequency; ///< m, rad/s (a regular wave A, omega)
  bool beamSeas = true;
  /// The regular wave for a roll run: A, omega given, or A = H/2, omega = 2 pi / T.
  std::optional<std::pair<double, double>> regularWave() const;
};

enum class SimulateMode { None, Tilt, Roll, All };
std::optional<SimulateMode> simulateModeFromString(const std::string& s);
const char* toString(SimulateMode m);

struct SimulationSpec {
  SimulateMode mode = SimulateMode::None; ///< the condition's default (the CLI's --simulate overrides)
  std::string rollCase;                   ///< roll case file for --simulate roll (resolved, "" none)
  std::string rollHold;                   ///< the hold the roll case fills
  int tiltSeeds = 0;                      ///< 0: the tilt case's own
};

struct LoadingCondition {
  std::string name, description, date;
  ShipSpec ship;
  std::vector<MassItem> masses;           ///< besides the vessel's hull and the holds' cargo
  bool includeHullMass = true;            ///< the vessel's hull_mass_kg counts as lightship
  std::optional<double> displacementGiven, kgGiven;  ///< kg, m: override the mass sum
  std::vector<std::pair<std::string, double>> freeSurfaceMoments;  ///< (tank, kg m)
  std::vector<HoldLoading> holds;
  Voyage voyage;
  SimulationSpec simulate;
  std::string source;                     ///< the file ("" built in code)
  std::string baseDir;
  nlohmann::json document;                ///< after --set edits
};

/// Parses a condition document (relative file references resolve against baseDir).
LoadingCondition parseCondition(const nlohmann::json& doc, const std::string& file, const std::string& baseDir);
/// Reads, applies "POINTER=VALUE" edits, parses. Throws core::InputError.
LoadingCondition loadCondition(const std::string& path, const std::vector<std::string>& sets = {});

// ---- hold geometry -----------------------------------------------------------------------

/// Area and centroid of a polygon's part below the line n . p = c (|n| = 1): exact for any
/// simple polygon (Sutherland-Hodgman with the on-line edges; docs/hydrostatics.md).
struct ClipResult {
  double area = 0.0;
  core::Vec2 centroid{0.0, 0.0};
  double chord = 0.0;                     ///< length of the cut along the line (m)
};
ClipResult clipBelow(const std::vector<core::Vec2>& polygon, core::Vec2 n, double c);
/// The level fill height (hull axes) at which the section holds `area` m^2 (bisection to
/// 1e-12 of the section height). area must lie in (0, section area].
double fillHeightForArea(const std::vector<core::Vec2>& polygon, double area);

/// The cargo in a hold after its fill is resolved.
struct HoldFill {
  double height = 0.0;                    ///< m, level surface, hull axes
  double area = 0.0;                      ///< m^2 of section
  double volume = 0.0;                    ///< m^3
  double mass = 0.0;                      ///< kg
  core::Vec2 centroid{0.0, 0.0};          ///< hull axes, m
  double holdVolume = 0.0;                ///< m^3, the whole hold
  double surfaceBreadth = 0.0;            ///< m, the level surface's chord
};
/// Throws core::InputError (file, pointer of the hold's fill) when the fill does not fit.
HoldFill resolveFill(const HoldLoading& h, const std::string& file, const std::string& pointer);

/// Grain Code Part B: the transverse volumetric heeling moment (m^4) of the cargo surface
/// turned by `shiftAngle` (rad) about the point that keeps the cargo area: the level cargo
/// section (hold below `fillHeight`) against the section below the tilted line of the same
/// area, times the hold length. The cargo moves to -x (the side a positive heel immerses).
struct VolumetricHeelingMoment {
  double vhm = 0.0;                       ///< m^4, transverse, >= 0
  double shiftX = 0.0;                    ///< m, |x_c' - x_c| of the cargo section
  double shiftY = 0.0;                    ///< m, y_c' - y_c (the rise of the cargo's centroid)
  double shiftAngle = 0.0;                ///< rad
};
VolumetricHeelingMoment surfaceShiftVhm(const std::vector<core::Vec2>& section, double length, double fillHeight,
                                        double shiftAngle);

// ---- stability ---------------------------------------------------------------------------

/// A statical stability curve GZ(phi), m, for heel phi >= 0 (rad), with the angles it needs.
struct StabilityCurve {
  std::function<double(double)> gz;       ///< m, at the condition's displacement and fluid KG
  double gm0 = 0.0;                       ///< m, fluid GM
  double deckEdgeImmersion = 0.0;         ///< rad
  std::optional<double> floodingAngle;    ///< rad
  double maxHeel = 90.0 * 3.14159265358979323846 / 180.0;  ///< rad, the curve's domain
};

/// Integral of GZ from a to b (m rad), 5-point Gauss-Legendre on panels of at most 0.5 deg.
double gzArea(const StabilityCurve& c, double a, double b);

/// IS Code 2008 Part A 2.2 quantities.
struct IsCodeCriteria {
  double area0to30 = 0.0, area0to40 = 0.0, area30to40 = 0.0;  ///< m rad (40 -> theta_f if less)
  double upper40 = 0.0;                   ///< rad, min(40 deg, theta_f)
  double maxGzFrom30 = 0.0;               ///< m, largest GZ on [30 deg, upper40]
  double maxGzAngle = 0.0;                ///< rad, of the curve's maximum on [0, maxHeel]
  double maxGz = 0.0;                     ///< m
};
IsCodeCriteria isCodeCriteria(const StabilityCurve& c);

/// The first crossing of GZ(phi) and a heeling arm arm(phi) on (0, maxHeel] (GZ - arm from
/// negative to positive), refined by bisection to 1e-12 rad; nullopt if none.
std::optional<double> firstIntercept(const StabilityCurve& c, const std::function<double(double)>& arm, double from = 0.0);
/// The next crossing from positive to negative after `from` (the second intercept).
std::optional<double> secondIntercept(const StabilityCurve& c, const std::function<double(double)>& arm, double from);

/// IS Code 2008 Part A 2.3, given phi1 (from rules::rollAngle()).
struct WeatherCriterion {
  double lw1 = 0.0, lw2 = 0.0;            ///< m: P A Z / (1000 g Delta_t), 1.5 lw1
  double phi0 = 0.0;                      ///< rad, lw1 equilibrium
  double phi1 = 0.0;                      ///< rad
  double rollBack = 0.0;                  ///< rad, phi0 - phi1 (negative: windward)
  double firstIntercept = 0.0;            ///< rad, of lw2
  std::optional<double> secondIntercept;  ///< rad, phi_c
  double phi2 = 0.0;                      ///< rad, min(50 deg, theta_f, phi_c)
  double areaA = 0.0, areaB = 0.0;        ///< m rad
  bool found = false;                     ///< false: lw1 or lw2 never meets GZ
};
/// The wind pressure of 2.3.2, Pa.
inline constexpr double kWindPressurePa = 504.0;
WeatherCriterion weatherCriterion(const StabilityCurve& c, double windArea, double windLever, double displacementKg,
                                  double g, double phi1);

/// Grain Code A 7: heel and residual area against the line lambda0 (0 deg) - lambda40 (40 deg).
struct GrainHeel {
  double lambda0 = 0.0, lambda40 = 0.0;   ///< m
  bool found = false;
  double heel = 0.0;                      ///< rad
  double areaTo = 0.0;                    ///< rad, min(angle of max difference, 40 deg, theta_f)
  double residualArea = 0.0;              ///< m rad
};
GrainHeel grainHeel(const StabilityCurve& c, double lambda0, double lambda40);

}  // namespace bulkshift::assess
