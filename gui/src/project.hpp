#pragma once
// A project: one input document (a tilt or pour case, a roll case, a loading condition or a
// vessel file) with the results computed from it. Saved as one JSON file
// (schema bulkshift.gui-project/1, docs/gui.md); plain input files open as unsaved projects.
#include <QObject>
#include <QString>

#include <nlohmann/json.hpp>

#include "bulkshift/assess/document_check.hpp"
#include "bulkshift/core/diagnostics.hpp"

namespace bulkshift::gui {

inline constexpr const char* kProjectSchema = "bulkshift.gui-project/1";

class Project : public QObject {
  Q_OBJECT
 public:
  explicit Project(QObject* parent = nullptr);

  /// Reads a project or any input file the CLI takes. On failure returns false, fills
  /// `error` with the CLI's message lines and leaves this project unchanged.
  bool load(const QString& path, QString* error);
  /// Writes the project file (atomically); on success the project is clean and named `path`.
  bool save(const QString& path, QString* error);
  /// An empty tilt case (examples/quick-tilt.json's content if found, else a minimal case).
  void reset();

  assess::DocumentKind kind() const { return m_kind; }
  const nlohmann::json& document() const { return m_document; }
  /// The file messages name (the input file, or the project file).
  QString inputFile() const { return m_inputFile; }
  /// Relative file references in the document resolve against this folder.
  QString baseDir() const { return m_baseDir; }
  /// The project file ("" until saved as a project).
  QString projectPath() const { return m_projectPath; }
  bool isDirty() const { return m_dirty; }
  QString displayName() const;

  /// Applies "POINTER=VALUE" (assess::applySets, the CLI's --set) and re-checks.
  bool setValue(const std::string& pointer, const std::string& value, QString* error);
  /// The document's diagnostics (assess::checkDocument), cached until the next edit.
  const core::Diagnostics& diagnostics() const { return m_diag; }

  /// Results by name ("tilt", "roll_frozen", "roll_granular"): result JSON documents.
  const nlohmann::json& results() const { return m_results; }
  void setResult(const std::string& name, nlohmann::json value);
  void clearResults();

 signals:
  void documentChanged();   ///< a new document (load/reset)
  void valueChanged();      ///< an edit (diagnostics re-checked)
  void resultsChanged();
  void dirtyChanged(bool);

 private:
  void setDirty(bool d);
  void recheck();
  assess::DocumentKind m_kind = assess::DocumentKind::Unknown;
  nlohmann::json m_document, m_results = nlohmann::json::object();
  QString m_inputFile, m_baseDir, m_projectPath;
  bool m_dirty = false;
  core::Diagnostics m_diag;
};

}  // namespace bulkshift::gui
