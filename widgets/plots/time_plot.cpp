#include "widgets/plots/time_plot.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "widgets/common/number_format.hpp"
#include "widgets/common/view_style.hpp"

namespace wmr::widgets {

TimePlot::TimePlot(const QString& title, const QString& yLabel, const QString& y2Label,
                   QWidget* parent)
    : QCustomPlot(parent) {
  setMinimumSize(150, 110);  // six fit below the map at 1280 x 800
  followTheme(this);
  plotLayout()->insertRow(0);
  QFont tf = font();
  tf.setBold(true);
  title_ = new QCPTextElement(this, title, tf);
  // At small type the underscore of "x_e" falls below the text's box, which clipped it
  // ("x e, y e"); its margin has the room.
  title_->setTextFlags(Qt::AlignCenter | Qt::TextDontClip);
  titles_ = {title};
  plotLayout()->addElement(0, 0, title_);
  xAxis->setLabel("t (s)");
  yAxis->setLabel(yLabel);
  if (!y2Label.isEmpty()) {
    yAxis2->setVisible(true);
    yAxis2->setLabel(y2Label);
  }
  legend->setVisible(true);
  QFont lf = font();
  lf.setPointSizeF(lf.pointSizeF() * 0.8);
  legend->setFont(lf);
  legend->setBrush(QColor(255, 255, 255, 200));
  legend->setRowSpacing(-3);
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
  // Zoom and pan on the time axis only, so the values stay readable.
  axisRect()->setRangeDrag(Qt::Horizontal);
  axisRect()->setRangeZoom(Qt::Horizontal);
  setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  // While points stream in, no antialiasing: a frame costs a fraction.
  setNotAntialiasedElements(QCP::aePlottables);
  cursor_ = new QCPItemStraightLine(this);
  cursor_->setPen(QPen(QColor(0, 0, 0, 120), 1, Qt::DashLine));
  cursor_->setVisible(false);
  readout_ = new QCPItemText(this);
  readout_->setPositionAlignment(Qt::AlignTop | Qt::AlignLeft);
  readout_->position->setType(QCPItemPosition::ptAxisRectRatio);
  readout_->position->setCoords(0.01, 0.02);
  readout_->setTextAlignment(Qt::AlignLeft);
  readout_->setBrush(QColor(255, 255, 240, 230));
  readout_->setPen(QPen(QColor(120, 120, 120)));
  readout_->setPadding(QMargins(4, 2, 4, 2));
  readout_->setFont(lf);
  readout_->setVisible(false);
  connect(this, &QCustomPlot::mouseMove, this, &TimePlot::onMouseMove);
  xAxis->setRange(0, 10);
}

QString TimePlot::title() const { return titles_.front(); }
QString TimePlot::shownTitle() const { return title_->text(); }

void TimePlot::setShortTitles(const QStringList& titles) {
  titles_ = QStringList{titles_.front()} + titles;
  fitTitle(width());
}

void TimePlot::fitTitle(int width) {
  const QFontMetrics fm(title_->font());
  QString shown = titles_.back();
  for (const QString& t : titles_)
    if (fm.horizontalAdvance(t) <= width - 8) {
      shown = t;
      break;
    }
  title_->setText(shown);
}

void TimePlot::setLogarithmic(bool on) {
  yAxis->setScaleType(on ? QCPAxis::stLogarithmic : QCPAxis::stLinear);
  if (on) yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
  else yAxis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
}

// In a small cell the legend would hide the data; the panel shows a colour key instead.
// A narrow cell (six plots under the map on a 1280 x 800 screen) gets smaller type and
// fewer time ticks, so titles and tick labels do not run into each other.
void TimePlot::resizeEvent(QResizeEvent* e) {
  legend->setVisible(e->size().width() >= 460 && e->size().height() >= 280);
  const bool compact = e->size().width() < 300;
  QFont f = font();
  if (compact) f.setPointSizeF(f.pointSizeF() * 0.8);
  QFont tf = f;
  tf.setBold(true);
  title_->setFont(tf);
  fitTitle(e->size().width());
  for (QCPAxis* a : {xAxis, yAxis, yAxis2}) {
    a->setTickLabelFont(f);
    a->setLabelFont(f);
  }
  xAxis->ticker()->setTickCount(compact ? 3 : 5);
  QCustomPlot::resizeEvent(e);
}

QCPGraph* TimePlot::addSeries(const QString& name, const QPen& pen, bool rightAxis) {
  QCPGraph* g = addGraph(xAxis, rightAxis ? yAxis2 : yAxis);
  g->setName(name);
  g->setPen(pen);
  g->setSelectable(QCP::stNone);
  return g;
}

void TimePlot::addLevel(double y, const QPen& pen, const QString& label, bool rightAxis) {
  auto* line = new QCPItemStraightLine(this);
  line->point1->setAxes(xAxis, rightAxis ? yAxis2 : yAxis);
  line->point2->setAxes(xAxis, rightAxis ? yAxis2 : yAxis);
  line->point1->setCoords(0, y);
  line->point2->setCoords(1, y);
  line->setPen(pen);
  line->setSelectable(false);
  // A legend entry through an empty graph, so the level is named where the series are.
  QCPGraph* key = addGraph(xAxis, rightAxis ? yAxis2 : yAxis);
  key->setName(label);
  key->setPen(pen);
  levels_.push_back({y, rightAxis, line});
}

void TimePlot::clearAll() {
  clearGraphs();
  for (const Level& l : levels_) removeItem(l.line);
  levels_.clear();
  clearEventLines();
  cursor_->setVisible(false);
  readout_->setVisible(false);
  // A new run starts from the axes of a fresh plot, not from the last run's ranges.
  xAxis->setRange(0, 10);
  for (QCPAxis* a : {yAxis, yAxis2}) a->setRange(a->scaleType() == QCPAxis::stLogarithmic ? QCPRange(0.1, 10) : QCPRange(0, 5));
}

namespace {

// The value range to show for data spanning r: padded by 6 % a side, and computed from the
// data alone, never from the axis' previous range, so that a frame redrawn with the same data
// shows the same range. (Rescaling QCustomPlot's way kept the old span for a constant series
// and the padding then grew it by 12 % a frame, to 10^85 within a run.)
QCPRange paddedRange(QCPRange r, bool log) {
  if (log) {
    if (!(r.lower > 0.0)) r.lower = r.upper / 10.0;
    if (r.upper <= r.lower) r = QCPRange(r.lower / 10.0, r.lower * 10.0);
    return QCPRange(r.lower / 1.5, r.upper * 1.5);
  }
  // A constant series gets a span of its own size (10 % of its value, at least 1e-3).
  const double span = std::max(r.size(), std::max(0.1 * std::abs(r.center()), 1e-3));
  const double mid = r.center();
  const double half = std::max(0.5 * r.size(), 0.5 * span);
  return QCPRange(mid - half - 0.06 * span, mid + half + 0.06 * span);
}

bool finite(const QCPRange& r) { return std::isfinite(r.lower) && std::isfinite(r.upper); }

}  // namespace

// Each value axis shows the data in view and the levels (bounds, deadline) on it; without
// data, the levels and zero (a decade below on a log axis).
void TimePlot::rescaleValues(const QCPRange& keys) {
  for (int side = 0; side < 2; ++side) {
    QCPAxis* a = side ? yAxis2 : yAxis;
    const bool log = a->scaleType() == QCPAxis::stLogarithmic;
    std::optional<QCPRange> r;
    const auto include = [&](const QCPRange& x) {
      if (!finite(x)) return;
      if (!r) r = x;
      else r->expand(x);
    };
    for (int i = 0; i < graphCount(); ++i) {
      QCPGraph* g = graph(i);
      if (g->dataCount() == 0 || (g->valueAxis() == yAxis2) != bool(side)) continue;
      bool found = false;
      const QCPRange v = g->getValueRange(found, log ? QCP::sdPositive : QCP::sdBoth, keys);
      if (found) include(v);
    }
    const bool data = r.has_value();
    for (const Level& l : levels_) {
      if (l.right != bool(side)) continue;
      if (!data && !r) include(log ? QCPRange(l.y / 10.0, l.y) : QCPRange(std::min(0.0, l.y), std::max(0.0, l.y)));
      include(QCPRange(l.y, l.y));
    }
    if (r) a->setRange(paddedRange(*r, log));
  }
}

void TimePlot::follow(double now, double window) {
  xAxis->setRange(std::max(0.0, now - window), std::max(window, now));
  rescaleValues(xAxis->range());
}

void TimePlot::fitAll() {
  bool any = false;
  double tMax = 0.0;
  for (int i = 0; i < graphCount(); ++i)
    if (graph(i)->dataCount() > 0) {
      any = true;
      // The last key, also when its value is NaN (a failed step's cost: a gap, not the end
      // of the run), which getKeyRange() leaves out.
      tMax = std::max(tMax, (graph(i)->data()->constEnd() - 1)->key);
    }
  if (!any) return;
  xAxis->setRange(0.0, std::max(tMax, 1e-3));
  follow(tMax, std::max(tMax, 1e-3));
  replot(rpQueuedReplot);
}

void TimePlot::setHoverEnabled(bool on) {
  hover_ = on;
  if (!on) {
    cursor_->setVisible(false);
    readout_->setVisible(false);
  }
  // Smooth lines once nothing streams in any more.
  setAntialiasedElements(on ? QCP::aePlottables : QCP::aeNone);
  if (!on) setNotAntialiasedElements(QCP::aePlottables);
  replot(rpQueuedReplot);
}

QString TimePlot::readoutAt(double t) const {
  QStringList lines;
  lines << QStringLiteral("t = %1 s").arg(fixedText(t, 2));
  for (int i = 0; i < graphCount(); ++i) {
    const QCPGraph* g = graph(i);
    if (g->dataCount() == 0) continue;
    auto it = g->data()->findBegin(t, false);
    if (it == g->data()->constEnd()) --it;
    // findBegin returns the first sample at or after t; the one before may be nearer.
    if (it != g->data()->constBegin() && std::abs((it - 1)->key - t) < std::abs(it->key - t)) --it;
    // NaN is a value the step does not have (the cost of a failed solve), drawn as a gap.
    if (std::isnan(it->value)) lines << tr("%1: none (solve failed)").arg(g->name());
    else lines << QStringLiteral("%1 = %2").arg(g->name(), significantText(it->value, 4));
  }
  return lines.join('\n');
}

bool TimePlot::readoutShown() const { return readout_->visible(); }

// The readout belongs to the cursor: it goes when the mouse leaves the plot.
void TimePlot::leaveEvent(QEvent* e) {
  if (readout_->visible() || cursor_->visible()) {
    cursor_->setVisible(false);
    readout_->setVisible(false);
    replot(rpQueuedReplot);
  }
  QCustomPlot::leaveEvent(e);
}

// While the readout answers "what is here", the plot's description would cover it.
bool TimePlot::event(QEvent* e) {
  if (e->type() == QEvent::ToolTip && readout_->visible()) {
    e->ignore();
    return true;
  }
  return QCustomPlot::event(e);
}

void TimePlot::onMouseMove(QMouseEvent* e) {
  if (!hover_) return;
  if (!axisRect()->rect().contains(e->position().toPoint())) {
    if (cursor_->visible()) {
      cursor_->setVisible(false);
      readout_->setVisible(false);
      replot(rpQueuedReplot);
    }
    return;
  }
  const double t = xAxis->pixelToCoord(e->position().x());
  cursor_->point1->setCoords(t, 0);
  cursor_->point2->setCoords(t, 1);
  cursor_->setVisible(true);
  readout_->setText(readoutAt(t));
  readout_->setVisible(true);
  replot(rpQueuedReplot);
}

}  // namespace wmr::widgets
