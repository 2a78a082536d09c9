#include "widgets/map/map_view.hpp"

#include <algorithm>
#include <cmath>

#include "widgets/common/view_style.hpp"
#include "widgets/map/robot_shape.hpp"

namespace wmr::widgets {

namespace {
QCPCurve* curve(QCustomPlot* p, const QPen& pen, const QString& name = {}) {
  auto* c = new QCPCurve(p->xAxis, p->yAxis);
  c->setPen(pen);
  c->setName(name);
  if (name.isEmpty()) c->removeFromLegend();
  c->setSelectable(QCP::stNone);
  return c;
}
}  // namespace

MapView::MapView(QWidget* parent) : QCustomPlot(parent) {
  setObjectName("mapView");
  setMinimumSize(kOwnMinimum);
  followTheme(this);
  xAxis->setLabel("x (m)");
  yAxis->setLabel("y (m)");
  setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  setNoAntialiasingOnDrag(true);
  // The legend sits in a row of its own under the axes: inside them it covered the goal
  // (parallel parking's (0, 2) is at the top left of the fitted view).
  legend->setVisible(true);
  legend->setBrush(Qt::NoBrush);
  legend->setBorderPen(Qt::NoPen);
  legend->setFillOrder(QCPLegend::foColumnsFirst);
  axisRect()->insetLayout()->take(legend);
  plotLayout()->addElement(1, 0, legend);
  plotLayout()->setRowStretchFactor(1, 0.001);
  plotLayout()->setRowSpacing(0);
  setToolTip(tr("Workspace of the unicycle (1): reference path (2), goal x_r, path travelled, "
                "and the predicted horizon of the latest solve (N + 1 states of (7); the "
                "square marks x(t+T), where (8)-(9) or (18) apply).\nWheel: zoom, drag: pan, "
                "double click: fit. Drag the goal to move it, Shift+drag to turn it."));
  reference_ = curve(this, QPen(QColor(110, 110, 110), 1.5, Qt::DashLine), tr("reference"));
  refPoint_ = curve(this, Qt::NoPen);
  refPoint_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCrossCircle, QColor(90, 90, 90), 11));
  goalArrow_ = curve(this, QPen(QColor(46, 125, 50), 2.5));
  goalDot_ = curve(this, Qt::NoPen, tr("goal x_r"));
  goalDot_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(46, 125, 50), 2),
                                            QColor(165, 214, 167), 12));
  xAxis->setRange(-0.5, 2.5);
  yAxis->setRange(-0.5, 2.5);
  // The axis rect's size is only known after layout; the ranges are read after it.
  connect(this, &QCustomPlot::afterLayout, this, &MapView::applyAspect);
}

void MapView::setReferencePath(const QVector<double>& x, const QVector<double>& y) {
  reference_->setData(x, y);
  reference_->setVisible(!x.isEmpty());
  if (x.isEmpty()) reference_->removeFromLegend(); else reference_->addToLegend();
  replot(rpQueuedReplot);
}

void MapView::setGoal(const std::optional<Pose>& goal) {
  goal_ = goal;
  drawGoal();
  replot(rpQueuedReplot);
}

void MapView::setStart(const Pose& start) {
  start_ = start;
  for (Lane& l : lanes_)
    if (l.drawn == 0) drawRobot(l, start.x, start.y, start.theta);
  replot(rpQueuedReplot);
}

void MapView::drawGoal() {
  goalDot_->setVisible(goal_.has_value());
  goalArrow_->setVisible(goal_.has_value());
  if (goal_) goalDot_->addToLegend(); else goalDot_->removeFromLegend();
  if (!goal_) return;
  const Outline a = poseArrow(goal_->x, goal_->y, goal_->theta, 0.4);
  goalArrow_->setData(a.x, a.y);
  goalDot_->setData(QVector<double>{goal_->x}, QVector<double>{goal_->y});
}

void MapView::drawRobot(Lane& l, double x, double y, double theta) {
  const Outline o = robotOutline(x, y, theta);
  l.robot->setData(o.x, o.y);
}

void MapView::configure(const TraceSet& set) {
  for (Lane& l : lanes_)
    for (QCPCurve* c : {l.path, l.robot, l.horizon, l.terminal}) removePlottable(c);
  lanes_.clear();
  for (const RunTrace& tr : set.traces) {
    Lane l;
    // An overlaid run (a saved one, for comparison) is dashed.
    l.path = curve(this, QPen(tr.color, 2.0, tr.overlay ? Qt::DashLine : Qt::SolidLine), tr.label);
    // In compare mode the robots start on one pose: the first is filled, the others are bold
    // dashed outlines, so that two overlapping robots read as two and not as one blend.
    const bool first = lanes_.empty();
    QColor fill = tr.color;
    fill.setAlpha(first ? 110 : 0);
    l.robot = curve(this, first ? QPen(tr.color.darker(130), 1.5) : QPen(tr.color, 2.5, Qt::DashLine));
    l.robot->setBrush(first ? QBrush(fill) : QBrush(Qt::NoBrush));
    l.horizon = curve(this, QPen(tr.color, 1.0, Qt::DotLine));
    l.horizon->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, tr.color, 5));
    l.terminal = curve(this, Qt::NoPen);
    l.terminal->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, QPen(tr.color.darker(150), 2),
                                                Qt::white, 11));
    drawRobot(l, start_.x, start_.y, start_.theta);
    lanes_.push_back(l);
  }
  refPoint_->data()->clear();
  generation_ = set.generation;
  userMoved_ = false;
  fitAll();
}

