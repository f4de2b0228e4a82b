#pragma once
/// \file signals.hpp
/// SIGINT/SIGTERM -> assess::CancelToken::cancel() while a run is in progress. The first
/// signal asks the run to stop (it keeps what finished on disk); a second one ends the
/// process at once with the default action.
#include <csignal>

#include "bulkshift/assess/progress.hpp"

namespace bulkshift::cli {

/// Installs the handlers for its lifetime (one at a time) and restores the previous ones.
class SignalCancel {
 public:
  explicit SignalCancel(const assess::CancelToken& token);
  ~SignalCancel();
  SignalCancel(const SignalCancel&) = delete;
  SignalCancel& operator=(const SignalCancel&) = delete;

 private:
  assess::CancelToken m_token;  ///< keeps the flag alive while the handler may touch it
  struct sigaction m_oldInt {}, m_oldTerm {};
};

}  // namespace bulkshift::cli
