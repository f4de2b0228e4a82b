#pragma once
/// \file formulas.hpp
/// The small pure functions behind some fact definitions, with their tables from the
/// catalogue: the IS Code 2008 weather-criterion roll angle phi1, the Grain Code heeling
/// arms, the IMSBC shipboard-to-tilting-box conversion, the age of a test in calendar
/// months. assess calls them to compute facts; rule files then check the facts.
#include <string>

#include "bulkshift/rules/catalogue.hpp"

namespace bulkshift::rules {

/// IS Code 2008 Part A 2.3.4 tables X1(B/d), X2(C_B), k(A_k 100/(L B)), s(T), from
/// is-code/2008/tables/weather_criterion.json (tagged recalled in rules.md: to verify).
struct WeatherTables {
  Table x1, x2, k, s;
  /// From the catalogue's is-code/2008 ruleset; throws CatalogueError if absent.
  static WeatherTables fromCatalogue(const Catalogue& c, const std::string& rulesetId = "is-code/2008");
};

struct RollAngleInputs {
  double breadth_m = 0;             ///< B, moulded breadth
  double draught_m = 0;             ///< d, mean moulded draught
  double lengthWaterline_m = 0;     ///< L_wl
  double blockCoefficient = 0;      ///< C_B
  double bilgeKeelArea_m2 = 0;      ///< A_k, total of bilge keels and bar keel
  double kg_m = 0;                  ///< KG
  double gm_m = 0;                  ///< GM, free-surface corrected
  bool sharpBilge = false;          ///< k = 0.7 for a ship with sharp bilges
};

struct RollAngleResult {
  double bOverD = 0, x1 = 0, x2 = 0, akRatio = 0, k = 0, og_m = 0, r = 0, c = 0, rollPeriod_s = 0, s = 0;
  double phi1_deg = 0;  ///< phi1 = 109 k X1 X2 sqrt(r s), degrees
};

/// phi1 = 109 k X1 X2 sqrt(r s); r = 0.73 + 0.6 OG/d, OG = KG - d;
/// T = 2 C B / sqrt(GM), C = 0.373 + 0.023 B/d - 0.043 L_wl/100. Table values interpolated
/// linearly, clamped at the ends. Throws std::invalid_argument for non-positive B, d, L, GM.
RollAngleResult rollAngle(const WeatherTables& t, const RollAngleInputs& in);

/// Grain Code A 7: lambda0 = VHM / (SF Delta), lambda40 = 0.8 lambda0, m.
struct GrainHeelingArms {
  double lambda0_m = 0, lambda40_m = 0;
};
GrainHeelingArms grainHeelingArms(double volumetricHeelingMoment_m4, double stowageFactor_m3_per_t,
                                  double displacement_t);
/// The heeling arm of the Grain Code line at heel phi (deg): lambda0 at 0, lambda40 at 40,
/// linear in between (and continued beyond 40 along the same line).
double grainHeelingArmAt(const GrainHeelingArms& a, double heel_deg);

/// IMSBC App. 2 2.2: alpha_t = alpha_s + 3 deg (recalled in rules.md: to verify).
inline constexpr double kShipboardToTiltingBoxDeg = 3.0;
inline double tiltingBoxFromShipboardDeg(double shipboard_deg) { return shipboard_deg + kShipboardToTiltingBoxDeg; }

/// Age of a test on `test` (YYYY-MM-DD) at `at` (YYYY-MM-DD) in calendar months: whole
/// months from the test's day of month, plus the fraction of the next month elapsed (a test
/// of 15 Jan is 6.0 months old on 15 Jul, 6.5 on 30 Jul). Throws std::invalid_argument on a
/// malformed date or `at` before `test`.
double monthsBetween(const std::string& test, const std::string& at);
/// Whole days from `test` to `at` (at - test).
int daysBetween(const std::string& test, const std::string& at);

}  // namespace bulkshift::rules
