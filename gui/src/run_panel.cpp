#include "run_panel.hpp"

#include <QPushButton>
#include <QWidget>

#include "views.hpp"

namespace bulkshift::gui {

void RunPanel::create(QWidget* page, const QString& cancelTip, const QString& warningsName, int stageWidth) {
  m_cancel = new QPushButton(QObject::tr("Cancel"), page);
  m_cancel->setEnabled(false);
  m_cancel->setToolTip(cancelTip);
  m_progress = new QProgressBar(page);
  m_progress->setRange(0, 1000);
  m_progress->setValue(0);
  m_progress->setFormat(QStringLiteral("%p%"));
  m_stage = new QLabel(page);
  if (stageWidth > 0) m_stage->setMinimumWidth(stageWidth);
  m_status = new QLabel(page);
  m_status->setWordWrap(true);
  m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
  if (!warningsName.isEmpty()) {
    m_warnings = new WarningBox(page);
    m_warnings->setObjectName(warningsName);
  }
}

assess::CancelToken RunPanel::begin(const QString& status) {
  m_token = assess::CancelToken();
  m_running = true;
  m_cancel->setEnabled(true);
  m_progress->setValue(0);
  m_progress->setFormat(QStringLiteral("%p%"));
  m_timeLeft.reset();
  m_clock.start();
  m_stage->setText(QObject::tr("starting"));
  if (m_warnings) m_warnings->clearWarnings();
  setStatus(status);
  return m_token;
}

void RunPanel::cancel() {
  if (!m_running) return;
  m_token.cancel();
  m_stage->setText(QObject::tr("cancelling"));
}

void RunPanel::showProgress(int value) {
  m_progress->setValue(value);
  if (!m_running) return;
  const auto left = m_timeLeft.update(value / 1000.0, static_cast<double>(m_clock.elapsed()) / 1000.0);
  m_progress->setFormat(left && value < 1000 ? QStringLiteral("%p% - ") + QString::fromStdString(assess::timeLeftText(*left))
                                             : QStringLiteral("%p%"));
}

void RunPanel::end(const QString& stage) {
  m_running = false;
  m_progress->setFormat(QStringLiteral("%p%"));
  m_cancel->setEnabled(false);
  m_stage->setText(stage);
}

void RunPanel::failed(const QString& error) {
  end(QObject::tr("failed"));
  setStatus(error, true);
}

void RunPanel::cancelled(const QString& status) {
  end(QObject::tr("cancelled"));
  setStatus(status);
}

void RunPanel::done(const QString& status, const QString& stage) {
  end(stage.isEmpty() ? QObject::tr("done") : stage);
  m_progress->setValue(1000);
  setStatus(status);
}

void RunPanel::clearProgress() {
  m_progress->setValue(0);
  m_stage->clear();
}

void RunPanel::setStatus(const QString& text, bool error) { showStatus(m_status, text, error); }

QString RunPanel::statusEnd() const { return (m_warnings ? m_warnings->statusSuffix() : QString()) + QStringLiteral("."); }

}  // namespace bulkshift::gui
