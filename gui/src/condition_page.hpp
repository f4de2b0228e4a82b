#pragma once
// The input forms: one group per part of the document (ship, holds, cargo, material,
// voyage, the run settings), a row per field with its unit and tooltip, and the parsers'
// diagnostics ("file: /pointer: message", the CLI's lines) next to the field they point to.
#include <QWidget>

#include <map>
#include <string>

class QLabel;
class QLineEdit;
class QListWidget;
class QScrollArea;
class QVBoxLayout;

namespace bulkshift::gui {

class Project;

class ConditionPage final : public QWidget {
  Q_OBJECT
 public:
  explicit ConditionPage(Project& project, QWidget* parent = nullptr);

  /// The editor of a field (nullptr if the document has no such scalar field).
  QLineEdit* editor(const std::string& pointer) const;
  /// The inline error text shown under a field ("" if none).
  QString fieldError(const std::string& pointer) const;
  /// Sets the field's text and commits it as the user would (Enter).
  bool edit(const std::string& pointer, const QString& text);
  QStringList diagnosticLines() const;

 private:
  struct Row {
    QLineEdit* edit = nullptr;
    QLabel* error = nullptr;
  };
  void rebuild();
  void refreshErrors();
  void commit(const std::string& pointer);
  Project& m_project;
  QWidget* m_formHost = nullptr;
  QScrollArea* m_scroll = nullptr;
  QVBoxLayout* m_formLayout = nullptr;
  QLabel* m_kindLabel = nullptr;
  QListWidget* m_diagList = nullptr;
  std::map<std::string, Row> m_rows;
};

/// "Pa", "m", "deg/s", ... from a JSON key's unit suffix ("youngs_modulus_pa" -> "Pa"); "" if none.
QString unitOfKey(const std::string& key);
/// A sentence for the tooltip of a known key; "" if unknown.
QString explainKey(const std::string& pointer);

}  // namespace bulkshift::gui
