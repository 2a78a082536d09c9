// A time plot's part in scrubbing: the line at the step shown, and seeking by mouse.
#include "widgets/plots/time_plot.hpp"

namespace wmr::widgets {

void TimePlot::setStepLine(std::optional<double> t) {
  if (!stepLine_) {
    stepLine_ = new QCPItemStraightLine(this);
    stepLine_->setPen(QPen(QColor(25, 118, 210), 1.5));
    stepLine_->setSelectable(false);
    stepLine_->setVisible(false);
  }
  // Called every frame of a run (to keep it hidden): nothing to redraw then.
  if (stepLine() == t) return;
  stepLine_->setVisible(t.has_value());
  if (t) {
    stepLine_->point1->setCoords(*t, 0);
    stepLine_->point2->setCoords(*t, 1);
  }
  replot(rpQueuedReplot);
}

std::optional<double> TimePlot::stepLine() const {
  if (!stepLine_ || !stepLine_->visible()) return std::nullopt;
  return stepLine_->point1->coords().x();
}

// A plain press in the plot seeks and a drag keeps seeking; with Ctrl the plot pans as before.
void TimePlot::mousePressEvent(QMouseEvent* e) {
  if (seeking_ && e->button() == Qt::LeftButton && !(e->modifiers() & Qt::ControlModifier) &&
      axisRect()->rect().contains(e->position().toPoint())) {
    seekDrag_ = true;
    setInteraction(QCP::iRangeDrag, false);
    emit seekRequested(xAxis->pixelToCoord(e->position().x()));
  }
  QCustomPlot::mousePressEvent(e);
}

void TimePlot::mouseMoveEvent(QMouseEvent* e) {
  if (seekDrag_) emit seekRequested(xAxis->pixelToCoord(e->position().x()));
  QCustomPlot::mouseMoveEvent(e);
}

void TimePlot::mouseReleaseEvent(QMouseEvent* e) {
  if (seekDrag_) {
    seekDrag_ = false;
    setInteraction(QCP::iRangeDrag, true);
  }
  QCustomPlot::mouseReleaseEvent(e);
}

}  // namespace wmr::widgets
