#include "condition_page.hpp"

#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QScrollArea>
#include <QSplitter>
#include <QVBoxLayout>

#include <algorithm>
#include <utility>
#include <vector>

#include "bulkshift/assess/document_check.hpp"
#include "project.hpp"

namespace bulkshift::gui {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

QString groupTitle(const std::string& key, assess::DocumentKind kind) {
  static const std::map<std::string, const char*> titles{
      {"material", "Material (cargo grains)"},
      {"wall_material", "Material (walls)"},
      {"contact", "Material: contact laws"},
      {"particles", "Cargo: particles"},
      {"fill", "Cargo: fill"},
      {"cargo", "Cargo"},
      {"container", "Hold (tilting box / container)"},
      {"solver", "Solver"},
      {"tilt", "Tilting-box test"},
      {"output", "Output"},
      {"wave", "Voyage: regular beam sea"},
      {"roll", "Roll run"},
      {"margins", "Capsize margins"},
      {"hull", "Ship: hull section"},
      {"holds", "Holds"},
      {"downflooding_points", "Ship: downflooding points"},
      {"ship", "Ship"},
      {"loading", "Loading: masses and tanks"},
      {"voyage", "Voyage / sea state"},
      {"simulations", "Simulations"},
  };
  if (auto it = titles.find(key); it != titles.end()) return QObject::tr(it->second);
  if (key.empty()) return kind == assess::DocumentKind::Vessel      ? QObject::tr("Ship")
                          : kind == assess::DocumentKind::Roll      ? QObject::tr("Ship, hold and case")
                          : kind == assess::DocumentKind::Condition ? QObject::tr("Loading condition")
                                                                    : QObject::tr("General");
  return QString::fromStdString(key);
}

int groupOrder(const std::string& key) {
  static const std::vector<std::string> order{"",          "ship",     "loading", "hull",     "holds", "downflooding_points", "container", "cargo", "voyage", "simulations",
                                              "particles", "fill",     "material", "wall_material", "contact", "wave",
                                              "roll",      "margins",  "tilt",  "solver", "output"};
  for (std::size_t k = 0; k < order.size(); ++k)
    if (order[k] == key) return static_cast<int>(k);
  return 100;
}

QString valueText(const nlohmann::json& v) {
  if (v.is_string()) return QString::fromStdString(v.get<std::string>());
  return QString::fromStdString(v.dump());
}

/// Leaves (scalars and short arrays of scalars; other arrays as one JSON field) under `node`.
void leaves(const nlohmann::json& node, const std::string& pointer, std::vector<std::pair<std::string, const nlohmann::json*>>& out) {
  if (node.is_object()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it.key().rfind('_', 0) == 0) continue;  // _source, _notes: comments
      leaves(*it, pointer + "/" + it.key(), out);
    }
    return;
  }
  out.emplace_back(pointer, &node);
}

}  // namespace

QString unitOfKey(const std::string& key) {
  static const std::vector<std::pair<std::string, const char*>> units{
      {"_kg_m3", "kg/m\u00b3"},        {"_kg_per_m3", "kg/m\u00b3"},   {"_deg_per_s", "deg/s"},   {"_rad_per_s", "rad/s"},
      {"_m_per_s2", "m/s\u00b2"},      {"_kg_m2", "kg m\u00b2"},       {"_n_m_s_per_rad", "N m s/rad"},
      {"_n_m_s2_per_rad2", "N m s\u00b2/rad\u00b2"}, {"_pa", "Pa"},   {"_deg", "deg"},           {"_kg", "kg"},
      {"_m", "m"},                     {"_s", "s"},                    {"_j", "J"},               {"_n", "N"}};
  for (const auto& [suffix, unit] : units)
    if (endsWith(key, suffix)) return QString::fromUtf8(unit);
  static const std::vector<std::string> dimensionless{"poisson_ratio", "restitution", "friction", "rolling_friction",
                                                      "damping_ratio", "wave_slope_coefficient", "steady_periods", "seeds",
                                                      "seed", "threads"};
  for (const auto& d : dimensionless)
    if (key == d) return QStringLiteral("-");
  return {};
}

