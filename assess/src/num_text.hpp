#pragma once
/// \file num_text.hpp
/// Private helper of assess's sources: a number as text for messages, tables and file names,
/// one printf conversion, so that every writer formats the same way.
#include <cmath>
#include <cstdio>
#include <string>

namespace bulkshift::assess::detail {

/// `x` printed with the printf conversion `format` (a single double: "%g", "%.4g", "%.2f");
/// a NaN or an infinity gives `nonFinite` when one is given, otherwise what printf prints.
inline std::string printNum(double x, const char* format = "%g", const char* nonFinite = nullptr) {
  if (nonFinite != nullptr && !std::isfinite(x)) return nonFinite;
  char b[64];
  std::snprintf(b, sizeof b, format, x);
  return b;
}

}  // namespace bulkshift::assess::detail
