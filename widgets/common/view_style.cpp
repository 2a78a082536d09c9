#include "widgets/common/view_style.hpp"

#include <QApplication>
#include <QBrush>
#include <QEvent>
#include <QPen>
#include <QWidget>
#include <algorithm>
#include <qcustomplot.h>

namespace wmr::widgets {

Theme& Theme::instance() {
  static Theme theme;
  return theme;
}

void Theme::setPresentation(bool on) {
  if (on == presentation_) return;
  presentation_ = on;
  style_ = on ? ViewStyle::presentation() : ViewStyle::normal();
  emit changed();
}

QColor Theme::color(const QColor& c) const {
  if (!style_.highContrast) return c;
  int h, s, v, a;
  c.getHsv(&h, &s, &v, &a);
  // Greys go darker; hues keep their hue, more saturated and no lighter than a mid tone.
  if (s < 40) return QColor::fromHsv(h, s, std::min(v, 96), std::max(a, 200));
  return QColor::fromHsv(h, std::min(255, s * 5 / 4 + 40), std::min(v, 205), std::max(a, 200));
}

QLocale numberLocale() {
  QLocale c = QLocale::c();
  c.setNumberOptions(QLocale::OmitGroupSeparator | QLocale::RejectGroupSeparator);
  return c;
}

namespace {

// What the views set is kept as the base of every styled pen, brush and marker; the style
// is applied to the base, so that switching back and forth never compounds, and a pen the
// view sets anew (a step of the scrubber) becomes the new base.
template <class T>
T restyled(QObject* o, const char* what, const T& current, T (*style)(const T&)) {
  const QByteArray baseKey = QByteArray("wmrBase") + what, doneKey = QByteArray("wmrDone") + what;
  T base = current;
  const QVariant done = o->property(doneKey);
  if (done.isValid() && done.value<T>() == current) base = o->property(baseKey).value<T>();
  const T out = style(base);
  o->setProperty(baseKey, QVariant::fromValue(base));
  o->setProperty(doneKey, QVariant::fromValue(out));
  return out;
}

QPen linePen(const QPen& base) {
  const Theme& t = Theme::instance();
  if (!t.presentation() || base.style() == Qt::NoPen) return base;
  QPen p = base;
  const double w = (base.widthF() > 0 ? base.widthF() : 1.0) * t.style().lineScale;
  p.setWidthF(std::max(w, t.style().minLineWidth));
  p.setColor(t.color(base.color()));
  return p;
}

// Axes and grids: darker, not thicker, so that the data stay in front.
QPen gridPen(const QPen& base) {
  const Theme& t = Theme::instance();
  if (!t.style().highContrast || base.style() == Qt::NoPen) return base;
  QPen p = base;
  p.setColor(QColor(110, 110, 110));
  return p;
}

QPen axisPen(const QPen& base) {
  const Theme& t = Theme::instance();
  if (!t.style().highContrast || base.style() == Qt::NoPen) return base;
  QPen p = base;
  p.setColor(Qt::black);
  p.setWidthF(std::max(base.widthF(), 1.5));
  return p;
}

QBrush fillBrush(const QBrush& base) {
  const Theme& t = Theme::instance();
  if (!t.style().highContrast || base.style() == Qt::NoBrush) return base;
  QBrush b = base;
  QColor c = t.color(base.color());
  c.setAlpha(std::min(255, base.color().alpha() * 8 / 5));
  b.setColor(c);
  return b;
}

double markerSize(const double& base) {
  const Theme& t = Theme::instance();
  return t.presentation() ? base * t.style().markerScale : base;
}

void restyleScatter(QObject* o, QCPScatterStyle st, void (*set)(QObject*, const QCPScatterStyle&)) {
  if (st.isNone()) return;
  st.setSize(restyled<double>(o, "Marker", st.size(), markerSize));
  if (st.isPenDefined()) st.setPen(restyled<QPen>(o, "MarkerPen", st.pen(), linePen));
  set(o, st);
}

void restyle(QCustomPlot* plot) {
  const bool on = Theme::instance().presentation();
  // Nothing to do, nothing to undo: the normal style costs a frame no work.
  if (!on && !plot->property("wmrStyled").toBool()) return;
  plot->setProperty("wmrStyled", on);
  for (int i = 0; i < plot->plottableCount(); ++i) {
    QCPAbstractPlottable* p = plot->plottable(i);
    p->setPen(restyled<QPen>(p, "Pen", p->pen(), linePen));
    p->setBrush(restyled<QBrush>(p, "Brush", p->brush(), fillBrush));
    if (auto* g = qobject_cast<QCPGraph*>(p))
      restyleScatter(g, g->scatterStyle(),
                     [](QObject* o, const QCPScatterStyle& s) { static_cast<QCPGraph*>(o)->setScatterStyle(s); });
    else if (auto* c = qobject_cast<QCPCurve*>(p))
      restyleScatter(c, c->scatterStyle(),
                     [](QObject* o, const QCPScatterStyle& s) { static_cast<QCPCurve*>(o)->setScatterStyle(s); });
  }
  for (int i = 0; i < plot->itemCount(); ++i) {
    QCPAbstractItem* it = plot->item(i);
    if (auto* l = qobject_cast<QCPItemStraightLine*>(it)) l->setPen(restyled<QPen>(l, "Pen", l->pen(), linePen));
    else if (auto* l = qobject_cast<QCPItemLine*>(it)) l->setPen(restyled<QPen>(l, "Pen", l->pen(), linePen));
    else if (auto* c = qobject_cast<QCPItemCurve*>(it)) c->setPen(restyled<QPen>(c, "Pen", c->pen(), linePen));
  }
  for (QCPAxisRect* r : plot->axisRects())
    for (QCPAxis* a : r->axes()) {
      a->setBasePen(restyled<QPen>(a, "Base", a->basePen(), axisPen));
      a->setTickPen(restyled<QPen>(a, "Tick", a->tickPen(), axisPen));
      a->grid()->setPen(restyled<QPen>(a->grid(), "Grid", a->grid()->pen(), gridPen));
    }
}

// Type that follows the widget's font: every font of the plot keeps its ratio to it.
class FontFollower : public QObject {
 public:
  explicit FontFollower(QCustomPlot* plot) : QObject(plot), size_(plot->font().pointSizeF()) {}