QString explainKey(const std::string& pointer) {
  static const std::vector<std::pair<std::string, const char*>> known{
      {"density_kg_m3", "Solid density of one grain (not the bulk density), kg/m\u00b3."},
      {"youngs_modulus_pa", "Young's modulus of the grains, Pa; sets the contact stiffness and the time step (softer: larger step)."},
      {"poisson_ratio", "Poisson's ratio of the grains, 0 to 0.5."},
      {"restitution", "Coefficient of restitution of a head-on impact, 0 to 1 (damping is derived from it)."},
      {"friction", "Sliding (Coulomb) friction coefficient between grains, >= 0."},
      {"rolling_friction", "Rolling resistance coefficient (shape effect of non-round grains), >= 0."},
      {"d_min_m", "Smallest grain diameter, m."},
      {"d_max_m", "Largest grain diameter, m."},
      {"height_m", "Height, m (for the fill: the level the cargo is poured and struck off to)."},
      {"length_m", "Length, m (tilting box: interior length along the base; vessel: the length the section is extruded over)."},
      {"seed", "Random seed of the pour (the same seed gives the same packing bit for bit)."},
      {"seeds", "Number of repeats (seeds fill.seed, fill.seed+1, ...) or a list of seeds."},
      {"threads", "Threads of the DEM solver (results are identical for any count)."},
      {"protocol", "Tilting protocol: \"step\" (quasi-static step and relax) or \"continuous\" (constant rate)."},
      {"step_deg", "Tilt per step of the step-and-relax protocol, deg."},
      {"rate_deg_per_s", "Constant tilt rate of the continuous protocol, deg/s (IMSBC: 0.3 deg/s)."},
      {"max_angle_deg", "Tilt to at least this angle, deg (IMSBC: 50 deg)."},
      {"stop_after_failure_deg", "Stop this many degrees after bulk sliding is confirmed (negative: always to the maximum)."},
      {"omega_rad_per_s", "Wave (encounter) frequency, rad/s."},
      {"amplitude_m", "Wave amplitude A, m."},
      {"phase_deg", "Wave phase at t = 0, deg."},
      {"ramp_s", "The wave is ramped in linearly over this time, s (0: full amplitude at once)."},
      {"duration_s", "Simulated time, s."},
      {"initial_heel_deg", "Heel at t = 0, deg."},
      {"mode", "Cargo model: \"frozen\" (rigid body of the same mass and centre of mass) or \"granular\" (DEM)."},
      {"vessel", "The vessel file (hull section, mass model, holds), relative to this case's folder."},
      {"hold", "The hold (by name) the cargo fills."},
      {"draft_m", "Calm (design) draft T, m."},
      {"kg_m", "Vertical centre of gravity above the keel, m."},
  };
  const auto slash = pointer.find_last_of('/');
  const std::string key = slash == std::string::npos ? pointer : pointer.substr(slash + 1);
  for (const auto& [k, text] : known)
    if (k == key) return QObject::tr(text);
  return {};
}

ConditionPage::ConditionPage(Project& project, QWidget* parent) : QWidget(parent), m_project(project) {
  auto* outer = new QVBoxLayout(this);
  m_kindLabel = new QLabel(this);
  m_kindLabel->setWordWrap(true);
  outer->addWidget(m_kindLabel);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->setObjectName(QStringLiteral("conditionSplitter"));
  auto* scroll = new QScrollArea(split);
  m_scroll = scroll;
  scroll->setWidgetResizable(true);
  m_formHost = new QWidget(scroll);
  m_formLayout = new QVBoxLayout(m_formHost);
  scroll->setWidget(m_formHost);
  m_diagList = new QListWidget(split);
  m_diagList->setToolTip(tr("Every problem the parser found, as the CLI prints it (file: /pointer: message). Click to go to the field."));
  split->addWidget(scroll);
  split->addWidget(m_diagList);
  split->setStretchFactor(0, 4);
  split->setStretchFactor(1, 1);
  split->setSizes({600, 110});
  outer->addWidget(split);
  connect(m_diagList, &QListWidget::itemActivated, this, [this](QListWidgetItem* it) {
    const std::string ptr = it->data(Qt::UserRole).toString().toStdString();
    if (auto* e = editor(ptr)) e->setFocus();
  });
  connect(m_diagList, &QListWidget::itemClicked, m_diagList, &QListWidget::itemActivated);
  connect(&m_project, &Project::documentChanged, this, &ConditionPage::rebuild);
  connect(&m_project, &Project::valueChanged, this, &ConditionPage::refreshErrors);
  rebuild();
}

