#pragma once
// The main window: the project (New, Open, Save, Save As, recent files, the unsaved-changes
// prompt), the pages (Condition, Tilting box, Roll, Sweep, Report), shortcuts, settings
// (layout and last folder, QSettings) and the About box.
#include <QMainWindow>
#include <QMessageBox>

#include <functional>

class QListWidget;
class QStackedWidget;
class QMenu;

namespace bulkshift::gui {

class Project;
class ConditionPage;
class TiltPage;
class RollPage;
class SweepPage;
class ReportPage;

class MainWindow final : public QMainWindow {
  Q_OBJECT
 public:
  enum Page { Condition = 0, Tilt, Roll, Sweep, Report, PageCount };

  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Opens a project or input file. On failure: false, `error` set, nothing changed.
  bool openFile(const QString& path, QString* error);
  bool saveTo(const QString& path, QString* error);
  void showPage(Page p);
  Page currentPage() const;
  static QString pageName(Page p);

  Project& project() { return *m_project; }
  ConditionPage* conditionPage() const { return m_condition; }
  TiltPage* tiltPage() const { return m_tilt; }
  RollPage* rollPage() const { return m_roll; }
  ReportPage* reportPage() const { return m_report; }
  SweepPage* sweepPage() const { return m_sweep; }
  /// A run in progress on any page (tilt, roll, sweep, assessment).
  bool anyRunning() const;
  QStringList recentFiles() const;
  /// Asked before unsaved changes are dropped (default: a message box); tests replace it.
  void setUnsavedPrompt(std::function<QMessageBox::StandardButton()> prompt) { m_prompt = std::move(prompt); }
  /// Shown for errors (default: a message box); tests replace it.
  void setErrorSink(std::function<void(const QString&)> sink) { m_errorSink = std::move(sink); }

 public slots:
  void newProject();
  void open();
  bool save();
  bool saveAs();
  void about();
  void cancelRuns();

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  bool maybeSave();
  void addRecent(const QString& path);
  void updateRecentMenu();
  void updateTitle();
  void showError(const QString& text);
  QString lastFolder() const;
  void setLastFolder(const QString& path);
  void exportReport(const QString& format);
  Project* m_project = nullptr;
  QListWidget* m_nav = nullptr;
  QStackedWidget* m_stack = nullptr;
  ConditionPage* m_condition = nullptr;
  TiltPage* m_tilt = nullptr;
  RollPage* m_roll = nullptr;
  SweepPage* m_sweep = nullptr;
  ReportPage* m_report = nullptr;
  QMenu* m_recentMenu = nullptr;
  std::function<QMessageBox::StandardButton()> m_prompt;
  std::function<void(const QString&)> m_errorSink;
};

}  // namespace bulkshift::gui
