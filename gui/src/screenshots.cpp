#include "screenshots.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QThread>

#include <cstdio>

#include "condition_page.hpp"
#include "main_window.hpp"
#include "roll_page.hpp"
#include "tilt_page.hpp"

namespace bulkshift::gui {

bool waitFor(const std::function<bool()>& done, int timeoutMs) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > timeoutMs) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    QThread::msleep(10);
  }
  QCoreApplication::processEvents();
  return true;
}

int screenshotTour(MainWindow& w, const QString& dir, const QString& sourceDir) {
  QDir().mkpath(dir);
  w.setUnsavedPrompt([] { return QMessageBox::Discard; });
  w.setErrorSink([](const QString& e) { std::fprintf(stderr, "bulkshift-gui: %s\n", qPrintable(e)); });
  w.resize(1280, 820);
  w.show();
  auto grab = [&](const QString& name) {
    QCoreApplication::processEvents();
    const QString path = QDir(dir).filePath(name + QStringLiteral(".png"));
    if (!w.grab().save(path)) {
      std::fprintf(stderr, "bulkshift-gui: cannot write %s\n", qPrintable(path));
      return false;
    }
    std::printf("%s\n", qPrintable(path));
    return true;
  };
  QString error;
  if (!w.openFile(QDir(sourceDir).filePath(QStringLiteral("examples/quick-tilt.json")), &error)) {
    std::fprintf(stderr, "bulkshift-gui: %s\n", qPrintable(error));
    return 1;
  }
  w.showPage(MainWindow::Condition);
  bool ok = grab(QStringLiteral("01-condition"));
  // an inline error, as the CLI reports it
  w.conditionPage()->edit("/material/friction", QStringLiteral("-0.2"));
  ok = grab(QStringLiteral("02-condition-error")) && ok;
  w.conditionPage()->edit("/material/friction", QStringLiteral("0.5"));
  // a short tilt: one seed, tilted to 30 degrees (docs/gui.md)
  w.showPage(MainWindow::Tilt);
  if (!w.tiltPage()->run({QStringLiteral("/tilt/seeds=2")}, &error)) {
    std::fprintf(stderr, "bulkshift-gui: %s\n", qPrintable(error));
    return 1;
  }
  waitFor([&] { return !w.tiltPage()->isRunning() || w.tiltPage()->progressValue() > 700; }, 600000);
  ok = grab(QStringLiteral("03-tilt-running")) && ok;
  waitFor([&] { return !w.tiltPage()->isRunning(); }, 900000);
  ok = grab(QStringLiteral("04-tilt-done")) && ok;
  w.showPage(MainWindow::Report);
  ok = grab(QStringLiteral("05-report-tilt")) && ok;
  // the roll page: the seed's barge, frozen cargo, 20 s
  if (!w.openFile(QDir(sourceDir).filePath(QStringLiteral("examples/paper-barge/roll.json")), &error)) {
    std::fprintf(stderr, "bulkshift-gui: %s\n", qPrintable(error));
    return 1;
  }
  w.showPage(MainWindow::Condition);
  ok = grab(QStringLiteral("06-condition-roll")) && ok;
  w.showPage(MainWindow::Roll);
  if (!w.rollPage()->run(assess::CargoMode::Frozen, {QStringLiteral("/roll/duration_s=20")}, &error)) {
    std::fprintf(stderr, "bulkshift-gui: %s\n", qPrintable(error));
    return 1;
  }
  waitFor([&] { return !w.rollPage()->isRunning(); }, 600000);
  ok = grab(QStringLiteral("07-roll")) && ok;
  w.showPage(MainWindow::Sweep);
  ok = grab(QStringLiteral("08-sweep")) && ok;
  w.showPage(MainWindow::Report);
  ok = grab(QStringLiteral("09-report-roll")) && ok;
  return ok ? 0 : 1;
}

}  // namespace bulkshift::gui
