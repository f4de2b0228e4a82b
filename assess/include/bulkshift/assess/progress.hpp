#pragma once
/// \file progress.hpp
/// Progress and cancellation shared by both front ends: the CLI prints a line on stderr
/// and maps SIGINT to the token; the GUI maps a progress bar and a Cancel button.
#include <atomic>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace bulkshift::assess {

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  /// fraction in [0, 1]; stage is a short label ("pour", "settle", "tilt 12.5 deg").
  virtual void progress(double fraction, std::string_view stage) = 0;
  /// A warning the user should see now (an unsafe time step, say); "path: message".
  virtual void warning(std::string_view) {}
};

class NullProgress final : public ProgressSink {
 public:
  void progress(double, std::string_view) override {}
};

/// The time a run has left, from its progress fraction and the wall clock, for both front
/// ends' progress displays. The rate is the fraction gained per second over the later half of
/// the time since the stage began (at least the last 10 s), so that a jump at the start (a
/// sweep's resumed cases, read back at once) fades out of the estimate. A fraction that goes
/// down (below the last sample given) begins a new stage (a roll's fill, then its roll, each from 0): the samples before it
/// are dropped. The estimate is good when the fraction is proportional to the work done, as
/// the services' fractions are within a stage (a sweep weighs its granular cases by their
/// duration, docs/roll.md, "Sweeps").
class TimeLeft {
 public:
  /// A sample: `fraction` in [0, 1] at `seconds` on a steady clock (nondecreasing). Returns
  /// the seconds left, or nothing while it cannot be told: less than 10 s into the stage, no
  /// gain over the window, or a fraction that is not finite.
  std::optional<double> update(double fraction, double seconds);
  /// Forgets every sample (a new run).
  void reset();
 private:
  struct Sample {
    double fraction, seconds;
  };
  std::deque<Sample> m_window;  ///< thinned: samples at least 0.1 s and 1/1000 of the stage's age apart
  double m_stageStart = 0.0;
  double m_lastFraction = 0.0;  ///< the last sample's fraction, kept or not
  bool m_started = false;
};

/// "about 40 s left" (under 90 s), "about 12 min left" (under 90 min), "about 3.6 h left"
/// (whole hours from 10 h).
std::string timeLeftText(double seconds);

/// A shared lock-free flag, safe to set from a signal handler.
class CancelToken {
 public:
  CancelToken() : m_flag(std::make_shared<std::atomic<bool>>(false)) {}
  void cancel() const { m_flag->store(true, std::memory_order_relaxed); }
  bool cancelled() const { return m_flag->load(std::memory_order_relaxed); }
  std::atomic<bool>* raw() const { return m_flag.get(); }
 private:
  std::shared_ptr<std::atomic<bool>> m_flag;
};

/// Thrown by a service when its token was cancelled; what finished is kept on disk.
struct Cancelled {};

}  // namespace bulkshift::assess
