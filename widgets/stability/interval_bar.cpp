#include "widgets/stability/interval_bar.hpp"

#include "widgets/common/number_format.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace wmr::widgets {

QString gainText(double v) { return significantText(v, kGainDigits); }

IntervalBar::IntervalBar(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setCursor(Qt::PointingHandCursor);
}

void IntervalBar::setInterval(bool empty, double lo, double hi) {
  known_ = true;
  empty_ = empty;
  lo_ = lo;
  hi_ = hi;
  setCursor(Qt::PointingHandCursor);
  update();
}

void IntervalBar::setUnknown() {
  known_ = false;
  unsetCursor();
  update();
}

void IntervalBar::setValue(double v) {
  value_ = v;
  update();
}

// The axis spans the interval and the value with some room on both sides.
void IntervalBar::axisRange(double& a, double& b) const {
  double lo = empty_ ? value_ : std::min(lo_, value_);
  double hi = empty_ ? value_ : std::max(hi_, value_);
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0.0, hi = 1.0;
  const double pad = std::max(0.15 * (hi - lo), 0.25);
  a = std::max(0.0, lo - pad);
  b = hi + pad;
}

void IntervalBar::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  double a, b;
  axisRange(a, b);
  const int margin = 8;
  const double w = width() - 2 * margin;
  const auto px = [&](double v) { return margin + (v - a) / (b - a) * w; };
  const int cy = height() / 2;
  p.setPen(QPen(palette().color(QPalette::Mid), 2));
  p.drawLine(QPointF(margin, cy), QPointF(width() - margin, cy));
  if (!known_) {
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(rect().adjusted(0, 0, 0, -height() / 2), Qt::AlignCenter, tr("needs valid Q, R and gains"));
    return;
  }
  if (empty_) {
    p.setPen(palette().color(QPalette::WindowText));
    p.drawText(rect().adjusted(0, 0, 0, -height() / 2), Qt::AlignCenter, tr("no admissible value"));
  } else {
    QRectF band(px(lo_), cy - 6, std::max(2.0, px(hi_) - px(lo_)), 12);
    p.fillRect(band, QColor(76, 175, 80, 170));
    p.setPen(palette().color(QPalette::WindowText));
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.8);
    p.setFont(f);
    const QString loText = gainText(lo_);
    const QString hiText = gainText(hi_);
    const int loW = p.fontMetrics().horizontalAdvance(loText);
    const int hiW = p.fontMetrics().horizontalAdvance(hiText);
    // A one-point interval (the paper's alpha = 4 for its parking set) gets one label.
    if (loText == hiText || band.width() < loW + hiW + 6) {
      const QString text = loText == hiText ? loText : loText + QStringLiteral("…") + hiText;
      const int tw = p.fontMetrics().horizontalAdvance(text);
      const double x = std::clamp(band.center().x() - tw / 2.0, 0.0, double(width() - tw));
      p.drawText(QPointF(x, height() - 1), text);
    } else {
      p.drawText(QPointF(band.left(), height() - 1), loText);
      p.drawText(QPointF(band.right() - hiW, height() - 1), hiText);
    }
  }
  if (!std::isfinite(value_)) return;  // the gain's own field does not parse: no marker
  const QColor marker = valueInside() ? QColor(27, 94, 32) : QColor(198, 40, 40);
  p.setPen(QPen(marker, 3));
  const double x = px(value_);
  p.drawLine(QPointF(x, cy - 11), QPointF(x, cy + 11));
}

void IntervalBar::mousePressEvent(QMouseEvent* e) {
  if (!known_) return;
  double a, b;
  axisRange(a, b);
  const int margin = 8;
  const double span = std::max(1.0, double(width() - 2 * margin));
  const double t = (e->position().x() - margin) / span;
  const double v = a + std::clamp(t, 0.0, 1.0) * (b - a);
  // A click means the value under the pixel: beta = 2.26, not 2.2598997359646504.
  emit valuePicked(roundToResolution(v, (b - a) / span, a, b));
}

}  // namespace wmr::widgets
