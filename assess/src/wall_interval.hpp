#pragma once
/// \file wall_interval.hpp
/// Private helper of assess's sources: the wall clock of periodic checkpoints.
#include <algorithm>
#include <chrono>

namespace bulkshift::assess::detail {

/// The wall clock of periodic checkpoints: due once `seconds` have passed since the start or
/// since it was last due (0 or less: due at every check).
class WallInterval {
 public:
  explicit WallInterval(double seconds)
      : every_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(std::max(0.0, seconds)))),
        next_(std::chrono::steady_clock::now() + every_) {}
  /// True when due, and then the next interval starts now.
  bool due() {
    const auto now = std::chrono::steady_clock::now();
    if (now < next_) return false;
    next_ = now + every_;
    return true;
  }

 private:
  std::chrono::steady_clock::duration every_;
  std::chrono::steady_clock::time_point next_;
};

}  // namespace bulkshift::assess::detail
