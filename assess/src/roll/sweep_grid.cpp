// Sweep value lists (sweep_grid.hpp): the grammar and the messages of `bulkshift sweep`.
#include "bulkshift/assess/sweep_grid.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include "bulkshift/core/diagnostics.hpp"

namespace bulkshift::assess {

namespace {

[[noreturn]] void bad(const std::string& option, const std::string& message) {
  core::Diagnostics d;
  d.error("--" + option, message);
  throw core::InputError(d);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t a = 0;
  for (;;) {
    const auto b = s.find(sep, a);
    out.push_back(s.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) return out;
    a = b + 1;
  }
}

double number(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(v)) bad(option, "expected a number, got \"" + text + "\"");
  return v;
}

/// The number of digits after the point of a number written in plain decimal form
/// ("2.30" -> 2, "4" -> 0, " +.5" -> 1), or -1 for any other form (an exponent, hex, inf).
int decimals(const std::string& text) {
  std::size_t i = text.find_first_not_of(" \t\n\v\f\r");  // what std::stod skips
  if (i == std::string::npos) return -1;
  if (text[i] == '+' || text[i] == '-') ++i;
  int after = -1;  // -1 until the point
  bool digit = false;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '.' && after < 0) {
      after = 0;
    } else if (c >= '0' && c <= '9') {
      digit = true;
      if (after >= 0) ++after;
    } else {
      return -1;
    }
  }
  if (!digit) return -1;
  return after < 0 ? 0 : after;
}

/// LO, LO + STEP, ... up to HI as the decimal numbers they stand for: with d the most
/// digits after the point among the three, each value is the integer L + k S (L, S, H =
/// the inputs times 10^d, rounded to whole numbers) divided by 10^d, which is the double
/// nearest to the decimal value (both operands are exact, and the division rounds once), so
/// "2.3:6.5:0.2" gives the same 2.7 as the list "2.7" does. Returns false (and leaves `v`
/// empty) when an input is not in plain decimal form or its scaled value is too large.
bool decimalGrid(const std::string& loText, const std::string& hiText, const std::string& stText, double lo, double hi,
                 double st, std::vector<double>& v) {
  const int dl = decimals(loText), dh = decimals(hiText), ds = decimals(stText);
  const int d = std::max({dl, dh, ds});
  if (std::min({dl, dh, ds}) < 0 || d > 15) return false;
  double scale = 1.0;  // 10^d, exact (every power of ten up to 10^22 is a double)
  for (int k = 0; k < d; ++k) scale *= 10.0;
  // 2^50: below it the scaled input (the double nearest the decimal, times 10^d) is within
  // 1/8 of its whole number, so rounding recovers it (up to 2^53 the error can reach 1).
  const double limit = 1125899906842624.0;
  const double ls = std::nearbyint(lo * scale), hs = std::nearbyint(hi * scale), ss = std::nearbyint(st * scale);
  if (!(std::fabs(ls) < limit && std::fabs(hs) < limit && ss >= 1 && ss < limit)) return false;
  const auto L = static_cast<long long>(ls), H = static_cast<long long>(hs), S = static_cast<long long>(ss);
  const long long n = (H - L) / S;
  if (n > 100000) return false;  // (the caller refuses more, by its own count)
  for (long long k = 0; k <= n; ++k) v.push_back(static_cast<double>(L + k * S) / scale);
  return true;
}

}  // namespace

std::vector<double> parseSweepGrid(const std::string& option, const std::string& text, bool allowZero) {
  std::vector<double> v;
  const auto range = split(text, ':');
  if (range.size() == 3) {
    const double lo = number(option, range[0]), hi = number(option, range[1]), st = number(option, range[2]);
    if (!(st > 0) || hi < lo) bad(option, "expected LO:HI:STEP with HI >= LO and STEP > 0, got \"" + text + "\"");
    const double count = std::floor((hi - lo) / st + 1e-9);
    if (count > 100000) bad(option, "more than 100000 values in \"" + text + "\"");
    if (!decimalGrid(range[0], range[1], range[2], lo, hi, st, v)) {
      const int n = static_cast<int>(count);
      for (int k = 0; k <= n; ++k) v.push_back(lo + k * st);
    }
  } else if (range.size() == 1) {
    for (const auto& s : split(text, ',')) v.push_back(number(option, s));
  } else {
    bad(option, "expected LO:HI:STEP or a list V,V,..., got \"" + text + "\"");
  }
  for (double x : v)
    if (!(x > 0 || (allowZero && x == 0)))
      bad(option, std::string("expected numbers ") + (allowZero ? ">= 0" : "> 0") + ", got \"" + text + "\"");
  return v;
}

}  // namespace bulkshift::assess
