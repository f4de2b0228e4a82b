#include "main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QListWidget>
#include <QMenuBar>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>

#include "condition_page.hpp"
#include "project.hpp"
#include "report_page.hpp"
#include "roll_page.hpp"
#include "sweep_page.hpp"
#include "tilt_page.hpp"

namespace bulkshift::gui {

namespace {
constexpr int kMaxRecent = 8;
}

QString MainWindow::pageName(Page p) {
  switch (p) {
    case Condition: return tr("Condition");
    case Tilt: return tr("Tilting box");
    case Roll: return tr("Roll");
    case Sweep: return tr("Sweep");
    case Report: return tr("Report");
    case PageCount: break;
  }
  return {};
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), m_project(new Project(this)) {
  setObjectName(QStringLiteral("MainWindow"));
  auto* split = new QSplitter(this);
  split->setObjectName(QStringLiteral("mainSplitter"));
  m_nav = new QListWidget(split);
  m_nav->setMaximumWidth(180);
  m_stack = new QStackedWidget(split);
  m_condition = new ConditionPage(*m_project, m_stack);
  m_tilt = new TiltPage(*m_project, m_stack);
  m_roll = new RollPage(*m_project, m_stack);
  m_sweep = new SweepPage(*m_project, m_stack);
  m_report = new ReportPage(*m_project, m_stack);
  const QStringList tips{tr("Ship, holds, cargo, material and voyage: the input document's fields with units and checks"),
                         tr("The virtual IMSBC tilting-box test: run, watch, angles per seed"),
                         tr("Coupled roll in regular beam seas, frozen and granular cargo"),
                         tr("Sweeps over wave frequency and amplitude: response curves and A_crit(w)"),
                         tr("Assessment of a loading condition, report preview and export (HTML, PDF, JSON)")};
  for (int p = 0; p < PageCount; ++p) {
    auto* item = new QListWidgetItem(pageName(static_cast<Page>(p)), m_nav);
    item->setToolTip(tips[p] + tr(" (Ctrl+%1)").arg(p + 1));
  }
  m_stack->addWidget(m_condition);
  m_stack->addWidget(m_tilt);
  m_stack->addWidget(m_roll);
  m_stack->addWidget(m_sweep);
  m_stack->addWidget(m_report);
  split->addWidget(m_nav);
  split->addWidget(m_stack);
  split->setStretchFactor(1, 1);
  setCentralWidget(split);
  connect(m_nav, &QListWidget::currentRowChanged, m_stack, &QStackedWidget::setCurrentIndex);
  m_nav->setCurrentRow(0);

  // ---- menus and shortcuts
  auto* file = menuBar()->addMenu(tr("&File"));
  auto add = [this](QMenu* menu, const QString& text, const QKeySequence& key, const QString& tip, auto slot) {
    QAction* a = menu->addAction(text);
    a->setShortcut(key);
    a->setStatusTip(tip);
    a->setToolTip(tip);
    connect(a, &QAction::triggered, this, slot);
    addAction(a);
    return a;
  };
  add(file, tr("&New"), QKeySequence::New, tr("A new tilting-box case"), [this] { newProject(); });
  add(file, tr("&Open..."), QKeySequence::Open, tr("Open a project or any case, roll case or vessel file"), [this] { open(); });
  m_recentMenu = file->addMenu(tr("Open &Recent"));
  add(file, tr("&Save"), QKeySequence::Save, tr("Save the project with its results"), [this] { save(); });
  add(file, tr("Save &As..."), QKeySequence::SaveAs, tr("Save the project under a new name"), [this] { saveAs(); });
  file->addSeparator();
  auto* exp = file->addMenu(tr("&Export report"));
  add(exp, tr("&HTML..."), QKeySequence(tr("Ctrl+E")), tr("Self-contained HTML report"), [this] { exportReport("html"); });
  add(exp, tr("&PDF..."), QKeySequence(tr("Ctrl+P")), tr("PDF report"), [this] { exportReport("pdf"); });
  add(exp, tr("&JSON..."), QKeySequence(tr("Ctrl+J")), tr("The report as JSON (schema_version 1)"), [this] { exportReport("json"); });
  file->addSeparator();
  add(file, tr("&Quit"), QKeySequence::Quit, tr("Quit bulkshift-gui"), [this] { close(); });
  auto* runMenu = menuBar()->addMenu(tr("&Run"));
  add(runMenu, tr("&Tilting test"), QKeySequence(tr("Ctrl+R")), tr("Run the tilting-box test"), [this] {
    showPage(Tilt);
    QString e;
    if (!m_tilt->run(m_tilt->extraSets(), &e)) showError(e);
  });
  add(runMenu, tr("Roll, &frozen cargo"), QKeySequence(tr("Ctrl+Shift+F")), tr("Run the roll case with the frozen cargo"), [this] {
    showPage(Roll);
    QString e;
    if (!m_roll->run(assess::CargoMode::Frozen, {}, &e)) showError(e);
  });
  add(runMenu, tr("Roll, &granular cargo"), QKeySequence(tr("Ctrl+Shift+G")), tr("Run the roll case with the granular cargo"), [this] {
    showPage(Roll);
    QString e;
    if (!m_roll->run(assess::CargoMode::Granular, {}, &e)) showError(e);
  });
  add(runMenu, tr("&Sweep"), QKeySequence(tr("Ctrl+Shift+W")), tr("Run the sweep of the roll case (Sweep page fields)"), [this] {
    showPage(Sweep);
    QString e;
    if (!m_sweep->run(&e)) showError(e);
  });
  add(runMenu, tr("&Assess condition"), QKeySequence(tr("Ctrl+Shift+A")), tr("Assess the loading condition and preview its report"), [this] {
    showPage(Report);
    QString e;
    if (!m_report->runAssessment(&e)) showError(e);
  });
  add(runMenu, tr("&Cancel"), QKeySequence(Qt::Key_Escape), tr("Cancel the running job"), [this] { cancelRuns(); });
  auto* view = menuBar()->addMenu(tr("&View"));
  for (int p = 0; p < PageCount; ++p)
    add(view, pageName(static_cast<Page>(p)), QKeySequence(tr("Ctrl+%1").arg(p + 1)), tips[p], [this, p] { showPage(static_cast<Page>(p)); });
  auto* help = menuBar()->addMenu(tr("&Help"));
  add(help, tr("&About bulkshift-gui"), QKeySequence(QKeySequence::HelpContents), tr("Version and rule-set editions"), [this] { about(); });

  connect(m_project, &Project::dirtyChanged, this, &MainWindow::updateTitle);
  connect(m_project, &Project::documentChanged, this, &MainWindow::updateTitle);
  connect(m_tilt, &TiltPage::runFinished, this, [this](bool cancelled, const QString& err) {
    statusBar()->showMessage(!err.isEmpty() ? tr("Tilting test failed") : cancelled ? tr("Tilting test cancelled") : tr("Tilting test done"), 5000);
  });
  connect(m_roll, &RollPage::runFinished, this, [this](bool cancelled, const QString& err) {
    statusBar()->showMessage(!err.isEmpty() ? tr("Roll run failed") : cancelled ? tr("Roll run cancelled") : tr("Roll run done"), 5000);
  });
  connect(m_sweep, &SweepPage::runFinished, this, [this](bool cancelled, const QString& err) {
    statusBar()->showMessage(!err.isEmpty() ? tr("Sweep failed") : cancelled ? tr("Sweep cancelled") : tr("Sweep done"), 5000);
  });
  connect(m_report, &ReportPage::runFinished, this, [this](bool cancelled, const QString& err) {
    statusBar()->showMessage(!err.isEmpty() ? tr("Assessment failed") : cancelled ? tr("Assessment cancelled") : tr("Assessment done"), 5000);
  });

  QSettings s;
  if (!restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray())) resize(1280, 820);
  restoreState(s.value(QStringLiteral("window/state")).toByteArray());
  split->restoreState(s.value(QStringLiteral("window/splitter")).toByteArray());
  m_nav->setCurrentRow(s.value(QStringLiteral("window/page"), 0).toInt());
  updateRecentMenu();
  updateTitle();
  statusBar()->showMessage(tr("Ready"));
}

