// A time plot's event lines: where a paused run's edit gave the loop a new controller.
#include "widgets/plots/time_plot.hpp"

namespace wmr::widgets {

void TimePlot::addEventLine(double t) {
  for (const QCPItemStraightLine* l : events_)
    if (l->point1->coords().x() == t) return;  // the lanes of a compare run share their steps
  auto* line = new QCPItemStraightLine(this);
  line->setPen(QPen(QColor(106, 27, 154), 1.4, Qt::DashLine));
  line->setSelectable(false);
  line->point1->setCoords(t, 0);
  line->point2->setCoords(t, 1);
  events_.push_back(line);
  replot(rpQueuedReplot);
}

QVector<double> TimePlot::eventLines() const {
  QVector<double> t;
  for (const QCPItemStraightLine* l : events_) t << l->point1->coords().x();
  return t;
}

void TimePlot::clearEventLines() {
  for (QCPItemStraightLine* l : events_) removeItem(l);
  events_.clear();
}

}  // namespace wmr::widgets
