#include "tilt_page.hpp"

#include <QDir>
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

#include <cmath>

#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/assess/tilt_session.hpp"
#include "bulkshift/core/model.hpp"
#include "bulkshift/core/vec.hpp"
#include "project.hpp"
#include "views.hpp"

namespace bulkshift::gui {

namespace {
QString degText(double rad) { return std::isfinite(rad) ? QString::number(rad * core::kRadToDeg, 'f', 2) : QStringLiteral("-"); }
QString estimate(const assess::AngleEstimate& e) { return e.found ? degText(e.angle) : QObject::tr("not found"); }
}  // namespace

TiltPage::TiltPage(Project& project, QWidget* parent) : QWidget(parent), m_project(project) {
  auto* outer = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  m_run = new QPushButton(tr("&Run tilting test"), this);
  m_run->setToolTip(tr("Run the virtual IMSBC tilting-box test of this case (Ctrl+R); the window stays responsive"));
  m_panel.create(this, tr("Stop the run (Esc); the seeds that finished are kept"), QStringLiteral("tiltWarnings"), 260);
  m_seeds = new QSpinBox(this);
  m_seeds->setRange(0, 1000);
  m_seeds->setSpecialValueText(tr("from case"));
  m_seeds->setToolTip(tr("Number of seeds (repeats) for this run; \"from case\" uses /tilt/seeds"));
  m_sets = new QLineEdit(this);
  m_sets->setPlaceholderText(tr("extra edits for this run, e.g. /tilt/max_angle_deg=20; /material/friction=0.4"));
  m_sets->setToolTip(tr("POINTER=VALUE edits applied to a copy of the case for this run only (the CLI's --set), separated by ';'"));
  bar->addWidget(m_run);
  bar->addWidget(m_panel.cancelButton());
  bar->addWidget(new QLabel(tr("seeds"), this));
  bar->addWidget(m_seeds);
  bar->addWidget(m_sets, 1);
  outer->addLayout(bar);
  auto* pbar = new QHBoxLayout;
  pbar->addWidget(m_panel.progress(), 1);
  pbar->addWidget(m_panel.stage());
  outer->addLayout(pbar);
  outer->addWidget(m_panel.status());
  outer->addWidget(m_panel.warnings());
  QWidget::setTabOrder(m_sets, m_panel.warnings());  // after the fields of the bar, as it stands

  auto* split = new QSplitter(Qt::Vertical, this);
  split->setObjectName(QStringLiteral("tiltSplitter"));
  auto* top = new QSplitter(Qt::Horizontal, split);
  top->setObjectName(QStringLiteral("tiltTopSplitter"));
  m_particles = new ParticleView(top);
  m_plot = new SvgView(top);
  m_plot->setToolTip(tr("Centre-of-mass displacement in the box frame against the tilt angle, per seed (seed paper Fig. 2)"));
  m_plot->setMessage(tr("The CoM displacement against tilt appears here as seeds finish."));
  top->addWidget(m_particles);
  top->addWidget(m_plot);
  m_table = new QTableWidget(0, 5, split);
  m_table->setHorizontalHeaderLabels({tr("seed"), tr("particles"), tr("heap formation (deg)"), tr("angle of repose (deg)"),
                                      tr("surface after failure (deg)")});
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  m_table->verticalHeader()->setVisible(false);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->setToolTip(tr("The critical angles per seed and their mean with the 95 % interval (Student t)"));
  split->addWidget(top);
  split->addWidget(m_table);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 1);
  outer->addWidget(split, 1);

  connect(m_run, &QPushButton::clicked, this, [this] {
    QString err;
    if (!run(extraSets(), &err)) setStatus(err, true);
  });
  connect(m_panel.cancelButton(), &QPushButton::clicked, this, &TiltPage::cancel);
  m_panel.follow(m_watcher, false);  // the stage text goes through onProgressText (the live angle)
  connect(&m_watcher, &QFutureWatcher<TiltOutcome>::progressTextChanged, this, &TiltPage::onProgressText);
  connect(&m_watcher, &QFutureWatcher<TiltOutcome>::resultReadyAt, this, &TiltPage::onResult);
  connect(&m_watcher, &QFutureWatcher<TiltOutcome>::finished, this, &TiltPage::onFinished);
  connect(&m_project, &Project::documentChanged, this, &TiltPage::loadFromProject);
  loadFromProject();
}

