#include "views.hpp"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

#include "bulkshift/rules/svg_plot.hpp"

namespace bulkshift::gui {

QColor keColor(double t) { return QColor(QString::fromStdString(rules::svg::redToBlue(std::clamp(t, 0.0, 1.0)))); }

// ---- WarningBox ------------------------------------------------------------------------

WarningBox::WarningBox(QWidget* parent) : QPlainTextEdit(parent) {
  setReadOnly(true);
  setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
  setLineWrapMode(QPlainTextEdit::WidgetWidth);
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  setStyleSheet(QStringLiteral("color: #806000;"));  // the Condition page's warning colour
  setToolTip(tr("The warnings of the last run, as the CLI prints them (bulkshift: warning: ...), each once"));
  setVisible(false);
}

QSize WarningBox::sizeHint() const {
  // up to about five lines of text, then it scrolls
  const int h = fontMetrics().lineSpacing() * 5 + 2 * frameWidth() + static_cast<int>(2 * document()->documentMargin()) + 4;
  return {QPlainTextEdit::sizeHint().width(), h};
}

void WarningBox::addWarnings(const QStringList& warnings) {
  bool added = false;
  for (const auto& w : warnings) {
    if (w.isEmpty() || m_warnings.contains(w)) continue;
    m_warnings << w;
    appendPlainText(tr("warning: ") + w);
    added = true;
  }
  if (added) {
    moveCursor(QTextCursor::Start);
    setVisible(true);
  }
}

void WarningBox::clearWarnings() {
  m_warnings.clear();
  clear();
  setVisible(false);
}

std::function<void(const QString&)> WarningBox::liveSink(const bool* running) {
  return [this, running](const QString& w) {
    QMetaObject::invokeMethod(
        this, [this, running, w] {
          if (*running) addWarnings({w});
        },
        Qt::QueuedConnection);
  };
}

void showStatus(QLabel* status, const QString& text, bool error) {
  status->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
  status->setText(text);
}

QString WarningBox::statusSuffix() const {
  const auto n = m_warnings.size();
  if (n == 0) return {};
  return n == 1 ? tr(", 1 warning") : tr(", %1 warnings").arg(n);
}

// ---- ParticleView ----------------------------------------------------------------------

ParticleView::ParticleView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(240, 140);
  setToolTip(tr("The particles in the tilting box, coloured by kinetic energy: red at rest, blue moving "
                "(largest kinetic energy in the sample window, log scale, as the seed paper's Fig. 3)."));
}

void ParticleView::setWalls(std::vector<std::array<double, 4>> walls) {
  m_walls = std::move(walls);
  update();
}
void ParticleView::setSnapshot(std::optional<assess::TiltSnapshot> snap, double motionSpeed) {
  m_snap = std::move(snap);
  m_motionSpeed = motionSpeed;
  if (m_snap) m_angle = m_snap->angle;
  update();
}
void ParticleView::setAngle(double angle) {
  m_angle = angle;
  update();
}
void ParticleView::setCaption(const QString& caption) {
  m_caption = caption;
  update();
}

