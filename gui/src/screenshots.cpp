#include "screenshots.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QThread>

#include <cstdio>

#include "condition_page.hpp"
#include "main_window.hpp"
#include "report_page.hpp"
#include "roll_page.hpp"
#include "sweep_page.hpp"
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
  // live: the running seed's particles and CoM curve (observer frames and samples)
  waitFor([&] { return !w.tiltPage()->isRunning() || (w.tiltPage()->progressValue() > 700 && w.tiltPage()->liveFrames() > 0); },
          600000);
  ok = grab(QStringLiteral("03-tilt-live")) && ok;
  waitFor([&] { return !w.tiltPage()->isRunning(); }, 900000);
  ok = grab(QStringLiteral("04-tilt-done")) && ok;
  w.showPage(MainWindow::Report);
  ok = grab(QStringLiteral("05-report-tilt")) && ok;
  // the roll page: the seed's barge, frozen cargo, 20 s, grabbed while it runs and done
  if (!w.openFile(QDir(sourceDir).filePath(QStringLiteral("examples/paper-barge/roll.json")), &error)) {
    std::fprintf(stderr, "bulkshift-gui: %s\n", qPrintable(error));
    return 1;
  }
  w.showPage(MainWindow::Condition);
  ok = grab(QStringLiteral("06-condition-roll")) && ok;
  w.showPage(MainWindow::Roll);
  // granular first, coarse grains for a quick pour (the live hold with its moving cargo)
  if (!w.rollPage()->run(assess::CargoMode::Granular,
                         {QStringLiteral("/roll/duration_s=1.5"), QStringLiteral("/particles/size/d_min_m=0.009"),
                          QStringLiteral("/particles/size/d_max_m=0.011")},
                         &error)) {
    std::fprintf(stderr, "bulkshift-gui: %s\n", qPrintable(error));
    return 1;
  }
  waitFor([&] { return !w.rollPage()->isRunning() || w.rollPage()->liveSamples() > 60; }, 900000);
  ok = grab(QStringLiteral("07-roll-granular-live")) && ok;
  waitFor([&] { return !w.rollPage()->isRunning(); }, 900000);
  if (!w.rollPage()->run(assess::CargoMode::Frozen, {QStringLiteral("/roll/duration_s=20")}, &error)) {
    std::fprintf(stderr, "bulkshift-gui: %s\n", qPrintable(error));
    return 1;
  }
  waitFor([&] { return !w.rollPage()->isRunning(); }, 600000);
  ok = grab(QStringLiteral("08-roll")) && ok;
  // a frozen-cargo sweep over w with A_crit(w)
  w.showPage(MainWindow::Sweep);
  const QString sweepDir = QDir(QDir::tempPath()).filePath(QStringLiteral("bulkshift-gui-tour-sweep"));
  QDir(sweepDir).removeRecursively();
  w.sweepPage()->setGrid(QStringLiteral("3.6:5.2:0.2"), QStringLiteral("0.005,0.01"), true, false, 20.0, true);
  w.sweepPage()->setOutDir(sweepDir);
  if (!w.sweepPage()->run(&error)) {
    std::fprintf(stderr, "bulkshift-gui: %s\n", qPrintable(error));
    return 1;
  }
  waitFor([&] { return !w.sweepPage()->isRunning(); }, 900000);
  ok = grab(QStringLiteral("09-sweep")) && ok;
  w.showPage(MainWindow::Report);
  ok = grab(QStringLiteral("10-report-roll")) && ok;
  // a loading condition assessed: the report with its findings
  if (!w.openFile(QDir(sourceDir).filePath(QStringLiteral("examples/conditions/default.json")), &error)) {
    std::fprintf(stderr, "bulkshift-gui: %s\n", qPrintable(error));
    return 1;
  }
  w.showPage(MainWindow::Condition);
  ok = grab(QStringLiteral("11-condition-loading")) && ok;
  w.showPage(MainWindow::Report);
  w.reportPage()->setSimulate(QStringLiteral("none"));
  if (!w.reportPage()->runAssessment(&error)) {
    std::fprintf(stderr, "bulkshift-gui: %s\n", qPrintable(error));
    return 1;
  }
  waitFor([&] { return !w.reportPage()->isRunning(); }, 600000);
  ok = grab(QStringLiteral("12-report-assessment")) && ok;
  QDir(sweepDir).removeRecursively();
  return ok ? 0 : 1;
}

}  // namespace bulkshift::gui
