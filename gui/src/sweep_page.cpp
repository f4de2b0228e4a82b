#include "sweep_page.hpp"

#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cstdint>
#include <thread>

#include "bulkshift/assess/sweep_grid.hpp"
#include "bulkshift/core/diagnostics.hpp"
#include "project.hpp"
#include "views.hpp"

namespace bulkshift::gui {

namespace {
QString readText(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll());
}
QString num(const nlohmann::json& j, const char* key, int prec = 3) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return QStringLiteral("-");
  return QString::number(j[key].get<double>(), 'g', prec + 1);
}
}  // namespace

SweepPage::SweepPage(Project& project, QWidget* parent) : QWidget(parent), m_project(project) {
  auto* outer = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  m_omegas = new QLineEdit(QStringLiteral("3.6:5.2:0.4"), this);
  m_omegas->setToolTip(tr("Wave frequencies w, rad/s: LO:HI:STEP or a list W,W,... (bulkshift sweep --omega)"));
  m_amplitudes = new QLineEdit(QStringLiteral("0.005,0.01"), this);
  m_amplitudes->setToolTip(tr("Wave amplitudes A, m: a list A,A,... or LO:HI:STEP (bulkshift sweep --amplitude)"));
  auto* cargo = new QHBoxLayout;
  m_frozen = new QCheckBox(tr("frozen"), this);
  m_frozen->setChecked(true);
  m_granular = new QCheckBox(tr("granular (DEM, slow)"), this);
  m_critical = new QCheckBox(tr("critical amplitude A_crit(w) (M3; many runs per frequency)"), this);
  cargo->addWidget(m_frozen);
  cargo->addWidget(m_granular);
  cargo->addWidget(m_critical);
  cargo->addStretch(1);
  m_duration = new QDoubleSpinBox(this);
  m_duration->setRange(0.0, 1e5);
  m_duration->setDecimals(1);
  m_duration->setValue(20.0);
  m_duration->setSuffix(tr(" s"));
  m_duration->setSpecialValueText(tr("from case"));
  m_duration->setToolTip(tr("Simulated time per case (bulkshift sweep --duration); \"from case\" uses /roll/duration_s"));
  m_jobs = new QSpinBox(this);
  m_jobs->setRange(1, 64);
  m_jobs->setValue(static_cast<int>(std::max(1u, std::thread::hardware_concurrency() / 2)));
  m_jobs->setToolTip(tr("Cases run at the same time, one thread each (results do not depend on it)"));
  m_fills = new QSpinBox(this);
  m_fills->setRange(1, 1000);
  m_fills->setValue(1);
  m_fills->setToolTip(tr("Fills per case, seeds fill.seed, fill.seed + 1, ... (bulkshift sweep --seeds): an ensemble over "
                         "packings for the granular cargo (where it flows, one run is one draw from a spread); the "
                         "statistics are in ensemble.csv"));
  m_outDir = new QLineEdit(this);
  m_outDir->setToolTip(tr("The sweep folder: sweep.csv, sweep.json, the plots and cases/ (finished cases are resumed)"));
  form->addRow(tr("w (rad/s)"), m_omegas);
  form->addRow(tr("A (m)"), m_amplitudes);
  form->addRow(tr("cargo"), cargo);
  form->addRow(tr("duration"), m_duration);
  form->addRow(tr("jobs"), m_jobs);
  form->addRow(tr("fills per case"), m_fills);
  form->addRow(tr("folder"), m_outDir);
  outer->addLayout(form);
  auto* bar = new QHBoxLayout;
  m_run = new QPushButton(tr("Run &sweep"), this);
  m_run->setToolTip(tr("Run the roll case of this project over w x A x cargo off the GUI thread"));
  m_tabulate = new QPushButton(tr("&Table so far"), this);
  m_tabulate->setToolTip(tr("The table and plots of the cases already finished in the folder, running nothing "
                            "(bulkshift sweep --tabulate); the others show as pending"));
  m_panel.create(this, tr("Stop the sweep (Esc); finished cases stay in the folder and a rerun resumes them"),
                 QStringLiteral("sweepWarnings"), 200);
  bar->addWidget(m_run);
  bar->addWidget(m_tabulate);
  bar->addWidget(m_panel.cancelButton());
  bar->addWidget(m_panel.progress(), 1);
  bar->addWidget(m_panel.stage());
  outer->addLayout(bar);
  outer->addWidget(m_panel.status());
  outer->addWidget(m_panel.warnings());
  auto* split = new QSplitter(Qt::Vertical, this);
  split->setObjectName(QStringLiteral("sweepSplitter"));
  auto* plots = new QSplitter(Qt::Horizontal, split);
  m_response = new SvgView(plots);
  m_response->setToolTip(tr("Roll response against wave frequency, frozen cargo: mean amplitude and peak per wave amplitude (seed paper Fig. 5)"));
  m_responseGranular = new SvgView(plots);
  m_responseGranular->setToolTip(tr("Roll response against wave frequency, granular cargo"));
  m_criticalPlot = new SvgView(plots);
  m_criticalPlot->setToolTip(tr("Critical wave amplitude A_crit against w (capsize margin M3)"));
  m_table = new QTableWidget(0, 8, split);
  m_table->setHorizontalHeaderLabels({tr("cargo"), tr("w (rad/s)"), tr("A (m)"), tr("fill seed"), tr("peak (deg)"),
                                      tr("mean amplitude (deg)"), tr("capsized"), tr("A_crit (m)")});
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  m_table->verticalHeader()->setVisible(false);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_ensembles = new QTableWidget(0, 10, split);
  m_ensembles->setObjectName(QStringLiteral("sweepEnsembles"));
  m_ensembles->setHorizontalHeaderLabels({tr("cargo"), tr("w (rad/s)"), tr("A (m)"), tr("fills done"), tr("peak (deg)"),
                                          tr("worst peak (deg)"), tr("mean amplitude (deg)"), tr("bias (deg)"),
                                          tr("shift x (mm)"), tr("capsized")});
  m_ensembles->setToolTip(tr("Over each case's finished fills: mean +/- the 95 % half-width of the mean (Student's t); the "
                             "worst peak is the largest of a fill (ensemble.csv has the standard deviations and the range)"));
  m_ensembles->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  m_ensembles->verticalHeader()->setVisible(false);
  m_ensembles->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_ensembles->setVisible(false);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 1);
  split->setStretchFactor(2, 1);
  outer->addWidget(split, 1);
  connect(m_run, &QPushButton::clicked, this, [this] {
    QString e;
    if (!run(&e)) setStatus(e, true);
  });
  connect(m_tabulate, &QPushButton::clicked, this, [this] {
    QString e;
    if (!tabulate(&e)) setStatus(e, true);
  });
  connect(m_panel.cancelButton(), &QPushButton::clicked, this, &SweepPage::cancel);
  m_panel.follow(m_watcher);
  connect(&m_watcher, &QFutureWatcher<SweepOutcome>::finished, this, &SweepPage::onFinished);
  connect(&m_project, &Project::documentChanged, this, &SweepPage::loadFromProject);
  loadFromProject();
}