void ParticleView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), Qt::white);
  const double c = std::cos(m_angle), s = std::sin(m_angle);
  auto world = [&](double x, double y) { return QPointF(c * x - s * y, s * x + c * y); };
  QRectF box;
  auto grow = [&](QPointF q) { box = box.isNull() ? QRectF(q, QSizeF(1e-9, 1e-9)) : box.united(QRectF(q, QSizeF(1e-9, 1e-9))); };
  for (const auto& w : m_walls) {
    grow(world(w[0], w[1]));
    grow(world(w[2], w[3]));
  }
  if (m_snap)
    for (std::size_t k = 0; k < m_snap->x.size(); ++k) grow(world(m_snap->x[k], m_snap->y[k]));
  const int captionH = 22;
  if (box.isNull() || box.width() <= 0) {
    p.setPen(Qt::darkGray);
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, m_caption.isEmpty() ? tr("No tilting box yet") : m_caption);
    return;
  }
  const double span = std::max(box.width(), box.height());
  box.adjust(-0.04 * span, -0.04 * span, 0.04 * span, 0.04 * span);
  const QRectF area(8, 8 + captionH, width() - 16, height() - 16 - 2 * captionH);
  const double scale = std::min(area.width() / box.width(), area.height() / box.height());
  const double ox = area.left() + 0.5 * (area.width() - scale * box.width());
  const double oy = area.top() + 0.5 * (area.height() - scale * box.height());
  auto X = [&](QPointF q) { return QPointF(ox + (q.x() - box.left()) * scale, oy + (box.bottom() - q.y()) * scale); };
  if (m_snap) {
    const double thr = 0.5 * m_motionSpeed * m_motionSpeed;
    const double lo = std::log10(0.1 * thr), hi = std::log10(10.0 * thr);
    p.setPen(Qt::NoPen);
    for (std::size_t k = 0; k < m_snap->x.size(); ++k) {
      const double e = std::max(static_cast<double>(k < m_snap->ke.size() ? m_snap->ke[k] : 0.0f), 1e-300);
      p.setBrush(keColor((std::log10(e) - lo) / (hi - lo)));
      const double r = std::max(0.6, m_snap->r[k] * scale);
      p.drawEllipse(X(world(m_snap->x[k], m_snap->y[k])), r, r);
    }
  }
  p.setPen(QPen(Qt::black, 2));
  for (const auto& w : m_walls) p.drawLine(X(world(w[0], w[1])), X(world(w[2], w[3])));
  p.setPen(Qt::black);
  p.drawText(QRectF(8, 4, width() - 16, captionH), Qt::AlignLeft | Qt::AlignVCenter,
             tr("tilt %1 deg").arg(m_angle * 180.0 / M_PI, 0, 'f', 1) + (m_caption.isEmpty() ? QString() : "  -  " + m_caption));
  // the colour key
  const QRectF key(8, height() - captionH, 120, 10);
  for (int i = 0; i < 60; ++i)
    p.fillRect(QRectF(key.left() + 2 * i, key.top(), 2, key.height()), keColor(i / 59.0));
  p.drawText(QPointF(key.right() + 6, key.bottom()), tr("red: at rest   blue: moving"));
}

// ---- SvgView -----------------------------------------------------------------------------

SvgView::SvgView(QWidget* parent) : QWidget(parent) { setMinimumSize(240, 160); }

void SvgView::setSvg(const std::string& svg) {
  m_renderer.load(QByteArray::fromStdString(svg));
  m_message.clear();
  m_cache = QPixmap();
  update();
}
void SvgView::setMessage(const QString& text) {
  m_renderer.load(QByteArray());
  m_message = text;
  m_cache = QPixmap();
  update();
}

void SvgView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  if (!m_renderer.isValid()) {
    p.setPen(Qt::darkGray);
    p.drawText(rect().adjusted(10, 10, -10, -10), Qt::AlignCenter | Qt::TextWordWrap, m_message);
    return;
  }
  const qreal dpr = devicePixelRatioF();
  if (m_cache.isNull() || m_cache.size() != size() * dpr) {
    // drawn once per SVG and size; repaints (e.g. while a run goes on) only blit it
    m_cache = QPixmap(size() * dpr);
    m_cache.setDevicePixelRatio(dpr);
    m_cache.fill(Qt::white);
    QPainter c(&m_cache);
    QSizeF s = m_renderer.defaultSize();
    if (s.isEmpty()) s = QSizeF(4, 3);
    s.scale(size(), Qt::KeepAspectRatio);
    const QRectF target((width() - s.width()) / 2, (height() - s.height()) / 2, s.width(), s.height());
    c.setRenderHint(QPainter::Antialiasing);
    m_renderer.render(&c, target);
  }
  p.drawPixmap(0, 0, m_cache);
}

// ---- HullView ----------------------------------------------------------------------------

HullView::HullView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(200, 150);
  setToolTip(tr("Hull section heeled about O (calm waterline on the centreline), the waterline and the hold with its cargo"));
}

void HullView::setVessel(std::optional<assess::Vessel> v, std::size_t hold, double fillHeight) {
  m_vessel = std::move(v);
  m_hold = hold;
  m_fill = fillHeight;
  update();
}
void HullView::setHeel(double phi, std::optional<core::Vec2> com) {
  m_phi = phi;
  m_com = com;
  update();
}
void HullView::setParticles(std::shared_ptr<const assess::RollFrame> frame) {
  m_frame = std::move(frame);
  update();
}
void HullView::setMessage(const QString& text) {
  m_message = text;
  update();
}

