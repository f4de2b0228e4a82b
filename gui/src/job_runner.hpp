#pragma once
// Long runs off the GUI thread (style.md section 4): QtConcurrent::run with a QPromise, a
// QFutureWatcher on the GUI side, and PromiseProgress, the adapter from assess's pure-C++
// ProgressSink/CancelToken to the promise. Throttling happens here, in the runner.
#include <QElapsedTimer>
#include <QFuture>
#include <QPromise>
#include <QString>
#include <QStringList>

#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bulkshift/assess/assessment.hpp"
#include "bulkshift/assess/progress.hpp"
#include "bulkshift/assess/roll.hpp"
#include "bulkshift/assess/tilt.hpp"

namespace bulkshift::gui {

/// What a job hands back, intermediate or final: a value, or why there is none.
template <class T>
struct JobOutcome {
  T value{};
  bool hasValue = false;
  bool cancelled = false;
  bool final = false;
  QString error;  ///< the CLI's diagnostic lines ("file: /pointer: message") or the run error
  /// The warnings the service gave its ProgressSink so far ("path: message", each once, in
  /// order): also on a cancelled or failed run, which may have no value.
  QStringList warnings;
};

/// Called on a worker thread with each new warning of a run (ProgressSink::warning).
using WarningFn = std::function<void(const QString&)>;

/// The strings of a result's `warnings` field.
QStringList toQStringList(const std::vector<std::string>& v);

/// Progress in 0..1000 and the stage text, at most every 40 ms (and always the last);
/// a cancelled future sets the token, so the service stops at its next check. Warnings are
/// kept (identical ones once; the services may warn from several threads) for the outcomes
/// and each new one is passed to `onWarning` at once.
template <class T>
class PromiseProgress final : public assess::ProgressSink {
 public:
  PromiseProgress(QPromise<T>& promise, assess::CancelToken token, WarningFn onWarning = {})
      : m_promise(promise), m_token(std::move(token)), m_onWarning(std::move(onWarning)) {
    m_clock.start();
  }
  void progress(double fraction, std::string_view stage) override {
    if (m_promise.isCanceled()) m_token.cancel();
    if (fraction < 1.0 && m_sent && m_clock.elapsed() < 40) return;
    m_sent = true;
    m_clock.restart();
    const int v = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 1000.0 + 0.5);
    m_promise.setProgressValueAndText(v, QString::fromUtf8(stage.data(), static_cast<int>(stage.size())));
  }
  void warning(std::string_view w) override {
    const QString text = QString::fromUtf8(w.data(), static_cast<qsizetype>(w.size()));
    {
      const std::lock_guard<std::mutex> lock(m_mutex);
      if (m_warnings.contains(text)) return;
      m_warnings.push_back(text);
    }
    if (m_onWarning) m_onWarning(text);
  }
  QStringList warnings() const {
    const std::lock_guard<std::mutex> lock(m_mutex);
    return m_warnings;
  }

 private:
  QPromise<T>& m_promise;
  assess::CancelToken m_token;
  WarningFn m_onWarning;
  QElapsedTimer m_clock;
  bool m_sent = false;
  mutable std::mutex m_mutex;
  QStringList m_warnings;
};

/// The observers of the live views (assess::TiltObserver / RollObserver), called on the
/// worker threads (tilt seeds may run side by side), marshalled to `context`'s (the GUI)
/// thread by queued calls. The services throttle frames (frameInterval, 30 Hz); here a frame
/// is also dropped while two are still waiting to be drawn, so a slow display never queues
/// up work. Samples are never dropped. The context must outlive the run (the pages cancel
/// and wait for their run before they go).
class TiltLive final : public assess::TiltObserver {
 public:
  using SampleFn = std::function<void(std::size_t seedIndex, const assess::TiltSample&)>;
  using FrameFn = std::function<void(std::size_t seedIndex, std::shared_ptr<const assess::TiltSnapshot>)>;
  TiltLive(QObject* context, SampleFn onSample, FrameFn onFrame);
  void sample(std::size_t seedIndex, const assess::TiltSample& s) override;
  void frame(std::size_t seedIndex, double angle, const assess::TiltSnapshot& f) override;

 private:
  QObject* m_context;
  SampleFn m_onSample;
  FrameFn m_onFrame;
  std::shared_ptr<std::atomic<int>> m_pending = std::make_shared<std::atomic<int>>(0);
};

class RollLive final : public assess::RollObserver {
 public:
  using SampleFn = std::function<void(double t, double phi, core::Vec2 cargoCom)>;
  using FrameFn = std::function<void(std::shared_ptr<const assess::RollFrame>)>;
  RollLive(QObject* context, SampleFn onSample, FrameFn onFrame);
  void sample(double t, double phi, const assess::RollSample& s) override;
  void frame(double phi, const assess::RollFrame& f) override;

 private:
  QObject* m_context;
  SampleFn m_onSample;
  FrameFn m_onFrame;
  std::shared_ptr<std::atomic<int>> m_pending = std::make_shared<std::atomic<int>>(0);
};

using TiltOutcome = JobOutcome<assess::TiltResult>;
using RollOutcome = JobOutcome<assess::RollResult>;

// Each start* passes every new warning of the run to `onWarning` (on the worker thread: use
// WarningBox::liveSink) as it comes, and every outcome carries the warnings so far.

/// runTiltBySeed in the global thread pool: one outcome per finished seed, then the final one
/// (final = true; cancelled if the token or the future was cancelled).
QFuture<TiltOutcome> startTilt(assess::TiltRequest req, assess::CancelToken token, WarningFn onWarning = {});
/// runRoll in the global thread pool: one final outcome.
QFuture<RollOutcome> startRoll(assess::RollRequest req, assess::CancelToken token, WarningFn onWarning = {});

using AssessOutcome = JobOutcome<assess::AssessmentResult>;
/// runAssessment in the global thread pool: one final outcome.
QFuture<AssessOutcome> startAssessment(assess::AssessmentRequest req, assess::CancelToken token, WarningFn onWarning = {});

using SweepOutcome = JobOutcome<assess::SweepResult>;
/// runSweep in the global thread pool: one final outcome (cancelled: the finished cases stay
/// in the sweep folder and a rerun resumes them).
QFuture<SweepOutcome> startSweep(assess::SweepRequest req, assess::CancelToken token, WarningFn onWarning = {});

/// The tilt angle (rad) in a stage label "seed k/n step 12.5 deg" / "... tilt 12.5 deg".
std::optional<double> stageAngle(const QString& stage);

}  // namespace bulkshift::gui
