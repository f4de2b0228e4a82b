#pragma once
/// \file units.hpp
/// Units of facts and expressions as integer exponents over a closed set of base symbols.
/// Two quantities may be compared, added or passed to min/max only when their units are
/// identical; * and / add and subtract exponents. Degrees and radians are distinct base
/// symbols on purpose: an angle in degrees compared with one in radians is a load-time
/// error, and conversion is explicit (to_rad(), to_deg() in the expression language).
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace bulkshift::rules {

/// Base symbols: m (metre), t (tonne), s (second), rad, deg, pct (percent of wet mass or of
/// a stated whole), day, month (calendar month), year.
inline constexpr std::array<std::string_view, 9> kBaseUnits = {"m", "t", "s", "rad", "deg", "pct", "day", "month", "year"};

struct Unit {
  std::array<int, kBaseUnits.size()> exp{};  ///< exponent per base symbol
  bool dimensionless() const;
  bool operator==(const Unit&) const = default;
  Unit operator*(const Unit& o) const;
  Unit operator/(const Unit& o) const;
  /// canonical text: "1", "m", "m.rad", "m4", "m3/t", "t/m3", "rad/s"
  std::string str() const;
};

/// Parses "1", "m", "m.rad", "m4", "m3/t", "t/m3", "t.m", "rad/s" (symbols joined by '.',
/// an optional integer exponent after a symbol, at most one '/'). nullopt if malformed or
/// a symbol is not a base symbol.
std::optional<Unit> parseUnit(std::string_view text);

}  // namespace bulkshift::rules
