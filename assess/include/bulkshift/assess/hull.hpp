#pragma once
/// \file hull.hpp
/// The vessel: a prismatic hull section (a polygon), its mass model, its holds, and the
/// hydrostatics the roll model needs (docs/hydrostatics.md).
///
/// Frames and signs (SI throughout; degrees only at the CLI/JSON edge):
/// - Hull axes: origin on the keel at the centreline, x across the ship, y up, metres.
///   Polygons are stored counter-clockwise.
/// - O is the calm-water point on the centreline: (0, T) in hull axes, T the calm draft.
/// - Heel phi (rad) is a counter-clockwise rotation of the hull about O in its 2D frame
///   (x right, y up). A positive phi lifts the +x side and immerses the -x side.
/// - Earth axes: origin at O (before any heave), x horizontal, y up; water fills y <= h,
///   h the waterline height relative to O (h = 0 for the fixed axis).
/// - Moments are counter-clockwise positive (the z component of r x F). A *restoring*
///   (righting) moment is reported with the opposite sign: positive when it opposes a
///   positive phi, so M_R = -(moment of buoyancy + moment of weight) and GZ = M_R/(Delta g).
/// - Masses, inertias, dampings and moments are for the whole length L of the prism
///   (divide by L for per-metre values, e.g. a 2D DEM slice of unit depth).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bulkshift/core/vec.hpp"

namespace bulkshift::assess {

using core::Vec2;

/// How the hull is held while it heels.
enum class RollAxis {
  FreeFloating,  ///< constant displacement: the waterline moves (heave) so buoyancy = weight
  FixedAxis,     ///< the seed's formulation: rotation about O, waterline fixed at the calm draft
};

/// A hull section as a simple polygon in hull axes.
struct HullSection {
  std::string kind;                 ///< "box", "midship" or "polygon" (how it was built)
  std::vector<Vec2> polygon;        ///< counter-clockwise, simple, not closed (last != first)
  double beam = 0.0;                ///< m, max x - min x
  double depth = 0.0;               ///< m, max y (the keel is at y = 0 for built sections)
  double bilgeRadius = 0.0;         ///< m (midship sections; 0 otherwise)
  /// Points whose immersion (free floating) defines the deck-edge immersion angle; for
  /// built sections the two deck corners.
  std::vector<Vec2> deckEdgePoints;
  /// Points whose emergence defines the bilge emergence angle: box, the bottom corners;
  /// midship, the upper ends of the bilge arcs (where the section stops being wall-sided).
  std::vector<Vec2> bilgePoints;
};

/// Box barge B x D (keel corners at (+-B/2, 0)). Throws std::invalid_argument on bad sizes.
HullSection boxSection(double beam, double depth);
/// Midship section B x D with circular bilges of radius R (0 <= R <= min(B/2, D)), flat
/// bottom and vertical sides, each quarter arc as `arcSegments` chords (vertices on the arc).
/// The polygon area is B D - (4 - pi) R^2 / 2 less the chord deficit
/// 2 * arcSegments * R^2/2 (theta - sin theta), theta = (pi/2)/arcSegments: with the default
/// 256 chords this is below 1e-7 of B D for R <= B/4 (docs/hydrostatics.md).
HullSection midshipSection(double beam, double depth, double bilgeRadius, int arcSegments = 256);
/// A user polygon: checked (>= 3 distinct vertices, finite, no zero-length edge, simple:
/// no two non-adjacent edges touch, non-zero area), a closing duplicate vertex dropped,
/// clockwise input reversed. Problems are returned as messages (empty: fine).
std::vector<std::string> checkPolygon(std::vector<Vec2>& points);
/// Builds a "polygon" section from checked points (deck edges / bilges default to the
/// end vertices of the highest / lowest edges, see docs/hydrostatics.md).
HullSection polygonSection(std::vector<Vec2> points);

/// A cargo hold: a polygon in hull axes and its length along the ship.
struct Hold {
  std::string name;
  std::vector<Vec2> polygon;        ///< counter-clockwise, simple
  double length = 0.0;              ///< m along the ship
};

/// A point where water gets into the hull (e.g. the hatch coaming's top corners).
struct DownfloodingPoint {
  std::string name;
  Vec2 point{0.0, 0.0};             ///< hull axes, m
};

/// What the roll model reads besides the hydrostatics (all optional; all for the whole
/// length L). Either a linear damping B1 or a damping ratio zeta may be given, not both.
struct RollCoefficients {
  std::optional<double> addedInertia;         ///< dI, kg m^2 (JSON added_inertia_kg_m2)
  std::optional<double> linearDamping;        ///< B1, N m s/rad (linear_damping_n_m_s_per_rad)
  std::optional<double> quadraticDamping;     ///< B2, N m s^2/rad^2 (quadratic_damping_n_m_s2_per_rad2)
  std::optional<double> dampingRatio;         ///< zeta = B1 / (2 sqrt(K It)), - (damping_ratio)
  std::optional<double> waveSlopeCoefficient; ///< r in M0 = Delta g GM r k A, - (wave_slope_coefficient)
};

/// The vessel document (docs/hydrostatics.md has every field with its unit).
struct Vessel {
  std::string name;
  HullSection hull;
  double length = 0.0;              ///< L, m (the section is extruded over L)
  double waterDensity = 1000.0;     ///< rho, kg/m^3
  double gravity = 9.81;            ///< g, m/s^2
  double draft = 0.0;               ///< calm (design) draft T, m: O = (0, T)
  std::optional<double> kg;         ///< KG of the loaded condition at `draft`, m (if given)
  double hullMass = 0.0;            ///< kg (whole length)
  Vec2 hullCentreOfGravity{0.0, 0.0};  ///< (TCG, KG) of the hull alone, m, hull axes
  double hullRadiusOfGyration = 0.0;   ///< m, about the longitudinal axis through the hull's G
  std::vector<Hold> holds;
  std::vector<DownfloodingPoint> downflooding;
  RollCoefficients roll;
  std::string source;               ///< the file it came from ("" if built in code)
  nlohmann::json document;          ///< the document after --set edits