SweepPage::~SweepPage() { m_panel.stopAndWait(m_watcher); }

bool SweepPage::isRunning() const { return m_panel.running(); }
QString SweepPage::stageText() const { return m_panel.stage()->text(); }
QString SweepPage::statusText() const { return m_panel.status()->text(); }
QStringList SweepPage::warningsShown() const { return m_panel.warnings()->warnings(); }
int SweepPage::rowCount() const { return m_table->rowCount(); }
bool SweepPage::hasResponsePlot() const { return !m_response->isEmpty() || !m_responseGranular->isEmpty(); }
bool SweepPage::hasCriticalPlot() const { return !m_criticalPlot->isEmpty(); }

void SweepPage::setStatus(const QString& text, bool error) { m_panel.setStatus(text, error); }

void SweepPage::setGrid(const QString& omegas, const QString& amplitudes, bool frozen, bool granular, double duration,
                        bool critical) {
  m_omegas->setText(omegas);
  m_amplitudes->setText(amplitudes);
  m_frozen->setChecked(frozen);
  m_granular->setChecked(granular);
  m_duration->setValue(duration);
  m_critical->setChecked(critical);
}
void SweepPage::setOutDir(const QString& dir) { m_outDir->setText(dir); }

bool SweepPage::run(QString* error) { return start(false, error); }
bool SweepPage::tabulate(QString* error) { return start(true, error); }