TiltPage::~TiltPage() { m_panel.stopAndWait(m_watcher); }

QStringList TiltPage::extraSets() const {
  QStringList out;
  for (const auto& s : m_sets->text().split(';', Qt::SkipEmptyParts))
    if (!s.trimmed().isEmpty()) out << s.trimmed();
  return out;
}
void TiltPage::setExtraSets(const QStringList& sets) { m_sets->setText(sets.join(QStringLiteral("; "))); }

bool TiltPage::isRunning() const { return m_panel.running(); }
int TiltPage::progressValue() const { return m_panel.progress()->value(); }
QString TiltPage::stageText() const { return m_panel.stage()->text(); }
QString TiltPage::statusText() const { return m_panel.status()->text(); }
QStringList TiltPage::warningsShown() const { return m_panel.warnings()->warnings(); }

void TiltPage::setStatus(const QString& text, bool error) { m_panel.setStatus(text, error); }

// Run only for a tilting-box case and not while running; Cancel only while running (the
// rule of the roll and sweep pages).
void TiltPage::updateButtons() {
  m_run->setEnabled(m_project.kind() == assess::DocumentKind::Tilt && !m_panel.running());
}

bool TiltPage::run(const QStringList& edits, QString* error) {
  if (m_panel.running()) return false;
  if (m_project.kind() != assess::DocumentKind::Tilt) {
    if (error) *error = tr("This project is not a tilting-box case (open one such as examples/quick-tilt.json).");
    return false;
  }
  assess::TiltRequest req;
  try {
    nlohmann::json doc = m_project.document();
    std::vector<std::string> sets;
    for (const auto& s : edits) sets.push_back(s.toStdString());
    if (m_seeds->value() > 0) sets.push_back("/tilt/seeds=" + std::to_string(m_seeds->value()));
    const std::string file = m_project.inputFile().toStdString();
    assess::applySets(doc, sets, file);
    req = assess::parseTiltCase(doc, file, m_project.baseDir().toStdString());
    const auto model = core::compile(req.base.world);
    std::vector<std::array<double, 4>> walls;
    for (const auto& sg : model->segments) walls.push_back({sg.a.x(), sg.a.y(), sg.b.x(), sg.b.y()});
    m_particles->setWalls(std::move(walls));
  } catch (const core::InputError& e) {
    if (error) *error = QString::fromStdString(e.diagnostics().str());
    return false;
  }
  m_motionSpeed = req.criteria.motionSpeed;
  m_seedCount = req.seeds.size();
  m_protocol = req.protocol;
  m_seedNumbers = req.seeds;
  m_live.clear();
  m_liveSamples = m_liveFrames = 0;
  m_result.reset();
  m_liveAngle = 0.0;
  // Live views: every sample of the CoM curve and the particles at up to 30 Hz, from the
  // worker thread(s) to this one (TiltLive).
  req.frameInterval = 1.0 / 30;
  req.observer = std::make_shared<TiltLive>(
      this, [this](std::size_t k, const assess::TiltSample& t) { onLiveSample(k, t); },
      [this](std::size_t k, std::shared_ptr<const assess::TiltSnapshot> f) { onLiveFrame(k, f); });
  m_particles->setSnapshot(std::nullopt, m_motionSpeed);
  m_particles->setAngle(0.0);
  m_particles->setCaption(tr("filling the box..."));
  m_table->setRowCount(0);
  const assess::CancelToken token = m_panel.begin(tr("Running %n seed(s)...", nullptr, static_cast<int>(m_seedCount)));
  showLivePlot();
  updateButtons();
  emit runningChanged(true);
  // warnings as they come (the case's are said before the pour), and with every outcome
  m_watcher.setFuture(startTilt(std::move(req), token, m_panel.warnings()->liveSink(m_panel.runningFlag())));
  return true;
}