  /// rho L: the mass per m^2 of displaced section area, kg/m^2.
  double massPerArea() const { return waterDensity * length; }
  /// Hull moment of inertia about the hull-axes point p (kg m^2): m (k^2 + |G - p|^2).
  double hullInertiaAbout(const Vec2& p) const;
};

/// Parses a vessel document; every problem is reported as
/// "file: /json/pointer: expected ..., got ...", all of them, in one core::InputError.
Vessel parseVessel(const nlohmann::json& doc, const std::string& file);
/// Reads the file, applies "POINTER=VALUE" edits (assess::applySets), parses; throws
/// core::InputError.
Vessel loadVessel(const std::string& path, const std::vector<std::string>& sets = {});

/// A polygon mirrored in the centreplane (x -> -x), its order reversed so that a
/// counter-clockwise polygon stays counter-clockwise.
std::vector<Vec2> mirroredPolygon(const std::vector<Vec2>& polygon);
/// The vessel mirrored in its centreplane: the hull section and its deck-edge and bilge
/// points, the holds, the downflooding points and the hull's TCG. A positive heel of the
/// mirror is a negative heel of the vessel (the +x side immersing), so every positive-heel
/// quantity of the mirror (GZ, critical angles, areas) is the vessel's to the other side
/// (docs/loading-condition.md, "The heel side"). The JSON document is not mirrored.
Vessel mirroredVessel(const Vessel& v);

// ---- the immersed part of the section --------------------------------------------------

/// The part of the hull below a waterline, for the hull heeled by phi about O = (0, draft)
/// with the water at height `rise` above O (earth axes). Geometry is exact for any simple
/// polygon (convex or not).
struct ImmersedSection {
  double area = 0.0;                ///< m^2
  Vec2 centroidHull{0.0, 0.0};      ///< centre of buoyancy, hull axes, m (area 0: (0, 0))
  Vec2 centroidEarth{0.0, 0.0};     ///< the same, earth axes (origin O, before heave), m
  double waterlineLength = 0.0;     ///< total length of the waterline chords, m
  double waterlineCentre = 0.0;     ///< their centroid, along earth x, m
  double waterplaneInertia = 0.0;   ///< second moment of the chords about their centroid, m^3 (per m length)
};
/// The immersed section (see ImmersedSection).
ImmersedSection immersedSection(const HullSection& hull, double draft, double phi, double rise);

/// The calm draft (upright, phi = 0) at which the hull displaces `massKg`. Bisection-guarded
/// Newton on the clipped area to 1e-12 of the depth. Throws core::InputError if the mass is
/// not in (0, rho L A_hull] (the hull would sink) or not finite.
double draftForDisplacement(const Vessel& v, double massKg);
/// The waterline rise h (earth axes, relative to O = (0, draft)) at which the hull heeled by
/// phi about O displaces `massKg` (free floating). Same method and errors.
double freeFloatingRise(const Vessel& v, double draft, double phi, double massKg);

/// N, upward: rho g L a of the hull heeled by phi about O = (0, draft), waterline fixed at
/// the calm draft (h = 0).
double fixedAxisBuoyancyForce(const Vessel& v, double draft, double phi);
/// N m, counter-clockwise positive: the moment about O of that buoyancy,
/// rho g L a x_B (x_B the earth-axes lever of the centre of buoyancy from O).
double fixedAxisBuoyancyMoment(const Vessel& v, double draft, double phi);

/// N m, positive when it opposes a positive phi: the righting moment of buoyancy plus the
/// total weight (mass `displacementKg`, centre of gravity at (0, kgTotal) in hull axes).
/// FreeFloating: Delta g GZ, the draft at each heel found for constant displacement.
/// FixedAxis: about O at the calm draft for that displacement, waterline fixed there; the
/// buoyancy then differs from the weight once the section stops being wall-sided (the
/// difference is the axis reaction, see axisReaction()).
double restoringMoment(const Vessel& v, double phi, RollAxis axis, double displacementKg, double kgTotal);
/// As restoringMoment, with the centre of gravity anywhere: g = (TCG, KG), hull axes.
double restoringMoment(const Vessel& v, double phi, RollAxis axis, double displacementKg, const Vec2& g);
/// N m, positive when it opposes a positive phi: buoyancy plus the *hull* weight only
/// (Vessel::hullMass at Vessel::hullCentreOfGravity), about O, for the coupled DEM mode in
/// which the cargo's moment comes from its contact forces on the hold walls.
/// `displacementKg` (hull + cargo) sets the calm draft (and, free floating, the draft at
/// each heel). Moments about O only depend on horizontal levers, so the free-floating heave
/// does not move the reference point's lever.
double hullRestoringMoment(const Vessel& v, double phi, RollAxis axis, double displacementKg);
/// N, upward: buoyancy minus the weight `displacementKg` g; zero free floating; for the fixed
/// axis the vertical force the axis must supply (negative: it pulls down).
double axisReaction(const Vessel& v, double phi, double displacementKg);

// ---- upright hydrostatics and the GZ curve ---------------------------------------------

/// Upright hydrostatics at a calm draft.
struct Hydrostatics {
  double draft = 0.0;               ///< T, m
  double area = 0.0;                ///< displaced section area, m^2
  double volume = 0.0;              ///< m^3
  double displacement = 0.0;        ///< kg
  double kb = 0.0;                  ///< m above the keel
  double tcb = 0.0;                 ///< m, transverse centre of buoyancy
  double waterplaneBreadth = 0.0;   ///< m
  double waterplaneInertia = 0.0;   ///< I_wp of the whole waterplane (L times the chord moment), m^4
  double bm = 0.0;                  ///< I_wp / V, m
  double km = 0.0;                  ///< KB + BM, m
};
Hydrostatics uprightHydrostatics(const Vessel& v, double draft);

struct GzOptions {
  double maxHeel = 3.14159265358979323846;   ///< rad (to 180 deg)
  double step = 3.14159265358979323846 / 180.0;  ///< rad between curve points
  double tcg = 0.0;                          ///< m, transverse centre of gravity
};

struct GzPoint {
  double heel = 0.0;                ///< rad
  double gzFree = 0.0;              ///< m, free floating
  double gzFixed = 0.0;             ///< m, fixed axis: M_R / (Delta g)
  double momentFixed = 0.0;         ///< N m, fixed-axis righting moment
  double axisReactionFraction = 0.0;///< fixed axis: (buoyancy - weight) / weight
  double riseFree = 0.0;            ///< m, free-floating waterline rise relative to O
};

/// Critical angles (rad; empty when not reached up to GzOptions::maxHeel) and areas under
/// the curve (m rad) for one formulation.
struct CriticalAngles {
  std::optional<double> bilgeEmergence;
  std::optional<double> deckEdgeImmersion;
  std::optional<double> downflooding;        ///< first downflooding point to immerse
  std::string downfloodingPoint;             ///< its name
  std::optional<double> loll;                ///< first GZ zero after 0 when GM < 0
  double maxGzAngle = 0.0;                   ///< rad
  double maxGz = 0.0;                        ///< m
  std::optional<double> vanishingStability;  ///< first + to - zero of GZ after 0 (after loll)
  double area0to30 = 0.0, area0to40 = 0.0, area30to40 = 0.0;  ///< m rad
  std::optional<double> area0toFlooding;     ///< m rad, 0 to the downflooding angle
  std::optional<double> area0to40OrFlooding; ///< m rad, 0 to min(40 deg, downflooding)
};

struct GzCurve {
  Hydrostatics upright;             ///< at the calm draft for the displacement
  double displacement = 0.0;        ///< kg
  double kg = 0.0;                  ///< m
  double gm = 0.0;                  ///< KM - KG, m
  std::vector<GzPoint> points;
  CriticalAngles freeFloating, fixedAxis;
};
/// The GZ curve of both formulations from 0 to options.maxHeel, with the critical angles.
/// Throws core::InputError on an impossible displacement or bad options.
GzCurve gzCurve(const Vessel& v, double displacementKg, double kgTotal, const GzOptions& options = {});
/// GZ alone (m) at one heel (free floating or fixed axis).
double gzAt(const Vessel& v, double phi, RollAxis axis, double displacementKg, const Vec2& g);

/// The hydrostatics command's JSON (docs/hydrostatics.md lists the keys and units).
nlohmann::json gzCurveToJson(const Vessel& v, const GzCurve& c);
/// An SVG plot of both GZ curves against heel (deg), with markers at the free-floating
/// critical angles.
std::string gzCurveSvg(const Vessel& v, const GzCurve& c);
/// The displacement (kg) of the vessel at its calm draft Vessel::draft.
double designDisplacement(const Vessel& v);

}  // namespace bulkshift::assess
