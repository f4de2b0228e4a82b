// Sweep value lists (sweep_grid.hpp): the grammar and the messages of `bulkshift sweep`.
#include "bulkshift/assess/sweep_grid.hpp"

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

}  // namespace

std::vector<double> parseSweepGrid(const std::string& option, const std::string& text, bool allowZero) {
  std::vector<double> v;
  const auto range = split(text, ':');
  if (range.size() == 3) {
    const double lo = number(option, range[0]), hi = number(option, range[1]), st = number(option, range[2]);
    if (!(st > 0) || hi < lo) bad(option, "expected LO:HI:STEP with HI >= LO and STEP > 0, got \"" + text + "\"");
    const double count = std::floor((hi - lo) / st + 1e-9);
    if (count > 100000) bad(option, "more than 100000 values in \"" + text + "\"");
    const int n = static_cast<int>(count);
    for (int k = 0; k <= n; ++k) v.push_back(lo + k * st);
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
