#include "project.hpp"

#include <QDir>
#include <QFileInfo>
#include <QSaveFile>

#include "bulkshift/assess/case_io.hpp"

namespace bulkshift::gui {

Project::Project(QObject* parent) : QObject(parent) { reset(); }

void Project::reset() {
  m_document = nlohmann::json{
      {"schema", "bulkshift.case/1"},
      {"description", "New tilting-box test"},
      {"material", {{"name", "new material"}, {"density_kg_m3", 1310}, {"youngs_modulus_pa", 1e6}, {"poisson_ratio", 0.3},
                    {"restitution", 0.5}, {"friction", 0.5}, {"rolling_friction", 0.1}}},
      {"contact", {{"normal", "hertz"}, {"tangential", "mindlin"}, {"rolling", "epsd"}}},
      {"particles", {{"inertia", "sphere"}, {"size", {{"distribution", "uniform"}, {"d_min_m", 0.0025}, {"d_max_m", 0.0035}}}}},
      {"container", {{"type", "tilting_box"}, {"length_m", 0.09}, {"height_m", 0.03}, {"grating_pitch_m", 0.01},
                     {"bar_height_m", 0.004}, {"bar_width_m", 0.002}}},
      {"solver", {{"threads", 1}}},
      {"fill", {{"height_m", 0.03}, {"seed", 1}}},
      {"tilt", {{"protocol", "step"}, {"step_deg", 0.5}, {"step_rate_deg_per_s", 25}, {"max_angle_deg", 50},
                {"stop_after_failure_deg", 3}, {"seeds", 3}}}};
  m_kind = assess::documentKind(m_document);
  m_inputFile = QStringLiteral("untitled.json");
  m_baseDir = QDir::currentPath();
  m_projectPath.clear();
  m_results = nlohmann::json::object();
  recheck();
  setDirty(false);
  emit documentChanged();
  emit resultsChanged();
}

bool Project::load(const QString& path, QString* error) {
  const QFileInfo fi(path);
  nlohmann::json doc;
  try {
    doc = assess::loadJsonDocument(path.toStdString());
  } catch (const core::InputError& e) {
    if (error) *error = QString::fromStdString(e.diagnostics().str());
    return false;
  }
  nlohmann::json document, results = nlohmann::json::object();
  QString inputFile = fi.filePath(), baseDir = fi.absolutePath(), projectPath;
  if (doc.is_object() && doc.value("schema", std::string()) == kProjectSchema) {
    const auto d = doc.find("document");
    if (d == doc.end() || !d->is_object()) {
      if (error) *error = fi.filePath() + QStringLiteral(": /document: expected an input document object");
      return false;
    }
    document = *d;
    if (auto r = doc.find("results"); r != doc.end() && r->is_object()) results = *r;
    if (auto b = doc.find("base_dir"); b != doc.end() && b->is_string())
      baseDir = QDir(fi.absolutePath()).absoluteFilePath(QString::fromStdString(b->get<std::string>()));
    if (auto s = doc.find("input_file"); s != doc.end() && s->is_string()) inputFile = QString::fromStdString(s->get<std::string>());
    projectPath = fi.absoluteFilePath();
  } else {
    document = doc;
  }
  const auto k = assess::documentKind(document);
  if (k == assess::DocumentKind::Unknown) {
    if (error)
      *error = QString::fromStdString(assess::checkDocument(document, fi.filePath().toStdString(), baseDir.toStdString()).str());
    return false;
  }
  m_document = std::move(document);
  m_results = std::move(results);
  m_kind = k;
  m_inputFile = inputFile;
  m_baseDir = baseDir;
  m_projectPath = projectPath;
  recheck();
  setDirty(false);
  emit documentChanged();
  emit resultsChanged();
  return true;
}

bool Project::save(const QString& path, QString* error) {
  const QFileInfo fi(path);
  nlohmann::json j{{"schema", kProjectSchema},
                   {"kind", assess::toString(m_kind)},
                   {"input_file", m_inputFile.toStdString()},
                   {"base_dir", QDir(fi.absolutePath()).relativeFilePath(m_baseDir).toStdString()},
                   {"document", m_document},
                   {"results", m_results}};
  if (j["base_dir"].get<std::string>().empty()) j["base_dir"] = ".";
  const std::string text = j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(text.data(), static_cast<qint64>(text.size())) != static_cast<qint64>(text.size()) ||
      !f.commit()) {
    if (error) *error = path + QStringLiteral(": cannot write: ") + f.errorString();
    return false;
  }
  m_projectPath = fi.absoluteFilePath();
  setDirty(false);
  return true;
}

QString Project::displayName() const {
  return QFileInfo(m_projectPath.isEmpty() ? m_inputFile : m_projectPath).fileName();
}

bool Project::setValue(const std::string& pointer, const std::string& value, QString* error) {
  nlohmann::json doc = m_document;
  try {
    assess::applySets(doc, {pointer + "=" + value}, m_inputFile.toStdString());
  } catch (const core::InputError& e) {
    if (error) *error = QString::fromStdString(e.diagnostics().str());
    return false;
  }
  if (doc == m_document) return true;
  m_document = std::move(doc);
  recheck();
  setDirty(true);
  emit valueChanged();
  return true;
}

void Project::setResult(const std::string& name, nlohmann::json value) {
  m_results[name] = std::move(value);
  setDirty(true);
  emit resultsChanged();
}

void Project::clearResults() {
  if (m_results.empty()) return;
  m_results = nlohmann::json::object();
  setDirty(true);
  emit resultsChanged();
}

void Project::setDirty(bool d) {
  if (m_dirty == d) return;
  m_dirty = d;
  emit dirtyChanged(d);
}

void Project::recheck() {
  m_diag = assess::checkDocument(m_document, m_inputFile.toStdString(), m_baseDir.toStdString());
}

}  // namespace bulkshift::gui
