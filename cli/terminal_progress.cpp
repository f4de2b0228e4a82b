#include "terminal_progress.hpp"

#include <algorithm>
#include <cmath>

#include <unistd.h>

namespace bulkshift::cli {

namespace {
constexpr auto kTtyInterval = std::chrono::milliseconds(200);  // at most 5 updates a second
constexpr auto kLogInterval = std::chrono::seconds(10);
}  // namespace

TerminalProgress::TerminalProgress(std::FILE* out)
    : m_out(out), m_tty(isatty(fileno(out)) != 0), m_start(Clock::now()), m_lastShown(m_start - kLogInterval) {}

TerminalProgress::~TerminalProgress() { finish(); }

void TerminalProgress::progress(double fraction, std::string_view stage) {
  m_fraction = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
  m_stage.assign(stage);
  m_pending = true;
  const auto now = Clock::now();
  m_left = m_timeLeft.update(m_fraction, std::chrono::duration<double>(now - m_start).count());
  if (m_tty) {
    if (now - m_lastShown >= kTtyInterval) render();
  } else if (m_stage != m_shownStage || now - m_lastShown >= kLogInterval) {
    render();
  }
}

void TerminalProgress::render() {
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - m_start).count();
  char buf[320];
  const std::string left = m_left && m_fraction < 1.0 ? ", " + assess::timeLeftText(*m_left) : std::string();
  const int n = std::snprintf(buf, sizeof buf, "bulkshift: %s %5.1f%% (%.0f s%s)", m_stage.empty() ? "run" : m_stage.c_str(),
                              100.0 * m_fraction, elapsed, left.c_str());
  const std::size_t len = n > 0 ? std::min<std::size_t>(static_cast<std::size_t>(n), sizeof buf - 1) : 0;
  if (m_tty) {
    // Pad with spaces so that a shorter line wipes out the end of the previous one.
    std::fprintf(m_out, "\r%s%*s", buf, static_cast<int>(m_width > len ? m_width - len : 0), "");
    m_width = len;
    m_open = true;
  } else {
    std::fprintf(m_out, "%s\n", buf);
  }
  std::fflush(m_out);
  m_shownStage = m_stage;
  m_lastShown = now;
  m_pending = false;
}

void TerminalProgress::finish() {
  if (m_tty && m_pending && m_open) render();
  if (m_open) {
    std::fputc('\n', m_out);
    std::fflush(m_out);
  }
  m_open = false;
  m_pending = false;
}

void TerminalProgress::warning(std::string_view message) {
  if (m_open) {
    std::fputc('\n', m_out);
    m_open = false;
    m_width = 0;
  }
  std::fprintf(m_out, "bulkshift: warning: %.*s\n", static_cast<int>(message.size()), message.data());
  std::fflush(m_out);
}

}  // namespace bulkshift::cli