void HullView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), Qt::white);
  if (!m_vessel || m_vessel->hull.polygon.empty()) {
    p.setPen(Qt::darkGray);
    p.drawText(rect().adjusted(10, 10, -10, -10), Qt::AlignCenter | Qt::TextWordWrap,
               m_message.isEmpty() ? tr("No vessel") : m_message);
    return;
  }
  const auto& v = *m_vessel;
  const double T = v.draft, c = std::cos(m_phi), s = std::sin(m_phi);
  // hull axes -> earth axes about O = (0, T)
  auto earth = [&](core::Vec2 q) { const double x = q.x(), y = q.y() - T; return QPointF(c * x - s * y, s * x + c * y); };
  const double half = 0.75 * std::max(v.hull.beam, v.hull.depth);
  const QRectF world(-half, -half, 2 * half, 2 * half);  // earth axes, y up
  const double scale = std::min(width(), height() - 20) / world.width();
  auto X = [&](QPointF q) { return QPointF(width() / 2.0 + q.x() * scale, (height() - 20) / 2.0 - q.y() * scale + 20); };
  // water
  p.fillRect(QRectF(X(QPointF(-half * 2, 0)), X(QPointF(half * 2, -half * 2))).normalized(), QColor(200, 225, 245));
  p.setPen(QPen(QColor(30, 90, 160), 1.5));
  p.drawLine(X(QPointF(-half * 2, 0)), X(QPointF(half * 2, 0)));
  auto poly = [&](const std::vector<core::Vec2>& pts) {
    QPolygonF q;
    for (const auto& pt : pts) q << X(earth(pt));
    return q;
  };
  p.setPen(QPen(Qt::black, 2));
  p.setBrush(QColor(235, 235, 235));
  p.drawPolygon(poly(v.hull.polygon));
  if (m_hold < v.holds.size()) {
    const auto& h = v.holds[m_hold].polygon;
    QPainterPath holdPath;
    holdPath.addPolygon(poly(h));
    holdPath.closeSubpath();
    if (m_frame && !m_frame->x.empty()) {
      // the granular cargo as it moves (hull axes), coloured by kinetic energy
      const double thr = 0.5 * m_frame->motionSpeed * m_frame->motionSpeed;
      const double lo = std::log10(std::max(0.1 * thr, 1e-12)), hi = std::log10(std::max(10.0 * thr, 1e-11));
      p.setPen(Qt::NoPen);
      for (std::size_t k = 0; k < m_frame->x.size(); ++k) {
        const double e = std::max(static_cast<double>(k < m_frame->ke.size() ? m_frame->ke[k] : 0.0f), 1e-300);
        p.setBrush(keColor((std::log10(e) - lo) / (hi - lo)));
        const double r = std::max(0.6, m_frame->r[k] * scale);
        p.drawEllipse(X(earth({m_frame->x[k], m_frame->y[k]})), r, r);
      }
    } else if (m_fill > 0.0) {
      // the cargo: the hold below the fill height (hull axes), a level block as loaded
      double ymin = 1e300;
      for (const auto& pt : h) ymin = std::min(ymin, pt.y());
      const double top = ymin + m_fill;
      QPolygonF band;
      band << X(earth({-1e3, ymin - 1})) << X(earth({1e3, ymin - 1})) << X(earth({1e3, top})) << X(earth({-1e3, top}));
      QPainterPath bandPath;
      bandPath.addPolygon(band);
      p.setPen(Qt::NoPen);
      p.setBrush(QColor(190, 140, 80));
      p.drawPath(holdPath.intersected(bandPath));
    }
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor(90, 60, 20), 1.5));
    p.drawPath(holdPath);
  }
  if (m_com) {
    const QPointF q = X(earth({m_com->x(), m_com->y() + T}));
    p.setPen(QPen(Qt::red, 2));
    p.drawLine(q + QPointF(-5, 0), q + QPointF(5, 0));
    p.drawLine(q + QPointF(0, -5), q + QPointF(0, 5));
  }
  p.setPen(Qt::black);
  p.drawText(QRectF(6, 2, width() - 12, 18), Qt::AlignLeft | Qt::AlignVCenter,
             tr("%1, heel %2 deg").arg(QString::fromStdString(v.name)).arg(m_phi * 180.0 / M_PI, 0, 'f', 1));
}

}  // namespace bulkshift::gui
