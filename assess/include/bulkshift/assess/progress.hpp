#pragma once
/// \file progress.hpp
/// Progress and cancellation shared by both front ends: the CLI prints a line on stderr
/// and maps SIGINT to the token; the GUI maps a progress bar and a Cancel button.
#include <atomic>
#include <memory>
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
