#include "job_runner.hpp"

#include <QRegularExpression>
#include <QtConcurrent/QtConcurrent>

#include <exception>

#include "bulkshift/assess/tilt_session.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/core/vec.hpp"
#include "bulkshift/rules/problems.hpp"

namespace bulkshift::gui {

QStringList toQStringList(const std::vector<std::string>& v) {
  QStringList out;
  out.reserve(static_cast<qsizetype>(v.size()));
  for (const auto& s : v) out << QString::fromStdString(s);
  return out;
}

namespace {
template <class T>
void fail(QPromise<JobOutcome<T>>& promise, const PromiseProgress<JobOutcome<T>>& progress, const QString& message) {
  JobOutcome<T> o;
  o.final = true;
  o.error = message;
  o.warnings = progress.warnings();
  promise.addResult(std::move(o));
}
}  // namespace

QFuture<TiltOutcome> startTilt(assess::TiltRequest req, assess::CancelToken token, WarningFn onWarning) {
  return QtConcurrent::run([req = std::move(req), token, onWarning = std::move(onWarning)](QPromise<TiltOutcome>& promise) {
    promise.setProgressRange(0, 1000);
    PromiseProgress<TiltOutcome> progress(promise, token, onWarning);
    try {
      bool cancelled = false;
      auto r = assess::runTiltBySeed(
          req, progress, token,
          [&](const assess::TiltResult& soFar) {
            TiltOutcome o;
            o.value = soFar;
            o.hasValue = true;
            o.warnings = progress.warnings();
            promise.addResult(std::move(o));
          },
          &cancelled);
      TiltOutcome o;
      o.value = std::move(r);
      o.hasValue = true;
      o.cancelled = cancelled;
      o.final = true;
      o.warnings = progress.warnings();
      promise.addResult(std::move(o));
    } catch (const core::InputError& e) {
      fail(promise, progress, QString::fromStdString(e.diagnostics().str()));
    } catch (const std::exception& e) {
      fail(promise, progress, QStringLiteral("the run failed: ") + QString::fromStdString(e.what()));
    }
  });
}

namespace {
/// A service run off the GUI thread: its result, "cancelled", or its error text (the
/// diagnostics of bad input, a rule file's own lines, or `failed` and the exception's text).
template <class Outcome, class Request, class Run>
QFuture<Outcome> startService(Request req, assess::CancelToken token, WarningFn onWarning, QString failed, Run run) {
  return QtConcurrent::run([req = std::move(req), token, onWarning = std::move(onWarning), failed = std::move(failed),
                            run](QPromise<Outcome>& promise) {
    promise.setProgressRange(0, 1000);
    PromiseProgress<Outcome> progress(promise, token, onWarning);
    try {
      Outcome o;
      o.value = run(req, progress, token);
      o.hasValue = true;
      o.final = true;
      o.warnings = progress.warnings();
      promise.addResult(std::move(o));
    } catch (const assess::Cancelled&) {
      Outcome o;
      o.cancelled = true;
      o.final = true;
      o.warnings = progress.warnings();
      promise.addResult(std::move(o));
    } catch (const core::InputError& e) {
      fail(promise, progress, QString::fromStdString(e.diagnostics().str()));
    } catch (const rules::CatalogueError& e) {
      fail(promise, progress, QString::fromStdString(e.what()));  // the rule files' own lines, as the CLI prints them
    } catch (const std::exception& e) {
      fail(promise, progress, failed + QString::fromStdString(e.what()));
    }
  });
}
}  // namespace

QFuture<RollOutcome> startRoll(assess::RollRequest req, assess::CancelToken token, WarningFn onWarning) {
  return startService<RollOutcome>(std::move(req), std::move(token), std::move(onWarning),
                                   QStringLiteral("the run failed: "),
                                   [](const auto& q, auto& p, const auto& t) { return assess::runRoll(q, p, t); });
}

namespace {
/// Hands a live frame to the GUI thread unless two are still waiting to be drawn there: a
/// frame that comes while two wait is dropped, so the worker never queues frames faster than
/// the GUI draws them.
template <class Draw>
void postFrame(QObject* context, const std::shared_ptr<std::atomic<int>>& pending, Draw draw) {
  if (pending->load() >= 2) return;
  ++*pending;
  QMetaObject::invokeMethod(
      context,
      [pending, draw = std::move(draw)] {
        --*pending;
        draw();
      },
      Qt::QueuedConnection);
}
}  // namespace

TiltLive::TiltLive(QObject* context, SampleFn onSample, FrameFn onFrame)
    : m_context(context), m_onSample(std::move(onSample)), m_onFrame(std::move(onFrame)) {}

void TiltLive::sample(std::size_t seedIndex, const assess::TiltSample& s) {
  QMetaObject::invokeMethod(m_context, [f = m_onSample, seedIndex, s] { f(seedIndex, s); }, Qt::QueuedConnection);
}

void TiltLive::frame(std::size_t seedIndex, double, const assess::TiltSnapshot& snap) {
  postFrame(m_context, m_pending, [f = m_onFrame, seedIndex, shared = std::make_shared<const assess::TiltSnapshot>(snap)] {
    f(seedIndex, shared);
  });
}

RollLive::RollLive(QObject* context, SampleFn onSample, FrameFn onFrame)
    : m_context(context), m_onSample(std::move(onSample)), m_onFrame(std::move(onFrame)) {}

void RollLive::sample(double t, double phi, const assess::RollSample& s) {
  QMetaObject::invokeMethod(m_context, [f = m_onSample, t, phi, com = s.cargoCom] { f(t, phi, com); }, Qt::QueuedConnection);
}

void RollLive::frame(double, const assess::RollFrame& fr) {
  postFrame(m_context, m_pending, [f = m_onFrame, shared = std::make_shared<const assess::RollFrame>(fr)] { f(shared); });
}

QFuture<AssessOutcome> startAssessment(assess::AssessmentRequest req, assess::CancelToken token, WarningFn onWarning) {
  return startService<AssessOutcome>(std::move(req), std::move(token), std::move(onWarning),
                                     QStringLiteral("the assessment failed: "),
                                     [](const auto& q, auto& p, const auto& t) { return assess::runAssessment(q, p, t); });
}

QFuture<SweepOutcome> startSweep(assess::SweepRequest req, assess::CancelToken token, WarningFn onWarning) {
  return startService<SweepOutcome>(std::move(req), std::move(token), std::move(onWarning),
                                    QStringLiteral("the run failed: "),
                                    [](const auto& q, auto& p, const auto& t) { return assess::runSweep(q, p, t); });
}

std::optional<double> stageAngle(const QString& stage) {
  static const QRegularExpression re(QStringLiteral("(?:step|tilt) (-?[0-9.]+) deg"));
  const auto m = re.match(stage);
  if (!m.hasMatch()) return std::nullopt;
  bool ok = false;
  const double d = m.captured(1).toDouble(&ok);
  return ok ? std::optional<double>(d * core::kDegToRad) : std::nullopt;
}

}  // namespace bulkshift::gui