// The service checks the token at every probe (milliseconds of work apart).
void TiltPage::cancel() { m_panel.cancel(); }

void TiltPage::onProgressText(const QString& text) {
  m_panel.stage()->setText(text);
  if (auto a = stageAngle(text)) {
    if (!m_liveAngle || std::fabs(*m_liveAngle - *a) > 1e-12) {
      m_liveAngle = *a;
      showLivePlot();
    }
  }
}

void TiltPage::onLiveSample(std::size_t seedIndex, const assess::TiltSample& s) {
  if (!m_panel.running()) return;
  ++m_liveSamples;
  m_live[seedIndex].push_back(s);
  m_liveAngle = s.angle;
  showLivePlot();
}

void TiltPage::onLiveFrame(std::size_t seedIndex, const std::shared_ptr<const assess::TiltSnapshot>& snap) {
  if (!m_panel.running() || !snap) return;
  ++m_liveFrames;
  m_particles->setSnapshot(*snap, m_motionSpeed);
  const std::uint64_t seed = seedIndex < m_seedNumbers.size() ? m_seedNumbers[seedIndex] : seedIndex + 1;
  m_particles->setCaption(tr("seed %1 (%2 of %3), live").arg(seed).arg(seedIndex + 1).arg(m_seedCount));
}

void TiltPage::showLivePlot() {
  assess::TiltResult r = m_result ? *m_result : assess::TiltResult{};
  r.protocol = m_protocol;
  for (const auto& [k, curve] : m_live) {
    if (k < r.seeds.size() && m_result) continue;  // finished: its curve is in the result
    assess::TiltSeedResult s;
    s.seed = k < m_seedNumbers.size() ? m_seedNumbers[k] : k + 1;
    s.curve = curve;
    r.seeds.push_back(std::move(s));
  }
  m_plot->setSvg(assess::tiltComPlot(r, m_liveAngle).render());
}

void TiltPage::onResult(int index) {
  const TiltOutcome o = m_watcher.resultAt(index);
  m_panel.warnings()->addWarnings(o.warnings);
  if (!o.hasValue) return;
  m_panel.warnings()->addWarnings(toQStringList(o.value.warnings));
  m_result = o.value;
  // finished seeds' live curves give way to their results
  for (auto it = m_live.begin(); it != m_live.end();) it = it->first < o.value.seeds.size() ? m_live.erase(it) : std::next(it);
  showResult(o.value, !o.final);
}

void TiltPage::onFinished() {
  m_live.clear();
  const TiltOutcome last = RunPanel::lastOutcome(m_watcher);
  // the run's warnings: the sink's, then the result's (the same ones, mostly), each once
  m_panel.warnings()->addWarnings(last.warnings);
  if (last.hasValue) m_panel.warnings()->addWarnings(toQStringList(last.value.warnings));
  if (!last.error.isEmpty()) {
    m_panel.failed(last.error);
  } else if (last.hasValue) {
    m_result = last.value;
    m_liveAngle.reset();
    m_particles->setCaption(tr("no critical angle reached: snapshots are taken at heap formation and bulk sliding"));
    showResult(last.value, false);
    m_project.setResult("tilt", last.value.toJson());
    const auto done = last.value.seeds.size();
    if (last.cancelled)
      m_panel.cancelled(tr("Cancelled: %1 of %2 seed(s) finished and kept").arg(done).arg(m_seedCount) + m_panel.statusEnd());
    else
      m_panel.done(tr("Done: %1 seed(s)").arg(done) + m_panel.statusEnd());
  } else if (last.cancelled) {
    m_panel.cancelled(tr("Cancelled: nothing kept") + m_panel.statusEnd());
  } else {
    m_panel.failed(tr("The run ended without a result."));
  }
  updateButtons();
  emit runningChanged(false);
  emit runFinished(last.cancelled, last.error);
}

