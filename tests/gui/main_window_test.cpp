// bulkshift-gui: QTest of the window over the real assess services (QT_QPA_PLATFORM=offscreen):
// open an example, edit a field and see its validation, a malformed file changes nothing,
// a short tilt shows progress and a result while the window keeps repainting, cancel stops
// a run within 1 s, the results persist with the project, the report exports, a run's
// warnings are shown (each once) and a clean run shows none, and every page ends a run the
// same way (stage, bar, Cancel).
#include <QElapsedTimer>
#include <QFile>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <nlohmann/json.hpp>

#include "condition_page.hpp"
#include "main_window.hpp"
#include "project.hpp"
#include "report_page.hpp"
#include "roll_page.hpp"
#include "sweep_page.hpp"
#include "tilt_page.hpp"
#include "views.hpp"

using namespace bulkshift::gui;

namespace {
QString example(const char* rel) { return QStringLiteral(BULKSHIFT_SOURCE_DIR "/examples/") + QString::fromLatin1(rel); }
// One seed, tilted to 12 degrees: the pour and a few steps (a couple of seconds).
const QStringList kShort{QStringLiteral("/tilt/seeds=1"), QStringLiteral("/tilt/max_angle_deg=12")};
// Continuous at 10 deg/s with the moved-speed floor off: a 0.5 deg window lasts 0.05 s, too
// short (assess::windowSpeedWarning, said by every seed); two seeds, tilted to 2 degrees.
const QStringList kWarned{QStringLiteral("/tilt/seeds=2"), QStringLiteral("/tilt/protocol=continuous"),
                          QStringLiteral("/tilt/rate_deg_per_s=10"), QStringLiteral("/tilt/criteria={\"moved_speed_sqrt_gd\": 0}"),
                          QStringLiteral("/tilt/max_angle_deg=2")};
const QString kWindowWarning = QStringLiteral("/tilt/sample_deg: at 10 deg/s a window of 0.5 deg lasts 0.05 s");
}  // namespace