bool SweepPage::start(bool tabulateOnly, QString* error) {
  if (m_panel.running()) return false;
  if (m_project.kind() != assess::DocumentKind::Roll) {
    if (error) *error = tr("This project is not a roll case (open one such as examples/paper-barge/roll.json).");
    return false;
  }
  assess::SweepRequest req;
  try {
    req.omegas = assess::parseSweepGrid("omega", m_omegas->text().trimmed().toStdString(), false);
    req.amplitudes = assess::parseSweepGrid("amplitude", m_amplitudes->text().trimmed().toStdString(), true);
  } catch (const core::InputError& e) {
    if (error) *error = QString::fromStdString(e.diagnostics().str());
    return false;
  }
  req.cargoes.clear();
  if (m_frozen->isChecked()) req.cargoes.push_back(assess::CargoMode::Frozen);
  if (m_granular->isChecked()) req.cargoes.push_back(assess::CargoMode::Granular);
  if (req.cargoes.empty()) {
    if (error) *error = tr("--cargo: expected frozen, granular or frozen,granular (tick at least one)");
    return false;
  }
  const QString dir = m_outDir->text().trimmed();
  if (dir.isEmpty()) {
    if (error) *error = tr("--out: expected a folder name, got \"\"");
    return false;
  }
  // The case as the project holds it (edits included): the input file with every top-level
  // part set to the project's (the CLI's --set POINTER=JSON), so relative references still
  // resolve against the file's folder.
  req.casePath = m_project.inputFile().toStdString();
  for (const auto& [key, value] : m_project.document().items()) req.sets.push_back("/" + key + "=" + value.dump());
  req.duration = m_duration->value();
  req.jobs = m_jobs->value();
  req.fills = m_fills->value();
  req.criticalAmplitude = m_critical->isChecked();
  req.outDir = dir.toStdString();
  req.tabulateOnly = tabulateOnly;
  m_runDir = dir;
  m_tabulating = tabulateOnly;
  const assess::CancelToken token =
      m_panel.begin((tabulateOnly ? tr("Tabulating the finished cases of %1 case(s)%3 in %2 ...") : tr("Running %1 case(s)%3 in %2 ..."))
                        .arg(req.omegas.size() * req.amplitudes.size() * req.cargoes.size())
                        .arg(QDir::toNativeSeparators(dir))
                        .arg(req.fills > 1 ? tr(", %1 fills of each granular one").arg(req.fills) : QString()));
  updateButtons();
  emit runningChanged(true);
  m_watcher.setFuture(startSweep(std::move(req), token, m_panel.warnings()->liveSink(m_panel.runningFlag())));
  return true;
}

void SweepPage::cancel() { m_panel.cancel(); }

void SweepPage::onFinished() {
  const SweepOutcome o = RunPanel::lastOutcome(m_watcher);
  // the sweep's warnings: the sink's, then those kept in each case's result.json (a resumed
  // case's were said by the run that made it), each once
  WarningBox* warnings = m_panel.warnings();
  warnings->addWarnings(o.warnings);
  if (o.hasValue)
    for (const auto& row : o.value.rows)
      if (row.result.is_object() && row.result.contains("warnings") && row.result["warnings"].is_array())
        for (const auto& w : row.result["warnings"])
          if (w.is_string()) warnings->addWarnings({QString::fromStdString(w.get<std::string>())});
  const QString folder = QDir::toNativeSeparators(m_runDir);
  if (!o.error.isEmpty()) {
    m_panel.failed(o.error);
  } else if (o.cancelled) {
    m_panel.cancelled(tr("Cancelled: the finished cases are kept in %1/cases; run again to resume").arg(folder) + m_panel.statusEnd());
  } else if (o.hasValue && m_tabulating) {
    // A table of part of the sweep is shown, not kept in the project as its result.
    showSweep(o.value.toJson(), m_runDir);
    m_panel.done(tr("Table so far: %1 case(s), %2 finished, %3 pending (none run) in %4")
                         .arg(o.value.rows.size())
                         .arg(o.value.resumed)
                         .arg(o.value.pending())
                         .arg(folder) +
                     m_panel.statusEnd(),
                 tr("tabulated"));
  } else if (o.hasValue) {
    const nlohmann::json table = o.value.toJson();
    m_project.setResult("sweep", {{"out_dir", m_runDir.toStdString()}, {"table", table}});
    showSweep(table, m_runDir);
    m_panel.done(tr("Done: %1 case(s), %2 run, %3 resumed from %4").arg(o.value.rows.size()).arg(o.value.ran).arg(o.value.resumed).arg(folder) +
                 m_panel.statusEnd());
  } else {
    m_panel.failed(tr("The sweep ended without a result."));
  }
  updateButtons();
  emit runningChanged(false);
  emit runFinished(o.cancelled, o.error);
}