void ConditionPage::rebuild() {
  m_rows.clear();
  while (auto* item = m_formLayout->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  const auto& doc = m_project.document();
  const auto kind = m_project.kind();
  m_kindLabel->setText(tr("<b>%1</b> &mdash; %2 (%3)")
                           .arg(m_project.displayName().toHtmlEscaped(),
                                QString::fromLatin1(assess::toString(kind)),
                                m_project.inputFile().toHtmlEscaped()));
  // group the leaves by their top-level key (scalars at the top level go to the first group)
  std::map<std::string, std::vector<std::pair<std::string, const nlohmann::json*>>> groups;
  if (doc.is_object())
    for (auto it = doc.begin(); it != doc.end(); ++it) {
      if (it.key() == "schema" || it.key().rfind('_', 0) == 0) continue;
      const bool nested = it->is_object();
      auto& g = groups[nested ? it.key() : std::string()];
      leaves(*it, "/" + it.key(), g);
    }
  std::vector<std::string> keys;
  for (const auto& [k, v] : groups) keys.push_back(k);
  std::stable_sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return groupOrder(a) < groupOrder(b); });
  for (const auto& key : keys) {
    auto* box = new QGroupBox(groupTitle(key, kind), m_formHost);
    auto* form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    for (const auto& [ptr, value] : groups[key]) {
      const std::string label = key.empty() ? ptr.substr(1) : ptr.substr(key.size() + 2);
      const auto slash = ptr.find_last_of('/');
      const QString unit = unitOfKey(ptr.substr(slash + 1));
      auto* row = new QWidget(box);
      auto* rl = new QGridLayout(row);
      rl->setContentsMargins(0, 0, 0, 0);
      auto* lineEdit = new QLineEdit(valueText(*value), row);
      lineEdit->setObjectName(QString::fromStdString(ptr));
      QString tip = explainKey(ptr);
      tip += (tip.isEmpty() ? QString() : QStringLiteral("\n")) + tr("JSON pointer %1 (docs/input-format.md)").arg(QString::fromStdString(ptr));
      lineEdit->setToolTip(tip);
      auto* unitLabel = new QLabel(unit.isEmpty() ? QString() : unit, row);
      unitLabel->setMinimumWidth(60);
      auto* err = new QLabel(row);
      err->setStyleSheet(QStringLiteral("color: #b00020;"));
      err->setWordWrap(true);
      err->setVisible(false);
      rl->addWidget(lineEdit, 0, 0);
      rl->addWidget(unitLabel, 0, 1);
      rl->addWidget(err, 1, 0, 1, 2);
      rl->setColumnStretch(0, 1);
      auto* name = new QLabel(QString::fromStdString(label).replace('/', QStringLiteral(" / ")), box);
      name->setToolTip(tip);
      form->addRow(name, row);
      m_rows[ptr] = Row{lineEdit, err};
      connect(lineEdit, &QLineEdit::editingFinished, this, [this, p = ptr] { commit(p); });
    }
    m_formLayout->addWidget(box);
  }
  m_formLayout->addStretch(1);
  refreshErrors();
}

void ConditionPage::commit(const std::string& pointer) {
  auto it = m_rows.find(pointer);
  if (it == m_rows.end()) return;
  QString error;
  if (!m_project.setValue(pointer, it->second.edit->text().toStdString(), &error)) {
    it->second.error->setText(error);
    it->second.error->setVisible(true);
  }
}

void ConditionPage::refreshErrors() {
  for (auto& [p, row] : m_rows) {
    row.error->clear();
    row.error->setVisible(false);
  }
  m_diagList->clear();
  for (const auto& d : m_project.diagnostics().items) {
    const QString line = (d.severity == core::Severity::Error ? tr("error: ") : d.severity == core::Severity::Warning ? tr("warning: ") : tr("note: ")) +
                         QString::fromStdString(d.path.empty() ? d.message : d.path + ": " + d.message);
    const std::string ptr = assess::diagnosticPointer(d.path);
    // the field it points to, else the nearest field above it, else the first field below it
    Row* target = nullptr;
    std::string best;
    for (auto& [p, row] : m_rows)
      if ((ptr == p || ptr.rfind(p + "/", 0) == 0) && p.size() > best.size()) {
        best = p;
        target = &row;
      }
    if (!target && !ptr.empty())
      for (auto& [p, row] : m_rows)
        if (p.rfind(ptr + "/", 0) == 0) {
          best = p;
          target = &row;
          break;
        }
    auto* item = new QListWidgetItem(line, m_diagList);
    item->setData(Qt::UserRole, QString::fromStdString(best));
    item->setForeground(d.severity == core::Severity::Error ? QColor(0xb0, 0x00, 0x20) : QColor(0x80, 0x60, 0x00));
    if (target) {
      const QString prev = target->error->text();
      target->error->setText(prev.isEmpty() ? line : prev + "\n" + line);
      target->error->setVisible(true);
    }
  }
  if (m_project.diagnostics().items.empty()) {
    auto* item = new QListWidgetItem(tr("No problems found: the document reads as the CLI would read it."), m_diagList);
    item->setForeground(QColor(0x20, 0x70, 0x20));
  }
}

QLineEdit* ConditionPage::editor(const std::string& pointer) const {
  auto it = m_rows.find(pointer);
  return it == m_rows.end() ? nullptr : it->second.edit;
}

QString ConditionPage::fieldError(const std::string& pointer) const {
  auto it = m_rows.find(pointer);
  return it == m_rows.end() ? QString() : it->second.error->text();
}

bool ConditionPage::edit(const std::string& pointer, const QString& text) {
  auto* e = editor(pointer);
  if (!e) return false;
  e->setText(text);
  commit(pointer);
  m_scroll->ensureWidgetVisible(e, 50, 120);
  return true;
}

QStringList ConditionPage::diagnosticLines() const {
  QStringList out;
  for (int i = 0; i < m_diagList->count(); ++i) out << m_diagList->item(i)->text();
  return out;
}

}  // namespace bulkshift::gui
