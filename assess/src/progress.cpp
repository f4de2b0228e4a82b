// The time-left estimate of a run's progress display (progress.hpp).
#include "bulkshift/assess/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bulkshift::assess {

namespace {
constexpr double kMinWindowS = 10.0;  ///< the shortest window an estimate is made over
constexpr double kMinSpacingS = 0.1;  ///< the closest two kept samples are
}  // namespace

void TimeLeft::reset() {
  m_window.clear();
  m_started = false;
  m_lastFraction = 0.0;
}

std::optional<double> TimeLeft::update(double fraction, double seconds) {
  if (!std::isfinite(fraction) || !std::isfinite(seconds)) return std::nullopt;
  fraction = std::clamp(fraction, 0.0, 1.0);
  // A new stage: the fraction went down since the last sample given (not only the last kept
  // one: the window is thinned, and a drop to above an older kept sample is still a drop).
  const bool down = m_started && fraction < m_lastFraction;
  m_lastFraction = fraction;
  if (!m_started || down) {
    m_window.clear();
    m_stageStart = seconds;
    m_started = true;
  }
  const double age = seconds - m_stageStart;
  if (m_window.empty() || seconds - m_window.back().seconds >= std::max(kMinSpacingS, age / 1000.0)) m_window.push_back({fraction, seconds});
  // The window: the later half of the stage, and at least its last 10 s; the oldest sample
  // kept is the last one at or before the window's start.
  const double from = seconds - std::max(kMinWindowS, 0.5 * age);
  while (m_window.size() > 1 && m_window[1].seconds <= from) m_window.pop_front();
  if (age < kMinWindowS) return std::nullopt;
  const Sample& a = m_window.front();
  const double gained = fraction - a.fraction, span = seconds - a.seconds;
  if (!(gained > 0.0) || !(span > 0.0)) return std::nullopt;
  return (1.0 - fraction) * span / gained;
}

std::string timeLeftText(double seconds) {
  char b[64];
  const double s = std::max(0.0, seconds);
  if (s < 90.0)
    std::snprintf(b, sizeof b, "about %.0f s left", s);
  else if (s < 5400.0)
    std::snprintf(b, sizeof b, "about %.0f min left", s / 60.0);
  else
    std::snprintf(b, sizeof b, s < 36000.0 ? "about %.1f h left" : "about %.0f h left", s / 3600.0);
  return b;
}

}  // namespace bulkshift::assess