void SweepPage::showSweep(const nlohmann::json& sweep, const QString& dir) {
  const auto load = [&](SvgView* v, const QString& file, const QString& none) {
    const QString svg = readText(QDir(dir).filePath(file));
    if (svg.isEmpty()) v->setMessage(none);
    else v->setSvg(svg.toStdString());
  };
  load(m_response, QStringLiteral("response_frozen.svg"), tr("Frozen cargo: not in this sweep."));
  load(m_responseGranular, QStringLiteral("response_granular.svg"), tr("Granular cargo: not in this sweep."));
  // only the cargo models the sweep has (both views while there is none)
  const bool any = !m_response->isEmpty() || !m_responseGranular->isEmpty();
  m_response->setVisible(!any || !m_response->isEmpty());
  m_responseGranular->setVisible(!any || !m_responseGranular->isEmpty());
  load(m_criticalPlot, QStringLiteral("critical_amplitude.svg"),
       tr("A_crit(w): tick \"critical amplitude\" to search the capsize amplitude at every frequency."));
  m_table->setRowCount(0);
  m_ensembles->setRowCount(0);
  const auto ensembles = assess::ensembleTable(sweep);
  for (const auto& e : ensembles) {
    const int row = m_ensembles->rowCount();
    m_ensembles->insertRow(row);
    const QStringList cells{QString::fromStdString(e.cargo), QString::number(e.omega, 'g', 5), QString::number(e.amplitude, 'g', 5),
                            QStringLiteral("%1 of %2").arg(e.finished).arg(e.fills), QString::fromStdString(e.peak),
                            QString::fromStdString(e.worstPeak), QString::fromStdString(e.meanAmplitude),
                            QString::fromStdString(e.bias), QString::fromStdString(e.shiftX), QString::number(e.capsized)};
    for (int k = 0; k < cells.size(); ++k) m_ensembles->setItem(row, k, new QTableWidgetItem(cells[k]));
  }
  m_ensembles->setVisible(!ensembles.empty());
  if (!sweep.is_object() || !sweep.contains("cases")) return;
  for (const auto& c : sweep["cases"]) {
    const int row = m_table->rowCount();
    m_table->insertRow(row);
    const QString seed = c.contains("fill_seed") && c["fill_seed"].is_number_unsigned()
                             ? QString::number(c["fill_seed"].get<std::uint64_t>())
                             : QStringLiteral("-");
    if (c.value("status", std::string("done")) == "pending") {
      const QStringList cells{QString::fromStdString(c.value("cargo", std::string())), num(c, "omega_rad_per_s"),
                              num(c, "amplitude_m"), seed, tr("pending"), QStringLiteral("-"), QStringLiteral("-"),
                              QStringLiteral("-")};
      for (int k = 0; k < cells.size(); ++k) m_table->setItem(row, k, new QTableWidgetItem(cells[k]));
      continue;
    }
    const auto& crit = c.contains("m3_critical_amplitude") ? c["m3_critical_amplitude"] : nlohmann::json();
    const QStringList cells{QString::fromStdString(c.value("cargo", std::string())), num(c, "omega_rad_per_s"),
                            num(c, "amplitude_m"), seed, num(c, "max_abs_roll_deg"), num(c, "mean_roll_amplitude_deg"),
                            c.value("capsized", false) ? tr("YES at %1 s").arg(num(c, "capsize_time_s")) : tr("no"),
                            crit.is_object() ? (crit.value("found", false) ? num(crit, "critical_amplitude_m")
                                                                           : tr("> %1").arg(num(crit, "safe_below_m")))
                                             : QStringLiteral("-")};
    for (int k = 0; k < cells.size(); ++k) m_table->setItem(row, k, new QTableWidgetItem(cells[k]));
  }
}

void SweepPage::updateButtons() {
  const bool can = m_project.kind() == assess::DocumentKind::Roll && !m_panel.running();
  m_run->setEnabled(can);
  m_tabulate->setEnabled(can);
}

void SweepPage::loadFromProject() {
  if (m_panel.running()) return;
  m_panel.warnings()->clearWarnings();
  const bool isRoll = m_project.kind() == assess::DocumentKind::Roll;
  updateButtons();
  if (m_outDir->text().isEmpty() || !isRoll) {
    const QString base = QFileInfo(m_project.inputFile()).completeBaseName();
    m_outDir->setText(QDir(QDir::tempPath()).filePath(QStringLiteral("bulkshift-sweep-") + (base.isEmpty() ? QStringLiteral("case") : base)));
  }
  const auto& res = m_project.results();
  if (res.contains("sweep") && res["sweep"].is_object()) {
    const QString dir = QString::fromStdString(res["sweep"].value("out_dir", std::string()));
    showSweep(res["sweep"].value("table", nlohmann::json()), dir);
    setStatus(tr("Sweep read back from the project (plots from %1).").arg(QDir::toNativeSeparators(dir)));
    return;
  }
  showSweep(nlohmann::json(), QString());
  m_response->setMessage(isRoll ? tr("Run a sweep: the roll response against w (seed paper Fig. 5) appears here.")
                                : tr("Open a roll case (e.g. examples/paper-barge/roll.json) to sweep it over w and A."));
  setStatus(isRoll ? tr("Ready.") : QString());
}

}  // namespace bulkshift::gui