  bool eventFilter(QObject* o, QEvent* e) override {
    if (e->type() != QEvent::FontChange) return false;
    auto* plot = static_cast<QCustomPlot*>(o);
    const double now = plot->font().pointSizeF();
    if (size_ > 0 && now > 0 && now != size_) rescale(plot, now / size_);
    size_ = now;
    return false;
  }

 private:
  static QFont scaled(QFont f, double r) {
    if (f.pointSizeF() > 0) f.setPointSizeF(f.pointSizeF() * r);
    else if (f.pixelSize() > 0) f.setPixelSize(std::max(1, int(f.pixelSize() * r + 0.5)));
    return f;
  }
  static void rescaleAxis(QCPAxis* a, double r) {
    a->setLabelFont(scaled(a->labelFont(), r));
    a->setTickLabelFont(scaled(a->tickLabelFont(), r));
  }
  static void rescale(QCustomPlot* plot, double r) {
    for (QCPAxisRect* rect : plot->axisRects())
      for (QCPAxis* a : rect->axes()) rescaleAxis(a, r);
    for (QCPLayoutElement* e : plot->plotLayout()->elements(true)) {
      if (auto* t = qobject_cast<QCPTextElement*>(e)) t->setFont(scaled(t->font(), r));
      else if (auto* s = qobject_cast<QCPColorScale*>(e)) rescaleAxis(s->axis(), r);
    }
    plot->legend->setFont(scaled(plot->legend->font(), r));  // and every item's
    for (int i = 0; i < plot->itemCount(); ++i)
      if (auto* t = qobject_cast<QCPItemText*>(plot->item(i))) t->setFont(scaled(t->font(), r));
    plot->replot(QCustomPlot::rpQueuedReplot);
  }
  double size_;
};

}  // namespace

void followTheme(QCustomPlot* plot) {
  plot->setLocale(numberLocale());
  QObject::connect(plot, &QCustomPlot::beforeReplot, plot, [plot] { restyle(plot); });
  QObject::connect(&Theme::instance(), &Theme::changed, plot,
                   [plot] { plot->replot(QCustomPlot::rpQueuedReplot); });
  plot->installEventFilter(new FontFollower(plot));
}

void applyThemeFont(QWidget* window) {
  QFont f = QApplication::font();
  const double scale = Theme::instance().style().fontScale;
  if (scale != 1.0 && f.pointSizeF() > 0) f.setPointSizeF(f.pointSizeF() * scale);
  window->setFont(f);
}

}  // namespace wmr::widgets