void TiltPage::showResult(const assess::TiltResult& r, bool live) {
  if (live && m_panel.running()) showLivePlot();
  else m_plot->setSvg(assess::tiltComPlot(r, std::nullopt).render());
  m_table->setRowCount(0);
  auto addRow = [&](const QStringList& cells) {
    const int row = m_table->rowCount();
    m_table->insertRow(row);
    for (int c = 0; c < cells.size(); ++c) m_table->setItem(row, c, new QTableWidgetItem(cells[c]));
  };
  for (const auto& s : r.seeds)
    addRow({QString::number(s.seed), QString::number(s.particles), estimate(s.angles.heapFormation), estimate(s.angles.repose),
            estimate(s.angles.surfaceAfterFailure)});
  auto stat = [](const assess::AngleStats& a) {
    if (!a.count) return QStringLiteral("-");
    QString t = degText(a.mean);
    if (std::isfinite(a.ci95Half)) t += QStringLiteral(" \u00b1 ") + degText(a.ci95Half);
    return t;
  };
  if (!r.seeds.empty()) addRow({tr("mean"), QString(), stat(r.heapFormation), stat(r.repose), stat(r.surfaceAfterFailure)});
  if (!live || !m_panel.running()) {
    // the latest finished seed's snapshot: bulk sliding if reached, else heap formation
    for (auto it = r.seeds.rbegin(); it != r.seeds.rend(); ++it) {
      const auto& snap = it->reposeSnapshot ? it->reposeSnapshot : it->heapSnapshot;
      if (snap) {
        m_particles->setSnapshot(*snap, m_motionSpeed);
        m_particles->setCaption(tr("seed %1, %2").arg(it->seed).arg(it->reposeSnapshot ? tr("bulk sliding") : tr("heap formation")));
        break;
      }
    }
  }
}

void TiltPage::loadFromProject() {
  if (m_panel.running()) return;
  m_result.reset();
  m_table->setRowCount(0);
  m_panel.warnings()->clearWarnings();
  m_particles->setSnapshot(std::nullopt, m_motionSpeed);
  m_panel.clearProgress();
  const bool isTilt = m_project.kind() == assess::DocumentKind::Tilt;
  updateButtons();
  if (!isTilt) {
    m_particles->setWalls({});
    m_particles->setCaption(tr("Open a tilting-box case (e.g. examples/quick-tilt.json) to run the test."));
    m_plot->setMessage(tr("No tilting-box case in this project."));
    setStatus(QString());
    return;
  }
  try {
    const auto req = assess::parseTiltCase(m_project.document(), m_project.inputFile().toStdString(), m_project.baseDir().toStdString());
    const auto model = core::compile(req.base.world);
    std::vector<std::array<double, 4>> walls;
    for (const auto& sg : model->segments) walls.push_back({sg.a.x(), sg.a.y(), sg.b.x(), sg.b.y()});
    m_particles->setWalls(std::move(walls));
    m_motionSpeed = req.criteria.motionSpeed;
    m_particles->setCaption(tr("the empty box: run the test to see the cargo"));
  } catch (const core::InputError&) {
    m_particles->setWalls({});
    m_particles->setCaption(tr("The case has errors (see the Condition page)."));
  }
  const auto& res = m_project.results();
  if (auto it = res.find("tilt"); it != res.end()) {
    try {
      m_result = assess::tiltResultFromJson(*it);
      showResult(*m_result, false);
      m_particles->setCaption(tr("saved result: particle snapshots are not stored in the project; run again to see them"));
      m_panel.warnings()->addWarnings(toQStringList(m_result->warnings));  // kept in the result
      setStatus(tr("Result read back from the project: %1 seed(s)%2%3.")
                    .arg(m_result->seeds.size())
                    .arg(m_result->complete ? QString() : tr(", incomplete (cancelled)"))
                    .arg(m_panel.warnings()->statusSuffix()));
    } catch (const core::InputError& e) {
      setStatus(QString::fromStdString(e.diagnostics().str()), true);
    }
  } else {
    m_plot->setMessage(tr("The CoM displacement against tilt appears here as seeds finish."));
    setStatus(tr("Ready."));
  }
}

}  // namespace bulkshift::gui
