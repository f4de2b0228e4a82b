#pragma once
// The custom views: the particles in the tilting box (QPainter), a plot or picture drawn
// from an SVG string (QtSvg, the same SVG the reports carry), the hull section with
// its waterline and hold (QPainter), and the warnings of a run.
#include <QLabel>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QStringList>
#include <QSvgRenderer>
#include <QWidget>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bulkshift/assess/hull.hpp"
#include "bulkshift/assess/roll.hpp"
#include "bulkshift/assess/tilt.hpp"

namespace bulkshift::gui {

/// The tilting box and its particles, coloured by kinetic energy as the seed's Fig. 3 and
/// the tilt snapshots: red at rest, blue moving (log scale, 0.1 to 10 x the motion
/// threshold 0.5 motionSpeed^2 m g d_mean).
class ParticleView final : public QWidget {
  Q_OBJECT
 public:
  explicit ParticleView(QWidget* parent = nullptr);
  /// Box-frame wall segments (ax, ay, bx, by), pivot at the origin.
  void setWalls(std::vector<std::array<double, 4>> walls);
  void setSnapshot(std::optional<assess::TiltSnapshot> snap, double motionSpeed);
  /// Tilt of the box (rad) when there is no snapshot, or to show the run's current angle.
  void setAngle(double angle);
  void setCaption(const QString& caption);
  QSize sizeHint() const override { return {520, 260}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  std::vector<std::array<double, 4>> m_walls;
  std::optional<assess::TiltSnapshot> m_snap;
  double m_motionSpeed = 0.05;
  double m_angle = 0.0;
  QString m_caption;
};

/// Draws an SVG document scaled to fit, keeping its aspect ratio; a message when empty.
class SvgView final : public QWidget {
  Q_OBJECT
 public:
  explicit SvgView(QWidget* parent = nullptr);
  void setSvg(const std::string& svg);
  void setMessage(const QString& text);
  QSize sizeHint() const override { return {560, 340}; }
  bool isEmpty() const { return !m_renderer.isValid(); }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  QSvgRenderer m_renderer;
  QString m_message;
  QPixmap m_cache;  ///< the SVG drawn at the widget's size (repaints only blit it)
};

/// The hull section heeled by phi about O = (0, draft), the calm waterline, the hold and its
/// cargo (a level block up to the fill height, or the cargo's centre of mass if given).
class HullView final : public QWidget {
  Q_OBJECT
 public:
  explicit HullView(QWidget* parent = nullptr);
  void setVessel(std::optional<assess::Vessel> v, std::size_t hold, double fillHeight);
  void setHeel(double phi, std::optional<core::Vec2> cargoCom = std::nullopt);
  /// The granular cargo's particles (hull axes) drawn instead of the level block, coloured
  /// by kinetic energy as the tilting box; null or empty: the block.
  void setParticles(std::shared_ptr<const assess::RollFrame> frame);
  void setMessage(const QString& text);
  QSize sizeHint() const override { return {420, 300}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  std::optional<assess::Vessel> m_vessel;
  std::size_t m_hold = 0;
  double m_fill = 0.0, m_phi = 0.0;
  std::optional<core::Vec2> m_com;
  std::shared_ptr<const assess::RollFrame> m_frame;
  QString m_message;
};

/// The warnings of a run, read-only and in full (wrapped, selectable), one paragraph each as
/// the Condition page lists them ("warning: path: message", the CLI's "bulkshift: warning:"
/// lines); identical warnings once, in the order they came. Hidden while there are none.
class WarningBox final : public QPlainTextEdit {
  Q_OBJECT
 public:
  explicit WarningBox(QWidget* parent = nullptr);
  /// Adds those of `warnings` not on show yet, in order, and shows the box if any.
  void addWarnings(const QStringList& warnings);
  /// Empties and hides the box.
  void clearWarnings();
  /// The warnings on show, as the service gave them (without the "warning: " before each).
  const QStringList& warnings() const { return m_warnings; }
  /// "" (none), ", 1 warning", ", 3 warnings": appended to the pages' status lines.
  QString statusSuffix() const;
  QSize sizeHint() const override;
  /// A sink for a service's warnings as they come, from any thread: each is added here, on
  /// this box's thread, while `*running` is true (the outcome of a run brings them all again,
  /// so one that arrives after the run has ended is dropped). `running` must outlive the box.
  std::function<void(const QString&)> liveSink(const bool* running);

 private:
  QStringList m_warnings;
};

/// Sets a page's status line: `text`, in the error colour if `error`.
void showStatus(QLabel* status, const QString& text, bool error);

/// "#rrggbb" of rules::svg::redToBlue as a QColor.
QColor keColor(double t);

}  // namespace bulkshift::gui