class MainWindowTest final : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("bulkshift-test"));
    QCoreApplication::setApplicationName(QStringLiteral("bulkshift-gui-test"));
    w = std::make_unique<MainWindow>();
    w->setUnsavedPrompt([] { return QMessageBox::Discard; });
    w->setErrorSink([this](const QString& e) { errors << e; });
    w->show();
  }
  void cleanupTestCase() { w.reset(); }

  void opensAnExample() {
    QString error;
    QVERIFY2(w->openFile(example("quick-tilt.json"), &error), qPrintable(error));
    QCOMPARE(w->project().kind(), bulkshift::assess::DocumentKind::Tilt);
    QVERIFY(!w->project().isDirty());
    auto* friction = w->conditionPage()->editor("/material/friction");
    QVERIFY(friction);
    QCOMPARE(friction->text(), QStringLiteral("0.5"));
    QVERIFY(!friction->toolTip().isEmpty());
    QVERIFY(w->conditionPage()->fieldError("/material/friction").isEmpty());
    QVERIFY(!w->project().diagnostics().hasErrors());
    QVERIFY(w->recentFiles().contains(QFileInfo(example("quick-tilt.json")).absoluteFilePath()));
  }

  void editShowsTheCliDiagnosticNextToTheField() {
    QVERIFY(w->conditionPage()->edit("/material/friction", QStringLiteral("-0.2")));
    const QString err = w->conditionPage()->fieldError("/material/friction");
    // the CLI's line: "file: /pointer: expected ..., got -0.2"
    QVERIFY2(err.contains(QStringLiteral("quick-tilt.json: /material/friction: expected")),
             qPrintable(err + " | " + w->conditionPage()->diagnosticLines().join(" | ")));
    QVERIFY2(err.contains(QStringLiteral("-0.2")), qPrintable(err));
    QVERIFY(w->project().isDirty());
    QVERIFY(w->isWindowModified());
    QVERIFY(w->conditionPage()->diagnosticLines().join('\n').contains(QStringLiteral("/material/friction")));
    // a run refuses the bad case with the same message
    QString runError;
    QVERIFY(!w->tiltPage()->run(kShort, &runError));
    QVERIFY2(runError.contains(QStringLiteral("/material/friction")), qPrintable(runError));
    QVERIFY(w->conditionPage()->edit("/material/friction", QStringLiteral("0.5")));
    QVERIFY(w->conditionPage()->fieldError("/material/friction").isEmpty());
  }

  void malformedFileShowsAnErrorAndChangesNothing() {
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.json"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"schema\": \"bulkshift.case/1\", \"material\": ");
    f.close();
    const nlohmann::json before = w->project().document();
    const QString inputBefore = w->project().inputFile();
    const bool dirtyBefore = w->project().isDirty();
    QString error;
    QVERIFY(!w->openFile(bad, &error));
    QVERIFY2(error.contains(QStringLiteral("bad.json: invalid JSON at line 1")), qPrintable(error));
    QCOMPARE(w->project().document(), before);
    QCOMPARE(w->project().inputFile(), inputBefore);
    QCOMPARE(w->project().isDirty(), dirtyBefore);
    // valid JSON that is no bulkshift input: refused the same way
    const QString other = dir.filePath(QStringLiteral("other.json"));
    QFile g(other);
    QVERIFY(g.open(QIODevice::WriteOnly));
    g.write("{\"hello\": 1}");
    g.close();
    QVERIFY(!w->openFile(other, &error));
    QVERIFY2(error.contains(QStringLiteral("other.json: not a bulkshift")), qPrintable(error));
    QCOMPARE(w->project().document(), before);
    // a missing file
    QVERIFY(!w->openFile(dir.filePath(QStringLiteral("missing.json")), &error));
    QVERIFY2(error.contains(QStringLiteral("cannot open")), qPrintable(error));
    QCOMPARE(w->project().document(), before);
  }

  void shortTiltShowsProgressAndAResult() {
    QString error;
    QVERIFY2(w->openFile(example("quick-tilt.json"), &error), qPrintable(error));
    w->showPage(MainWindow::Tilt);
    TiltPage* page = w->tiltPage();
    QSignalSpy finished(page, &TiltPage::runFinished);
    // the GUI thread keeps running (and repainting) during the run
    int ticks = 0;
    QTimer timer;
    connect(&timer, &QTimer::timeout, this, [&] {
      ++ticks;
      page->repaint();
    });
    timer.start(20);
    int maxProgress = 0;
    QStringList stages;
    connect(page, &TiltPage::runningChanged, this, [](bool) {});
    QTimer probe;
    connect(&probe, &QTimer::timeout, this, [&] {
      maxProgress = std::max(maxProgress, page->progressValue());
      if (!stages.contains(page->stageText())) stages << page->stageText();
    });
    probe.start(10);
    QElapsedTimer clock;
    clock.start();
    QVERIFY2(page->run(kShort, &error), qPrintable(error));
    QVERIFY(page->isRunning());
    QVERIFY(finished.wait(240000));
    const auto elapsed = clock.elapsed();
    timer.stop();
    probe.stop();
    QCOMPARE(finished.at(0).at(0).toBool(), false);                   // not cancelled
    QVERIFY2(finished.at(0).at(1).toString().isEmpty(), qPrintable(finished.at(0).at(1).toString()));
    QCOMPARE(page->progressValue(), 1000);
    QVERIFY2(maxProgress > 0, "progress was reported");
    QVERIFY2(stages.join('|').contains(QStringLiteral("seed 1/1")), qPrintable(stages.join('|')));
    QVERIFY2(ticks > elapsed / 20 / 4, qPrintable(QStringLiteral("%1 ticks in %2 ms").arg(ticks).arg(elapsed)));
    QVERIFY(page->result().has_value());
    QCOMPARE(page->result()->seeds.size(), std::size_t{1});
    QVERIFY(!page->result()->seeds[0].curve.empty());
    // live: the observer handed every sample of the curve and some particle frames to the page
    QCOMPARE(page->liveSamples(), static_cast<int>(page->result()->seeds[0].curve.size()));
    QVERIFY2(page->liveFrames() > 0, "live particle frames were drawn");
    QCOMPARE(page->anglesTable()->rowCount(), 2);  // the seed and the mean
    QCOMPARE(page->anglesTable()->item(0, 0)->text(), QStringLiteral("1"));
    QVERIFY(w->project().results().contains("tilt"));
    QVERIFY(w->project().isDirty());
    // a clean run: no warnings, none on show
    QCOMPARE(page->statusText(), QStringLiteral("Done: 1 seed(s)."));
    QVERIFY2(page->warningsShown().isEmpty(), qPrintable(page->warningsShown().join(" | ")));
    auto* box = page->findChild<WarningBox*>(QStringLiteral("tiltWarnings"));
    QVERIFY(box);
    QVERIFY(!box->isVisible());
    QVERIFY(box->toPlainText().isEmpty());
  }

  void resultsPersistWithTheProject() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("quick.bsproj.json"));
    QString error;
    QVERIFY2(w->saveTo(path, &error), qPrintable(error));
    QVERIFY(!w->project().isDirty());
    const auto curve = w->tiltPage()->result()->seeds.at(0).curve;
    QVERIFY2(w->openFile(example("quick-tilt.json"), &error), qPrintable(error));
    QVERIFY(!w->tiltPage()->result().has_value());
    QVERIFY2(w->openFile(path, &error), qPrintable(error));
    QCOMPARE(w->project().kind(), bulkshift::assess::DocumentKind::Tilt);
    QVERIFY(w->tiltPage()->result().has_value());
    QCOMPARE(w->tiltPage()->result()->seeds.size(), std::size_t{1});
    QCOMPARE(w->tiltPage()->result()->seeds[0].curve.size(), curve.size());
    QCOMPARE(w->tiltPage()->anglesTable()->rowCount(), 2);
    // relative material references still resolve after the move into the project
    QVERIFY(!w->project().diagnostics().hasErrors());
  }

  void exportsTheReport() {
    QTemporaryDir dir;
    ReportPage* rep = w->reportPage();
    rep->refresh();
    QVERIFY(rep->previewText().contains(QStringLiteral("tilting-box test")));
    QString error;
    const QString html = dir.filePath(QStringLiteral("r.html")), pdf = dir.filePath(QStringLiteral("r.pdf")),
                  json = dir.filePath(QStringLiteral("r.json"));
    QVERIFY2(rep->exportHtml(html, &error), qPrintable(error));
    QVERIFY2(rep->exportJson(json, &error), qPrintable(error));
    QVERIFY2(rep->exportPdf(pdf, &error), qPrintable(error));
    QFile h(html);
    QVERIFY(h.open(QIODevice::ReadOnly));
    const QByteArray ht = h.readAll();
    QVERIFY(ht.contains("<svg"));
    QVERIFY(ht.contains("Critical angles"));
    QFile j(json);
    QVERIFY(j.open(QIODevice::ReadOnly));
    const auto doc = nlohmann::json::parse(j.readAll().toStdString());
    QCOMPARE(doc.value("schema_version", 0), 1);
    QFile p(pdf);
    QVERIFY(p.open(QIODevice::ReadOnly));
    QVERIFY(p.read(5) == "%PDF-");
    QVERIFY(p.size() > 10000);
  }

  void rollShowsTheHullAndHistoryLive() {
    QString error;
    QVERIFY2(w->openFile(example("paper-barge/roll.json"), &error), qPrintable(error));
    RollPage* page = w->rollPage();
    QSignalSpy finished(page, &RollPage::runFinished);
    QVERIFY2(page->run(bulkshift::assess::CargoMode::Frozen, {QStringLiteral("/roll/duration_s=2")}, &error), qPrintable(error));
    QVERIFY(finished.wait(120000));
    QVERIFY2(finished.at(0).at(1).toString().isEmpty(), qPrintable(finished.at(0).at(1).toString()));
    const auto& hist = w->project().results()["roll_frozen"]["history"]["t_s"];
    QCOMPARE(page->liveSamples(), static_cast<int>(hist.size()));  // every sample (2 s at 0.01 s: no thinning)
    QVERIFY(page->liveFrames() > 0);
    // granular: the particles in the hold, live (coarse grains, a few DEM steps)
    QVERIFY2(page->run(bulkshift::assess::CargoMode::Granular,
                       {QStringLiteral("/roll/duration_s=0.05"), QStringLiteral("/particles/size/d_min_m=0.011"),
                        QStringLiteral("/particles/size/d_max_m=0.013")},
                       &error),
             qPrintable(error));
    QVERIFY(finished.wait(240000));
    QVERIFY2(finished.at(1).at(1).toString().isEmpty(), qPrintable(finished.at(1).at(1).toString()));
    QVERIFY(page->liveSamples() > 0);
    QVERIFY(page->liveFrames() > 0);
    QVERIFY(w->project().results().contains("roll_granular"));
    // The cargo flow per half-cycle is in the granular result and in the table: 0.05 s holds
    // no complete half-cycle, so no onset ("-"); the frozen cargo has none either.
    const auto& flow = w->project().results()["roll_granular"]["cargo_flow"];
    QVERIFY(flow.is_object());
    QCOMPARE(flow.value("half_cycles", -1), 0);
    const QTableWidget* table = page->metricsTable();
    int row = -1;
    for (int k = 0; k < table->rowCount(); ++k)
      if (table->item(k, 0)->text() == QStringLiteral("cargo flows from a roll of (deg)")) row = k;
    QVERIFY(row >= 0);
    QCOMPARE(table->item(row, 1)->text(), QStringLiteral("-"));
    QCOMPARE(table->item(row, 2)->text(), QStringLiteral("-"));
  }

  void sweepRunsWithProgressAndShowsTheCurves() {
    SweepPage* page = w->sweepPage();
    QTemporaryDir dir;
    QString error;
    // bad input: the CLI's message
    page->setGrid(QStringLiteral("5:4:1"), QStringLiteral("0.01"), true, false, 5.0);
    QVERIFY(!page->run(&error));
    QVERIFY2(error.contains(QStringLiteral("--omega: expected LO:HI:STEP with HI >= LO and STEP > 0, got \"5:4:1\"")), qPrintable(error));
    page->setGrid(QStringLiteral("4.0,4.4"), QStringLiteral("0.01"), true, false, 5.0, true);
    page->setOutDir(dir.filePath(QStringLiteral("sweep")));
    QSignalSpy finished(page, &SweepPage::runFinished);
    int maxProgress = 0;
    QTimer probe;
    connect(&probe, &QTimer::timeout, this, [&] {
      if (auto* bar = page->findChild<QProgressBar*>()) maxProgress = std::max(maxProgress, bar->value());
    });
    probe.start(10);
    QVERIFY2(page->run(&error), qPrintable(error));
    QVERIFY(finished.wait(240000));
    probe.stop();
    QVERIFY2(finished.at(0).at(1).toString().isEmpty(), qPrintable(finished.at(0).at(1).toString()));
    QVERIFY(maxProgress > 0);
    QCOMPARE(page->rowCount(), 2);
    QVERIFY(page->hasResponsePlot());
    QVERIFY(page->hasCriticalPlot());
    QVERIFY(w->project().results().contains("sweep"));
    QVERIFY(QFile::exists(dir.filePath(QStringLiteral("sweep/sweep.csv"))));
  }

  // A sweep with fills per case shows its ensemble table (the cells of assess::ensembleTable,
  // as `bulkshift sweep --seeds N` prints them), read back with the project; a sweep without
  // fills hides it.
  void sweepShowsTheEnsemblesOfASweepWithFills() {
    QString error;
    QVERIFY2(w->openFile(example("paper-barge/roll.json"), &error), qPrintable(error));
    QTemporaryDir dir;
    const nlohmann::json ensemble = {{"cargo", "granular"},
                                     {"omega_rad_per_s", 4.3},
                                     {"amplitude_m", 0.01},
                                     {"fills", 5},
                                     {"finished", 4},
                                     {"capsized", 0},
                                     {"max_abs_roll_deg", {{"mean", 23.654}, {"ci95_half_width", 1.523}, {"max", 25.414}}},
                                     {"mean_roll_amplitude_deg", {{"mean", 20.43}, {"ci95_half_width", 1.17}}},
                                     {"roll_bias_deg", {{"mean", -0.834}, {"ci95_half_width", 2.336}}},
                                     {"cargo_com_shift_x_m", {{"mean", -0.0012}, {"ci95_half_width", 0.0034}}}};
    const QString path = dir.filePath(QStringLiteral("fills.bsproj.json"));
    w->project().setResult("sweep", {{"out_dir", dir.path().toStdString()},
                                     {"table", {{"cases", nlohmann::json::array()}, {"ensembles", {ensemble}}}}});
    QVERIFY2(w->saveTo(path, &error), qPrintable(error));
    QVERIFY2(w->openFile(path, &error), qPrintable(error));
    const QTableWidget* e = w->sweepPage()->ensembleTable();
    QVERIFY(e->isVisibleTo(w->sweepPage()));
    QCOMPARE(e->rowCount(), 1);
    QCOMPARE(e->item(0, 0)->text(), QStringLiteral("granular"));
    QCOMPARE(e->item(0, 1)->text(), QStringLiteral("4.3"));
    QCOMPARE(e->item(0, 3)->text(), QStringLiteral("4 of 5"));
    QCOMPARE(e->item(0, 4)->text(), QStringLiteral("23.65 +/- 1.52"));
    QCOMPARE(e->item(0, 5)->text(), QStringLiteral("25.41"));
    QCOMPARE(e->item(0, 6)->text(), QStringLiteral("20.43 +/- 1.17"));
    QCOMPARE(e->item(0, 7)->text(), QStringLiteral("-0.83 +/- 2.34"));
    QCOMPARE(e->item(0, 8)->text(), QStringLiteral("-1.20 +/- 3.40"));
    QCOMPARE(e->item(0, 9)->text(), QStringLiteral("0"));
    w->project().setResult("sweep", {{"out_dir", dir.path().toStdString()}, {"table", {{"cases", nlohmann::json::array()}}}});
    QVERIFY2(w->saveTo(path, &error), qPrintable(error));
    QVERIFY2(w->openFile(path, &error), qPrintable(error));
    QCOMPARE(w->sweepPage()->ensembleTable()->rowCount(), 0);
    QVERIFY(!w->sweepPage()->ensembleTable()->isVisibleTo(w->sweepPage()));
  }

  // "Table so far" (bulkshift sweep --tabulate): the finished cases of a larger grid and the
  // others pending, no case run, nothing kept as the project's sweep result.
  void sweepTableSoFarShowsFinishedAndPendingCases() {
    SweepPage* page = w->sweepPage();
    QTemporaryDir dir;
    QString error;
    page->setGrid(QStringLiteral("4.0,4.4"), QStringLiteral("0.01"), true, false, 5.0);
    page->setOutDir(dir.filePath(QStringLiteral("sweep")));
    QSignalSpy finished(page, &SweepPage::runFinished);
    QVERIFY2(page->run(&error), qPrintable(error));
    QVERIFY(finished.wait(240000));
    QCOMPARE(page->rowCount(), 2);
    const nlohmann::json kept = w->project().results()["sweep"];
    page->setGrid(QStringLiteral("4.0,4.2,4.4"), QStringLiteral("0.01"), true, false, 5.0);
    QVERIFY2(page->tabulate(&error), qPrintable(error));
    QVERIFY(finished.wait(240000));
    QVERIFY2(finished.at(1).at(1).toString().isEmpty(), qPrintable(finished.at(1).at(1).toString()));
    QCOMPARE(page->rowCount(), 3);
    QVERIFY2(page->statusText().contains(QStringLiteral("3 case(s), 2 finished, 1 pending (none run)")),
             qPrintable(page->statusText()));
    QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("sweep/cases/frozen_A0.01_w4.2"))));
    QCOMPARE(w->project().results()["sweep"], kept);
    QVERIFY(page->hasResponsePlot());
    // No cases folder: the CLI's refusal, as an error.
    page->setOutDir(dir.filePath(QStringLiteral("nowhere")));
    QVERIFY2(page->tabulate(&error), qPrintable(error));
    QVERIFY(finished.wait(240000));
    QVERIFY2(finished.at(2).at(1).toString().contains(QStringLiteral("nothing to tabulate")),
             qPrintable(finished.at(2).at(1).toString()));
  }

  void assessesTheLoadingConditionAndExports() {
    QString error;
    QVERIFY2(w->openFile(example("conditions/default.json"), &error), qPrintable(error));
    QCOMPARE(w->project().kind(), bulkshift::assess::DocumentKind::Condition);
    ReportPage* rep = w->reportPage();
    QSignalSpy finished(rep, &ReportPage::runFinished);
    rep->setSimulate(QStringLiteral("none"));
    QVERIFY2(rep->runAssessment(&error), qPrintable(error));
    QVERIFY(finished.wait(240000));
    QVERIFY2(finished.at(0).at(1).toString().isEmpty(), qPrintable(finished.at(0).at(1).toString()));
    QVERIFY(rep->isAssessment());
    QVERIFY(!rep->report().findings.empty());
    QVERIFY(rep->previewText().contains(QStringLiteral("Findings")));
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("a.pdf")), json = dir.filePath(QStringLiteral("a.json"));
    QVERIFY2(rep->exportPdf(pdf, &error), qPrintable(error));
    QVERIFY2(rep->exportJson(json, &error), qPrintable(error));
    QFile j(json);
    QVERIFY(j.open(QIODevice::ReadOnly));
    const auto doc = nlohmann::json::parse(j.readAll().toStdString());
    QCOMPARE(doc["findings"].size(), rep->report().findings.size());
    QFile p(pdf);
    QVERIFY(p.open(QIODevice::ReadOnly));
    QVERIFY(p.read(5) == "%PDF-");
    // bad input: the same message as bulkshift assess (tests/cli/exe_assess_test.cpp)
    QVERIFY(w->project().setValue("/holds/0/cargo/aor_method", "tilting_box", &error) || true);
    QVERIFY(w->project().setValue("/holds/0/fill", "{\"mass_t\": 50000}", &error) || true);
    const bool started = rep->runAssessment(&error);
    if (started) {
      QVERIFY(finished.wait(240000));
      error = finished.at(1).at(1).toString();
    }
    QVERIFY2(error.contains(QStringLiteral("/holds/0/fill/mass_t: expected at most the hold's volume")), qPrintable(error));
  }

  void tiltShowsTheRunsWarningsOnce() {
    QString error;
    QVERIFY2(w->openFile(example("quick-tilt.json"), &error), qPrintable(error));
    w->showPage(MainWindow::Tilt);
    TiltPage* page = w->tiltPage();
    auto* box = page->findChild<WarningBox*>(QStringLiteral("tiltWarnings"));
    QVERIFY(box);
    QVERIFY(!box->isVisible());
    QSignalSpy finished(page, &TiltPage::runFinished);
    QVERIFY2(page->run(kWarned, &error), qPrintable(error));
    // said before the pour, shown while the run goes on
    QTRY_VERIFY_WITH_TIMEOUT(!page->warningsShown().isEmpty(), 30000);
    QVERIFY(page->isRunning());
    QVERIFY(box->isVisible());
    // the second seed has said it again (and the first seed's result carries it): then stop
    QTRY_VERIFY_WITH_TIMEOUT(!page->isRunning() || page->stageText().startsWith(QStringLiteral("seed 2/2")), 120000);
    page->cancel();
    if (page->isRunning()) QVERIFY(finished.wait(60000));
    QCOMPARE(finished.count(), 1);
    QVERIFY2(finished.at(0).at(1).toString().isEmpty(), qPrintable(finished.at(0).at(1).toString()));
    QVERIFY(page->result().has_value());
    QVERIFY2(!page->result()->seeds.empty(), "the first seed finished");
    QVERIFY2(!page->result()->warnings.empty(), "the result keeps the warning");
    // once, in full, in the box beneath the status line; the status line counts it
    const QStringList shown = page->warningsShown();
    QCOMPARE(shown.size(), 1);
    QVERIFY2(shown[0].startsWith(kWindowWarning), qPrintable(shown[0]));
    QVERIFY2(shown[0].endsWith(QStringLiteral("(docs/tilting-test.md, \"Window and rate\")")), qPrintable(shown[0]));
    QCOMPARE(shown[0], QString::fromStdString(page->result()->warnings.at(0)));
    QVERIFY(box->isVisible());
    QVERIFY(box->isReadOnly());
    QCOMPARE(box->toPlainText(), QStringLiteral("warning: ") + shown[0]);
    QVERIFY2(page->statusText().endsWith(QStringLiteral(", 1 warning.")), qPrintable(page->statusText()));
    // kept in the result: read back with the project
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("warned.bsproj.json"));
    QVERIFY2(w->saveTo(path, &error), qPrintable(error));
    QVERIFY2(w->openFile(example("quick-tilt.json"), &error), qPrintable(error));
    QVERIFY(page->warningsShown().isEmpty());
    QVERIFY(!box->isVisible());
    QVERIFY2(w->openFile(path, &error), qPrintable(error));
    QCOMPARE(page->warningsShown(), shown);
    QVERIFY(box->isVisible());
    // the next run starts with none on show (the clean case, stopped at once)
    QVERIFY2(page->run(kShort, &error), qPrintable(error));
    QVERIFY(page->warningsShown().isEmpty());
    page->cancel();
    QVERIFY(finished.wait(30000));
    QVERIFY(page->warningsShown().isEmpty());
    QVERIFY(!box->isVisible());
    QVERIFY2(!page->statusText().contains(QStringLiteral("warning")), qPrintable(page->statusText()));
  }

  void cancelStopsARunWithinOneSecond() {
    QString error;
    QVERIFY2(w->openFile(example("quick-tilt.json"), &error), qPrintable(error));
    TiltPage* page = w->tiltPage();
    QSignalSpy finished(page, &TiltPage::runFinished);
    QVERIFY2(page->run({}, &error), qPrintable(error));  // three full seeds: far longer than the test
    QTRY_VERIFY_WITH_TIMEOUT(page->progressValue() > 0, 60000);
    QElapsedTimer clock;
    clock.start();
    page->cancel();
    QVERIFY(finished.wait(5000));
    const auto ms = clock.elapsed();
    QVERIFY2(ms < 1000, qPrintable(QStringLiteral("cancel took %1 ms").arg(ms)));
    QCOMPARE(finished.at(0).at(0).toBool(), true);
    QVERIFY(!page->isRunning());
    QVERIFY(page->statusText().contains(QStringLiteral("Cancelled")));
    QCOMPARE(page->stageText(), QStringLiteral("cancelled"));
  }

  // Every page ends a run the same way (gui/src/run_panel.hpp): the stage says done, cancelled
  // or failed, the bar is full when done, Cancel is off again. The roll page used to leave its
  // stage at the last progress text ("cancelling" after a cancel).
  void everyPageEndsItsRunTheSameWay() {
    QString error;
    QVERIFY2(w->openFile(example("paper-barge/roll.json"), &error), qPrintable(error));
    RollPage* roll = w->rollPage();
    const auto cancelButton = [](QWidget* page) {
      for (auto* b : page->findChildren<QPushButton*>())
        if (b->text() == QStringLiteral("Cancel")) return b;
      return static_cast<QPushButton*>(nullptr);
    };
    QVERIFY(cancelButton(roll));
    QSignalSpy rollFinished(roll, &RollPage::runFinished);
    QVERIFY2(roll->run(bulkshift::assess::CargoMode::Frozen, {QStringLiteral("/roll/duration_s=1")}, &error), qPrintable(error));
    QCOMPARE(roll->stageText(), QStringLiteral("starting"));
    QVERIFY(cancelButton(roll)->isEnabled());
    QVERIFY(rollFinished.wait(120000));
    QCOMPARE(roll->stageText(), QStringLiteral("done"));
    QCOMPARE(roll->findChild<QProgressBar*>()->value(), 1000);
    QVERIFY(!cancelButton(roll)->isEnabled());
    // granular, far longer than the test (coarse grains): cancelled during the run
    QVERIFY2(roll->run(bulkshift::assess::CargoMode::Granular,
                       {QStringLiteral("/roll/duration_s=600"), QStringLiteral("/particles/size/d_min_m=0.011"),
                        QStringLiteral("/particles/size/d_max_m=0.013")},
                       &error),
             qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(roll->findChild<QProgressBar*>()->value() > 0, 60000);
    roll->cancel();
    QCOMPARE(roll->stageText(), QStringLiteral("cancelling"));
    QVERIFY(rollFinished.wait(30000));
    QCOMPARE(rollFinished.at(1).at(0).toBool(), true);
    QVERIFY(!roll->isRunning());
    QCOMPARE(roll->stageText(), QStringLiteral("cancelled"));
    QVERIFY2(roll->statusText().startsWith(QStringLiteral("Cancelled")), qPrintable(roll->statusText()));
    QVERIFY(!cancelButton(roll)->isEnabled());
    // a sweep that fails (no cases folder to tabulate): the error, and the stage says so
    SweepPage* sweep = w->sweepPage();
    QTemporaryDir dir;
    sweep->setGrid(QStringLiteral("4.0"), QStringLiteral("0.01"), true, false, 5.0);
    sweep->setOutDir(dir.filePath(QStringLiteral("nowhere")));
    QSignalSpy sweepFinished(sweep, &SweepPage::runFinished);
    QVERIFY2(sweep->tabulate(&error), qPrintable(error));
    QVERIFY(sweepFinished.wait(60000));
    QVERIFY(!sweepFinished.at(0).at(1).toString().isEmpty());
    QCOMPARE(sweep->stageText(), QStringLiteral("failed"));
    QCOMPARE(sweep->statusText(), sweepFinished.at(0).at(1).toString());
    QVERIFY(!cancelButton(sweep)->isEnabled());
  }

  // The shared run controls sit in each page's keyboard (Tab) order where the page's own
  // controls put them: Cancel right after the Run buttons, the warnings after the fields.
  void runControlsKeepTheKeyboardOrder() {
    const auto order = [](QWidget* page) {
      QStringList out;
      for (QWidget* x = page->nextInFocusChain(); x && x != page; x = x->nextInFocusChain()) {
        if (!page->isAncestorOf(x)) continue;  // the chain runs through the whole window
        if (auto* b = qobject_cast<QPushButton*>(x)) out << b->text();
        else if (qobject_cast<QSpinBox*>(x)) out << QStringLiteral("spin");
        else if (qobject_cast<QLineEdit*>(x) && x->parentWidget() == page) out << QStringLiteral("line");
        else if (qobject_cast<WarningBox*>(x)) out << QStringLiteral("warnings");
      }
      return out.join(QLatin1Char(' '));
    };
    QCOMPARE(order(w->tiltPage()), QStringLiteral("&Run tilting test Cancel spin line warnings"));
    QCOMPARE(order(w->rollPage()), QStringLiteral("Run &frozen Run &granular Cancel warnings"));
    QVERIFY2(order(w->sweepPage()).endsWith(QStringLiteral("spin line Run &sweep &Table so far Cancel warnings")),
             qPrintable(order(w->sweepPage())));
  }

 private:
  std::unique_ptr<MainWindow> w;
  QStringList errors;
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
