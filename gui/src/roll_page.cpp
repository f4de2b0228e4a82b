#include "roll_page.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/assess/results_report.hpp"
#include "bulkshift/core/vec.hpp"
#include "project.hpp"
#include "views.hpp"

namespace bulkshift::gui {

nlohmann::json rollResultForProject(const assess::RollResult& r, std::size_t maxPoints) {
  nlohmann::json j = r.toJson();
  nlohmann::json t = nlohmann::json::array(), phi = nlohmann::json::array();
  const auto& s = r.series.samples;
  const std::size_t stride = std::max<std::size_t>(1, (s.size() + maxPoints - 1) / std::max<std::size_t>(1, maxPoints));
  for (std::size_t k = 0; k < s.size(); k += stride) {
    t.push_back(s[k].t);
    phi.push_back(s[k].phi * core::kRadToDeg);
  }
  j["history"] = {{"t_s", t}, {"phi_deg", phi}};
  if (!s.empty()) j["final_state"] = {{"phi_deg", s.back().phi * core::kRadToDeg}, {"cargo_com_m", {s.back().cargoCom.x(), s.back().cargoCom.y()}}};
  return j;
}

RollPage::RollPage(Project& project, QWidget* parent) : QWidget(parent), m_project(project) {
  auto* outer = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  m_runFrozen = new QPushButton(tr("Run &frozen"), this);
  m_runFrozen->setToolTip(tr("Roll with the cargo frozen: a rigid body of the same mass and centre of mass (Ctrl+Shift+F)"));
  m_runGranular = new QPushButton(tr("Run &granular"), this);
  m_runGranular->setToolTip(tr("Roll with the granular (DEM) cargo moving in the hold: much slower (Ctrl+Shift+G)"));
  m_panel.create(this, tr("Stop the run (Esc)"), QStringLiteral("rollWarnings"));
  bar->addWidget(m_runFrozen);
  bar->addWidget(m_runGranular);
  bar->addWidget(m_panel.cancelButton());
  bar->addWidget(m_panel.progress(), 1);
  bar->addWidget(m_panel.stage());
  outer->addLayout(bar);
  outer->addWidget(m_panel.status());
  outer->addWidget(m_panel.warnings());
  m_capsize = new QLabel(this);
  m_capsize->setStyleSheet(QStringLiteral("font-weight: bold;"));
  outer->addWidget(m_capsize);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->setObjectName(QStringLiteral("rollSplitter"));
  auto* top = new QSplitter(Qt::Horizontal, split);
  m_hull = new HullView(top);
  m_history = new SvgView(top);
  m_history->setToolTip(tr("Roll angle against time, frozen and granular cargo overlaid"));
  top->addWidget(m_hull);
  top->addWidget(m_history);
  top->setStretchFactor(1, 2);
  m_metrics = new QTableWidget(0, 3, split);
  m_metrics->setHorizontalHeaderLabels({tr("response"), tr("frozen cargo"), tr("granular cargo")});
  m_metrics->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  m_metrics->verticalHeader()->setVisible(false);
  m_metrics->setEditTriggers(QAbstractItemView::NoEditTriggers);
  split->addWidget(top);
  split->addWidget(m_metrics);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  outer->addWidget(split, 1);
  connect(m_runFrozen, &QPushButton::clicked, this, [this] {
    QString e;
    if (!run(assess::CargoMode::Frozen, {}, &e)) setStatus(e, true);
  });
  connect(m_runGranular, &QPushButton::clicked, this, [this] {
    QString e;
    if (!run(assess::CargoMode::Granular, {}, &e)) setStatus(e, true);
  });
  connect(m_panel.cancelButton(), &QPushButton::clicked, this, &RollPage::cancel);
  m_panel.follow(m_watcher);
  connect(&m_watcher, &QFutureWatcher<RollOutcome>::finished, this, &RollPage::onFinished);
  connect(&m_project, &Project::documentChanged, this, &RollPage::loadFromProject);
  connect(&m_project, &Project::resultsChanged, this, &RollPage::showResults);
  loadFromProject();
}

RollPage::~RollPage() { m_panel.stopAndWait(m_watcher); }

bool RollPage::isRunning() const { return m_panel.running(); }
QString RollPage::stageText() const { return m_panel.stage()->text(); }
QString RollPage::statusText() const { return m_panel.status()->text(); }
QStringList RollPage::warningsShown() const { return m_panel.warnings()->warnings(); }

void RollPage::setStatus(const QString& text, bool error) { m_panel.setStatus(text, error); }

bool RollPage::run(assess::CargoMode mode, const QStringList& edits, QString* error) {
  if (m_panel.running()) return false;
  if (m_project.kind() != assess::DocumentKind::Roll) {
    if (error) *error = tr("This project is not a roll case (open one such as examples/paper-barge/roll.json).");
    return false;
  }
  assess::RollRequest req;
  try {
    nlohmann::json doc = m_project.document();
    std::vector<std::string> sets;
    for (const auto& s : edits) sets.push_back(s.toStdString());
    const std::string file = m_project.inputFile().toStdString();
    assess::applySets(doc, sets, file);
    req = assess::parseRollCase(doc, file, m_project.baseDir().toStdString());
  } catch (const core::InputError& e) {
    if (error) *error = QString::fromStdString(e.diagnostics().str());
    return false;
  }
  req.cargo = mode;
  req.outDir.clear();
  // Live views: every recorded sample (roll history) and the hull with its cargo at up to
  // 30 Hz, from the worker thread to this one (RollLive).
  req.run.frameInterval = 1.0 / 30;
  req.run.observer = std::make_shared<RollLive>(
      this, [this](double t, double phi, core::Vec2 com) { onLiveSample(t, phi, com); },
      [this](std::shared_ptr<const assess::RollFrame> f) { onLiveFrame(f); });
  m_liveT.clear();
  m_livePhi.clear();
  m_liveCom.reset();
  m_liveSamples = m_liveFrames = 0;
  m_plotClock.invalidate();
  m_hull->setParticles(nullptr);
  m_mode = mode;
  const assess::CancelToken token =
      m_panel.begin(mode == assess::CargoMode::Frozen ? tr("Running with the frozen cargo...")
                                                      : tr("Running with the granular cargo (pour, settle, then roll)..."));
  updateButtons();
  m_hull->setMessage(QString());
  emit runningChanged(true);
  m_watcher.setFuture(startRoll(std::move(req), token, m_panel.warnings()->liveSink(m_panel.runningFlag())));
  return true;
}

void RollPage::cancel() { m_panel.cancel(); }

void RollPage::onLiveSample(double t, double phi, core::Vec2 com) {
  if (!m_panel.running()) return;
  ++m_liveSamples;
  m_liveT.push_back(t);
  m_livePhi.push_back(phi * core::kRadToDeg);
  m_liveCom = com;
  // the SVG plot is redrawn at most 10 times a second (a frozen run records fast)
  if (!m_plotClock.isValid() || m_plotClock.elapsed() >= 100) {
    m_plotClock.start();
    showLiveHistory();
  }
}

void RollPage::onLiveFrame(const std::shared_ptr<const assess::RollFrame>& f) {
  if (!m_panel.running() || !f) return;
  ++m_liveFrames;
  m_hull->setParticles(f->x.empty() ? nullptr : f);
  m_hull->setHeel(f->phi, m_liveCom);
}

void RollPage::showLiveHistory() {
  // The running case's history so far, overlaid on the other cargo's saved one.
  nlohmann::json t = nlohmann::json::array(), phi = nlohmann::json::array();
  const std::size_t stride = std::max<std::size_t>(1, (m_liveT.size() + 1999) / 2000);
  for (std::size_t k = 0; k < m_liveT.size(); k += stride) {
    t.push_back(m_liveT[k]);
    phi.push_back(m_livePhi[k]);
  }
  const nlohmann::json live = {{"history", {{"t_s", t}, {"phi_deg", phi}}}};
  const auto& res = m_project.results();
  const bool frozen = m_mode == assess::CargoMode::Frozen;
  const nlohmann::json other = res.contains(frozen ? "roll_granular" : "roll_frozen") ? res[frozen ? "roll_granular" : "roll_frozen"]
                                                                                     : nlohmann::json();
  const std::string svg = frozen ? assess::rollHistorySvg(live, other) : assess::rollHistorySvg(other, live);
  if (!svg.empty()) m_history->setSvg(svg);
}

void RollPage::onFinished() {
  if (!m_liveT.empty()) showLiveHistory();  // the last samples (superseded by the result, if any)
  const RollOutcome o = RunPanel::lastOutcome(m_watcher);
  // the run's warnings: the sink's, then the result's (as bulkshift roll prints them), each once
  m_panel.warnings()->addWarnings(o.warnings);
  if (o.hasValue) m_panel.warnings()->addWarnings(toQStringList(o.value.warnings));
  if (!o.error.isEmpty()) {
    m_panel.failed(o.error);
  } else if (o.cancelled) {
    m_panel.cancelled(tr("Cancelled; nothing kept for this run (the roll service keeps no partial result)") + m_panel.statusEnd());
  } else if (o.hasValue) {
    m_project.setResult(m_mode == assess::CargoMode::Frozen ? "roll_frozen" : "roll_granular", rollResultForProject(o.value));
    m_panel.done(tr("Done in %1 s").arg(o.value.wallSeconds, 0, 'f', 1) + m_panel.statusEnd());
  } else {
    m_panel.failed(tr("The run ended without a result."));
  }
  updateButtons();
  emit runningChanged(false);
  emit runFinished(o.cancelled, o.error);
}

void RollPage::updateButtons() {
  const bool can = m_project.kind() == assess::DocumentKind::Roll && !m_panel.running();
  m_runFrozen->setEnabled(can);
  m_runGranular->setEnabled(can);
}

void RollPage::loadFromProject() {
  const bool isRoll = m_project.kind() == assess::DocumentKind::Roll;
  if (!m_panel.running()) m_panel.warnings()->clearWarnings();
  updateButtons();
  if (!isRoll) {
    m_hull->setVessel(std::nullopt, 0, 0);
    m_hull->setMessage(tr("Open a roll case (e.g. examples/paper-barge/roll.json) to run the coupled roll."));
    setStatus(QString());
  } else {
    try {
      const auto req = assess::parseRollCase(m_project.document(), m_project.inputFile().toStdString(), m_project.baseDir().toStdString());
      m_hull->setVessel(req.vessel, req.hold, req.packing.fillHeight);
      if (!m_panel.running()) m_hull->setParticles(nullptr);
      m_hull->setHeel(0.0);
      setStatus(tr("Ready. During a run the hull, the hold with its cargo and the roll history are shown live."));
    } catch (const core::InputError& e) {
      m_hull->setVessel(std::nullopt, 0, 0);
      m_hull->setMessage(tr("The case has errors (see the Condition page)."));
      setStatus(QString::fromStdString(e.diagnostics().str()), true);
    }
  }
  showResults();
}

void RollPage::showResults() {
  const auto& res = m_project.results();
  const nlohmann::json frozen = res.contains("roll_frozen") ? res["roll_frozen"] : nlohmann::json();
  const nlohmann::json granular = res.contains("roll_granular") ? res["roll_granular"] : nlohmann::json();
  const std::string svg = assess::rollHistorySvg(frozen, granular);
  if (svg.empty()) m_history->setMessage(tr("Run the frozen and granular cargo: both roll histories are overlaid here."));
  else m_history->setSvg(svg);
  // JSON pointers into result.json (docs/roll.md, "Outputs").
  const std::vector<std::pair<const char*, QString>> rows{
      {"/mean_roll_amplitude_deg", tr("mean roll amplitude (deg)")}, {"/max_abs_roll_deg", tr("largest roll (deg)")},
      {"/roll_bias_deg", tr("mean heel (deg)")},                     {"/window_peak_deg", tr("peak in the window (deg)")},
      {"/shift_heel_deg", tr("heel left by the shift (deg)")},       {"/moving_fraction", tr("cargo fraction moving")},
      {"/cargo_flow/onset_roll_deg", tr("cargo flows from a roll of (deg)")},
      {"/cargo_flow/held_to_roll_deg", tr("cargo held to a roll of (deg)")},
      {"/limit_angle_deg", tr("limit angle (deg)")},                 {"/capsized", tr("capsized")},
      {"/capsize_time_s", tr("capsize time (s)")},                   {"/energy_residual_fraction", tr("energy residual (fraction)")}};
  m_metrics->setRowCount(static_cast<int>(rows.size()));
  auto cell = [](const nlohmann::json& r, const char* pointer) {
    const nlohmann::json::json_pointer key(pointer);
    if (!r.is_object() || !r.contains(key)) return QStringLiteral("-");
    const auto& v = r[key];
    if (v.is_boolean()) return v.get<bool>() ? tr("YES") : tr("no");
    if (v.is_number()) return QString::number(v.get<double>(), 'g', 4);
    return QStringLiteral("-");
  };
  for (std::size_t k = 0; k < rows.size(); ++k) {
    m_metrics->setItem(static_cast<int>(k), 0, new QTableWidgetItem(rows[k].second));
    m_metrics->setItem(static_cast<int>(k), 1, new QTableWidgetItem(cell(frozen, rows[k].first)));
    m_metrics->setItem(static_cast<int>(k), 2, new QTableWidgetItem(cell(granular, rows[k].first)));
  }
  QStringList status;
  auto cap = [&](const nlohmann::json& r, const QString& name) {
    if (!r.is_object()) return;
    const auto c = r.find("capsized");  // null for a prescribed roll (docs/roll.md)
    if (c == r.end() || !c->is_boolean()) {
      status << tr("%1: capsize not simulated (prescribed roll)").arg(name);
      return;
    }
    status << (c->get<bool>() ? tr("%1: CAPSIZED at %2 s").arg(name).arg(r.value("capsize_time_s", 0.0), 0, 'f', 1)
                                          : tr("%1: no capsize").arg(name));
  };
  cap(frozen, tr("frozen cargo"));
  cap(granular, tr("granular cargo"));
  m_capsize->setText(status.join(QStringLiteral("   |   ")));
  m_capsize->setStyleSheet(status.join(QString()).contains(QStringLiteral("CAPSIZED")) ? QStringLiteral("font-weight: bold; color: #b00020;")
                                                                                         : QStringLiteral("font-weight: bold; color: #207020;"));
  const nlohmann::json& last = !granular.is_null() ? granular : frozen;
  if (last.is_object() && last.contains("final_state")) {
    const auto& fs = last["final_state"];
    m_hull->setHeel(fs.value("phi_deg", 0.0) * core::kDegToRad,
                    core::Vec2(fs["cargo_com_m"][0].get<double>(), fs["cargo_com_m"][1].get<double>()));
  }
}

}  // namespace bulkshift::gui
