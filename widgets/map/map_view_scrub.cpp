// The map at one step of a recorded run: what the controller measured and planned then.
#include "widgets/map/map_view.hpp"

namespace wmr::widgets {

void MapView::showStep(const TraceSet& set, int k) {
  if (set.generation != generation_ || set.traces.size() != lanes_.size()) configure(set);
  for (std::size_t i = 0; i < lanes_.size(); ++i) {
    const RunTrace& tr = set.traces[i];
    Lane& l = lanes_[i];
    if (l.drawn < tr.size()) {  // the paths whole, also when no frame drew them yet
      l.path->addData(tr.x.mid(l.drawn), tr.y.mid(l.drawn));
      l.drawn = tr.size();
    }
    if (tr.size() == 0) continue;
    const int s = std::clamp(k, 0, tr.size() - 1);
    drawRobot(l, tr.x[s], tr.y[s], tr.theta[s]);
    const QVector<double>& hx = tr.planX[s];
    const QVector<double>& hy = tr.planY[s];
    l.horizon->setData(hx, hy);
    if (!hx.isEmpty()) l.terminal->setData(QVector<double>{hx.back()}, QVector<double>{hy.back()});
    else l.terminal->data()->clear();
    if (i == 0 && reference_->visible())
      refPoint_->setData(QVector<double>{tr.refX[s]}, QVector<double>{tr.refY[s]});
  }
  replot(rpQueuedReplot);
}

QVector<QPointF> MapView::horizon(int trace) const {
  QVector<QPointF> out;
  const QCPCurve* c = lanes_.at(trace).horizon;
  for (auto it = c->data()->constBegin(); it != c->data()->constEnd(); ++it) out.push_back({it->key, it->value});
  return out;
}

}  // namespace wmr::widgets