void MapView::refresh(const TraceSet& set) {
  if (set.generation != generation_ || set.traces.size() != lanes_.size()) configure(set);
  for (std::size_t i = 0; i < lanes_.size(); ++i) {
    const RunTrace& tr = set.traces[i];
    Lane& l = lanes_[i];
    const int n = tr.size();
    if (n == l.drawn || !tr.last) continue;
    l.path->addData(tr.x.mid(l.drawn), tr.y.mid(l.drawn));
    l.drawn = n;
    const StepRecord& r = *tr.last;
    drawRobot(l, r.x(0), r.x(1), r.x(2));
    QVector<double> hx, hy;
    for (const State& s : r.solve.predictedStates) hx.push_back(s(0)), hy.push_back(s(1));
    l.horizon->setData(hx, hy);
    if (!hx.isEmpty()) l.terminal->setData(QVector<double>{hx.back()}, QVector<double>{hy.back()});
    else l.terminal->data()->clear();
    if (i == 0 && reference_->visible())
      refPoint_->setData(QVector<double>{r.ref.x}, QVector<double>{r.ref.y});
    keepInView(r.x(0), r.x(1));
  }
  replot(rpQueuedReplot);
}

// Follows the robot until the user zooms or pans: then the view is theirs.
void MapView::keepInView(double x, double y) {
  if (userMoved_) return;
  const double m = 0.3;
  if (!xAxis->range().contains(x - m) || !xAxis->range().contains(x + m) ||
      !yAxis->range().contains(y - m) || !yAxis->range().contains(y + m))
    fitAll();
}

void MapView::fitAll() {
  // A refit under a dragged goal would move the map beneath the cursor, and the goal with it.
  if (dragging_) return;
  double x0 = start_.x, x1 = start_.x, y0 = start_.y, y1 = start_.y;
  const auto take = [&](double x, double y) {
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  };
  if (goal_) take(goal_->x, goal_->y);
  for (QCPCurve* c : {reference_})
    for (auto it = c->data()->constBegin(); it != c->data()->constEnd(); ++it) take(it->key, it->value);
  for (const Lane& l : lanes_)
    for (QCPCurve* c : {l.path, l.horizon})
      for (auto it = c->data()->constBegin(); it != c->data()->constEnd(); ++it) take(it->key, it->value);
  const double pad = 0.5;  // room for the robot outline and the goal arrow
  xAxis->setRange(x0 - pad, x1 + pad);
  yAxis->setRange(y0 - pad, y1 + pad);
  applyAspect();
  replot(rpQueuedReplot);
}

// One metre is as long on x as on y, whichever axis has to grow for it.
void MapView::applyAspect() {
  const QRect r = axisRect()->rect();
  if (r.width() <= 0 || r.height() <= 0) return;
  const double sx = xAxis->range().size() / r.width();
  const double sy = yAxis->range().size() / r.height();
  if (sx > sy) yAxis->setScaleRatio(xAxis, 1.0);
  else xAxis->setScaleRatio(yAxis, 1.0);
}

int MapView::travelledPoints(int i) const { return lanes_.at(i).path->dataCount(); }
int MapView::horizonPoints(int i) const { return lanes_.at(i).horizon->dataCount(); }
bool MapView::terminalMarked(int i) const { return lanes_.at(i).terminal->dataCount() == 1; }

void MapView::mousePressEvent(QMouseEvent* e) {
  if (goalEditable_ && goal_ && e->button() == Qt::LeftButton) {
    const QPointF g(xAxis->coordToPixel(goal_->x), yAxis->coordToPixel(goal_->y));
    if (QLineF(g, e->position()).length() < 14.0) {
      dragging_ = true;
      setInteraction(QCP::iRangeDrag, false);
    }
  }
  if (!dragging_ && e->button() == Qt::LeftButton) userMoved_ = true;
  QCustomPlot::mousePressEvent(e);
}

void MapView::mouseMoveEvent(QMouseEvent* e) {
  if (dragging_ && goal_) {
    const double x = xAxis->pixelToCoord(e->position().x());
    const double y = yAxis->pixelToCoord(e->position().y());
    if (e->modifiers() & Qt::ShiftModifier) {
      if (std::hypot(x - goal_->x, y - goal_->y) > 1e-3) goal_->theta = std::atan2(y - goal_->y, x - goal_->x);
    } else {
      goal_->x = x;
      goal_->y = y;
    }
    drawGoal();
    replot(rpQueuedReplot);
    emit goalDragged(*goal_);
    return;
  }
  QCustomPlot::mouseMoveEvent(e);
}

void MapView::mouseReleaseEvent(QMouseEvent* e) {
  if (dragging_) {
    dragging_ = false;
    setInteraction(QCP::iRangeDrag, true);
  }
  QCustomPlot::mouseReleaseEvent(e);
}

void MapView::mouseDoubleClickEvent(QMouseEvent* e) {
  userMoved_ = false;
  fitAll();
  QCustomPlot::mouseDoubleClickEvent(e);
}

void MapView::wheelEvent(QWheelEvent* e) {
  userMoved_ = true;
  QCustomPlot::wheelEvent(e);
}


}  // namespace wmr::widgets
