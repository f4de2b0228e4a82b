#include "job_runner.hpp"

#include <QRegularExpression>
#include <QtConcurrent/QtConcurrent>

#include <exception>

#include "bulkshift/assess/tilt_session.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/core/vec.hpp"

namespace bulkshift::gui {

namespace {
template <class T>
void fail(QPromise<JobOutcome<T>>& promise, const QString& message) {
  JobOutcome<T> o;
  o.final = true;
  o.error = message;
  promise.addResult(std::move(o));
}
}  // namespace

QFuture<TiltOutcome> startTilt(assess::TiltRequest req, assess::CancelToken token) {
  return QtConcurrent::run([req = std::move(req), token](QPromise<TiltOutcome>& promise) {
    promise.setProgressRange(0, 1000);
    PromiseProgress<TiltOutcome> progress(promise, token);
    try {
      bool cancelled = false;
      auto r = assess::runTiltBySeed(
          req, progress, token,
          [&](const assess::TiltResult& soFar) {
            TiltOutcome o;
            o.value = soFar;
            o.hasValue = true;
            promise.addResult(std::move(o));
          },
          &cancelled);
      TiltOutcome o;
      o.value = std::move(r);
      o.hasValue = true;
      o.cancelled = cancelled;
      o.final = true;
      promise.addResult(std::move(o));
    } catch (const core::InputError& e) {
      fail(promise, QString::fromStdString(e.diagnostics().str()));
    } catch (const std::exception& e) {
      fail(promise, QStringLiteral("the run failed: ") + QString::fromStdString(e.what()));
    }
  });
}

QFuture<RollOutcome> startRoll(assess::RollRequest req, assess::CancelToken token) {
  return QtConcurrent::run([req = std::move(req), token](QPromise<RollOutcome>& promise) {
    promise.setProgressRange(0, 1000);
    PromiseProgress<RollOutcome> progress(promise, token);
    try {
      RollOutcome o;
      o.value = assess::runRoll(req, progress, token);
      o.hasValue = true;
      o.final = true;
      promise.addResult(std::move(o));
    } catch (const assess::Cancelled&) {
      RollOutcome o;
      o.cancelled = true;
      o.final = true;
      promise.addResult(std::move(o));
    } catch (const core::InputError& e) {
      fail(promise, QString::fromStdString(e.diagnostics().str()));
    } catch (const std::exception& e) {
      fail(promise, QStringLiteral("the run failed: ") + QString::fromStdString(e.what()));
    }
  });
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