MainWindow::~MainWindow() = default;

void MainWindow::showPage(Page p) { m_nav->setCurrentRow(p); }
MainWindow::Page MainWindow::currentPage() const { return static_cast<Page>(m_stack->currentIndex()); }

void MainWindow::showError(const QString& text) {
  if (m_errorSink) m_errorSink(text);
  else QMessageBox::warning(this, tr("bulkshift-gui"), text);
}

void MainWindow::updateTitle() {
  setWindowTitle(tr("%1[*] - bulkshift-gui").arg(m_project->displayName()));
  setWindowModified(m_project->isDirty());
}

bool MainWindow::maybeSave() {
  if (!m_project->isDirty()) return true;
  const auto answer = m_prompt ? m_prompt()
                               : QMessageBox::warning(this, tr("bulkshift-gui"),
                                                      tr("%1 has unsaved changes. Save them?").arg(m_project->displayName()),
                                                      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

void MainWindow::newProject() {
  if (anyRunning()) return showError(tr("A run is in progress: cancel it first (Esc)."));
  if (!maybeSave()) return;
  m_project->reset();
}

bool MainWindow::openFile(const QString& path, QString* error) {
  if (anyRunning()) {
    if (error) *error = tr("A run is in progress: cancel it first (Esc).");
    return false;
  }
  if (!m_project->load(path, error)) return false;
  addRecent(QFileInfo(path).absoluteFilePath());
  setLastFolder(path);
  statusBar()->showMessage(tr("Opened %1").arg(path), 5000);
  return true;
}

void MainWindow::open() {
  if (!maybeSave()) return;
  const QString path = QFileDialog::getOpenFileName(this, tr("Open project or input file"), lastFolder(),
                                                    tr("bulkshift files (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  QString error;
  if (!openFile(path, &error)) showError(error);
}

bool MainWindow::saveTo(const QString& path, QString* error) {
  if (!m_project->save(path, error)) return false;
  addRecent(QFileInfo(path).absoluteFilePath());
  setLastFolder(path);
  updateTitle();
  statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
  return true;
}

bool MainWindow::save() {
  if (m_project->projectPath().isEmpty()) return saveAs();
  QString error;
  if (saveTo(m_project->projectPath(), &error)) return true;
  showError(error);
  return false;
}

bool MainWindow::saveAs() {
  const QString suggestion = QFileInfo(lastFolder(), QFileInfo(m_project->displayName()).completeBaseName() + QStringLiteral(".bsproj.json")).filePath();
  const QString path = QFileDialog::getSaveFileName(this, tr("Save project"), suggestion, tr("bulkshift projects (*.bsproj.json *.json)"));
  if (path.isEmpty()) return false;
  QString error;
  if (saveTo(path, &error)) return true;
  showError(error);
  return false;
}

void MainWindow::exportReport(const QString& format) {
  showPage(Report);
  m_report->refresh();
  const QString base = QFileInfo(lastFolder(), QFileInfo(m_project->displayName()).completeBaseName() + QStringLiteral("-report.") + format).filePath();
  const QString path = QFileDialog::getSaveFileName(this, tr("Export report"), base, tr("%1 files (*.%2)").arg(format.toUpper(), format));
  if (path.isEmpty()) return;
  QString error;
  const bool ok = format == "html" ? m_report->exportHtml(path, &error) : format == "pdf" ? m_report->exportPdf(path, &error)
                                                                                          : m_report->exportJson(path, &error);
  if (!ok) return showError(error);
  setLastFolder(path);
  statusBar()->showMessage(tr("Report written to %1").arg(path), 5000);
}

void MainWindow::cancelRuns() {
  m_tilt->cancel();
  m_roll->cancel();
  m_sweep->cancel();
  m_report->cancel();
}

bool MainWindow::anyRunning() const {
  return m_tilt->isRunning() || m_roll->isRunning() || m_sweep->isRunning() || m_report->isRunning();
}

void MainWindow::about() {
  QMessageBox::about(this, tr("About bulkshift-gui"),
                     tr("<h3>bulkshift-gui %1</h3><p>Will a dry bulk cargo shift? A desktop front end over the same assess "
                        "services as the <code>bulkshift</code> command line: the virtual IMSBC tilting-box test, coupled "
                        "roll in beam seas, reports.</p><p>Qt %2.</p><p><b>Rule-set editions</b> in the catalogue:<br>%3</p>")
                         .arg(QStringLiteral(BULKSHIFT_VERSION), QString::fromLatin1(qVersion()), rulesetEditions().join(QStringLiteral("<br>"))));
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!maybeSave()) {
    e->ignore();
    return;
  }
  cancelRuns();
  QSettings s;
  s.setValue(QStringLiteral("window/geometry"), saveGeometry());
  s.setValue(QStringLiteral("window/state"), saveState());
  if (auto* split = findChild<QSplitter*>(QStringLiteral("mainSplitter"))) s.setValue(QStringLiteral("window/splitter"), split->saveState());
  s.setValue(QStringLiteral("window/page"), m_stack->currentIndex());
  e->accept();
}

QStringList MainWindow::recentFiles() const { return QSettings().value(QStringLiteral("recentFiles")).toStringList(); }

void MainWindow::addRecent(const QString& path) {
  QStringList r = recentFiles();
  r.removeAll(path);
  r.prepend(path);
  while (r.size() > kMaxRecent) r.removeLast();
  QSettings().setValue(QStringLiteral("recentFiles"), r);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  m_recentMenu->clear();
  const QStringList r = recentFiles();
  for (int i = 0; i < r.size(); ++i) {
    QAction* a = m_recentMenu->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(r[i]));
    connect(a, &QAction::triggered, this, [this, p = r[i]] {
      if (!maybeSave()) return;
      QString error;
      if (!openFile(p, &error)) showError(error);
    });
  }
  m_recentMenu->setEnabled(!r.isEmpty());
}

QString MainWindow::lastFolder() const { return QSettings().value(QStringLiteral("lastFolder"), QDir::homePath()).toString(); }
void MainWindow::setLastFolder(const QString& path) { QSettings().setValue(QStringLiteral("lastFolder"), QFileInfo(path).absolutePath()); }

}  // namespace bulkshift::gui
