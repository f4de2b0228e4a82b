// Weather-criterion roll angle, Grain Code heeling arms, test ages (formulas.hpp).
#include "bulkshift/rules/formulas.hpp"

#include <cmath>
#include <stdexcept>

namespace bulkshift::rules {

WeatherTables WeatherTables::fromCatalogue(const Catalogue& c, const std::string& rulesetId) {
  const Ruleset* rs = c.findRuleset(rulesetId);
  Problems p;
  WeatherTables t;
  if (!rs) {
    p.add(rulesetId, "", "ruleset not in the catalogue; the weather-criterion tables live there");
    throw CatalogueError(p);
  }
  auto get = [&](const char* name, Table& into) {
    auto it = rs->tables.find(name);
    if (it == rs->tables.end()) p.add(rulesetId + "/tables", "", std::string("table \"") + name + "\" missing");
    else into = it->second;
  };
  get("X1", t.x1);
  get("X2", t.x2);
  get("k", t.k);
  get("s", t.s);
  if (!p.empty()) throw CatalogueError(p);
  return t;
}

RollAngleResult rollAngle(const WeatherTables& t, const RollAngleInputs& in) {
  if (!(in.breadth_m > 0) || !(in.draught_m > 0) || !(in.lengthWaterline_m > 0) || !(in.gm_m > 0))
    throw std::invalid_argument("rollAngle: B, d, L_wl and GM must be positive");
  // Every input finite: a NaN KG or C_B would read past a table's end and turn phi1 into 0.
  for (double v : {in.breadth_m, in.draught_m, in.lengthWaterline_m, in.gm_m, in.kg_m, in.blockCoefficient, in.bilgeKeelArea_m2})
    if (!std::isfinite(v)) throw std::invalid_argument("rollAngle: every input must be finite");
  RollAngleResult r;
  r.bOverD = in.breadth_m / in.draught_m;
  r.x1 = t.x1.interpolate(r.bOverD);
  r.x2 = t.x2.interpolate(in.blockCoefficient);
  r.akRatio = in.bilgeKeelArea_m2 * 100.0 / (in.lengthWaterline_m * in.breadth_m);
  r.k = in.sharpBilge ? 0.7 : t.k.interpolate(r.akRatio);
  r.og_m = in.kg_m - in.draught_m;
  r.r = 0.73 + 0.6 * r.og_m / in.draught_m;
  r.c = 0.373 + 0.023 * r.bOverD - 0.043 * in.lengthWaterline_m / 100.0;
  r.rollPeriod_s = 2.0 * r.c * in.breadth_m / std::sqrt(in.gm_m);
  r.s = t.s.interpolate(r.rollPeriod_s);
  r.phi1_deg = 109.0 * r.k * r.x1 * r.x2 * std::sqrt(std::fmax(0.0, r.r * r.s));
  return r;
}

GrainHeelingArms grainHeelingArms(double vhm_m4, double sf_m3_per_t, double displacement_t) {
  if (!(sf_m3_per_t > 0) || !(displacement_t > 0))
    throw std::invalid_argument("grainHeelingArms: stowage factor and displacement must be positive");
  GrainHeelingArms a;
  a.lambda0_m = vhm_m4 / (sf_m3_per_t * displacement_t);
  a.lambda40_m = 0.8 * a.lambda0_m;
  return a;
}

double grainHeelingArmAt(const GrainHeelingArms& a, double heel_deg) {
  return a.lambda0_m + (a.lambda40_m - a.lambda0_m) * heel_deg / 40.0;
}

namespace {
struct Ymd {
  int y, m, d;
};
bool leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }
int monthDays(int y, int m) {
  static const int k[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && leap(y) ? 29 : k[m - 1];
}
Ymd parseDate(const std::string& s) {
  if (s.size() != 10 || s[4] != '-' || s[7] != '-') throw std::invalid_argument("date \"" + s + "\": expected YYYY-MM-DD");
  for (int i : {0, 1, 2, 3, 5, 6, 8, 9})
    if (s[i] < '0' || s[i] > '9') throw std::invalid_argument("date \"" + s + "\": expected YYYY-MM-DD");
  Ymd d{std::stoi(s.substr(0, 4)), std::stoi(s.substr(5, 2)), std::stoi(s.substr(8, 2))};
  if (d.m < 1 || d.m > 12 || d.d < 1 || d.d > monthDays(d.y, d.m)) throw std::invalid_argument("date \"" + s + "\" does not exist");
  return d;
}
// Days since 1970-01-01 of a proleptic Gregorian date (the classic era-based algorithm).
long days(const Ymd& v) {
  const int y = v.m <= 2 ? v.y - 1 : v.y;
  const int era = (y >= 0 ? y : y - 399) / 400;
  const int yoe = y - era * 400;
  const int mp = (v.m + 9) % 12;
  const int doy = (153 * mp + 2) / 5 + v.d - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return static_cast<long>(era) * 146097 + doe - 719468;
}
Ymd addMonths(const Ymd& v, int n) {
  const int total = v.y * 12 + (v.m - 1) + n;
  Ymd r{total / 12, total % 12 + 1, v.d};
  r.d = std::min(r.d, monthDays(r.y, r.m));
  return r;
}
}  // namespace

int daysBetween(const std::string& test, const std::string& at) {
  return static_cast<int>(days(parseDate(at)) - days(parseDate(test)));
}

double monthsBetween(const std::string& test, const std::string& at) {
  const Ymd a = parseDate(test), b = parseDate(at);
  if (days(b) < days(a)) throw std::invalid_argument("monthsBetween: " + at + " is before " + test);
  int m = (b.y - a.y) * 12 + (b.m - a.m);
  if (days(addMonths(a, m)) > days(b)) --m;
  const long lo = days(addMonths(a, m)), hi = days(addMonths(a, m + 1));
  return m + static_cast<double>(days(b) - lo) / static_cast<double>(hi - lo);
}

}  // namespace bulkshift::rules
