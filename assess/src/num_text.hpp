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

/// The warning of a run whose largest overlap `ratio` (of a diameter) passed the solver's
/// `limit`; `where` says when it happened ("at t = 1.2 s").
inline std::string overlapWarningText(double ratio, const std::string& where, double limit) {
  return "max overlap " + printNum(100.0 * ratio, "%.3g") + " % of a diameter " + where +
         ", above /solver/overlap_warning (" + printNum(100.0 * limit) +
         " %): the contacts are too soft for this load, or the time step too large";
}

/// The warning of a run whose fastest approach `speed` (m/s, StepEvents::maxApproachSpeed)
/// is resolved in fewer than the safe number of steps: `steps` = t_c(speed) / dt below
/// `safe` (core::kSafeContactTimeFraction); `impactSpeed` is the solver's, the speed the step
/// was set at. `where` says when it happened.
inline std::string approachWarningText(double speed, const std::string& where, double steps, double safe,
                                       double impactSpeed) {
  return "fastest approach " + printNum(speed, "%.3g") + " m/s " + where + ": its contact lasts " +
         printNum(steps, "%.3g") + " steps, fewer than the safe " + printNum(safe) +
         " (t_c/dt; the step was set for impacts at /solver/impact_speed_m_s = " + printNum(impactSpeed) +
         " m/s): raise /solver/impact_speed_m_s or /solver/contact_time_fraction";
}

}  // namespace bulkshift::assess::detail
