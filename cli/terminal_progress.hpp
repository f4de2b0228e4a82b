#pragma once
/// \file terminal_progress.hpp
/// The CLI's progress sink: on a terminal, one line on stderr updated in place with \r at
/// most 5 times a second and ended with a newline by finish(); when stderr is not a
/// terminal (a log file, a pipe), a plain line when the stage changes and every 10 s. The
/// line ends with the seconds since the start and, once it can be told, the time left
/// (assess::TimeLeft): "bulkshift: roll 42.0% (310 s, about 7 min left)".
#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>

#include "bulkshift/assess/progress.hpp"

namespace bulkshift::cli {

class TerminalProgress final : public assess::ProgressSink {
 public:
  explicit TerminalProgress(std::FILE* out = stderr);
  ~TerminalProgress() override;
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  void progress(double fraction, std::string_view stage) override;
  /// Prints "bulkshift: warning: ..." on its own line (ending any progress line first).
  void warning(std::string_view message) override;
  /// Shows the last state and ends the line (idempotent; the destructor calls it).
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  void render();
  std::FILE* m_out;
  bool m_tty = false;
  bool m_open = false;       ///< a line is on screen without its newline
  std::size_t m_width = 0;   ///< length of the line on screen
  double m_fraction = 0.0;
  std::string m_stage, m_shownStage;
  bool m_pending = false;    ///< an update not yet shown
  assess::TimeLeft m_timeLeft;
  std::optional<double> m_left;  ///< s, the last estimate
  Clock::time_point m_start, m_lastShown;
};

}  // namespace bulkshift::cli
