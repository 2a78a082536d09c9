// The region view at one step of a recorded run.
#include <QLabel>
#include <algorithm>
#include <cmath>
#include <qcustomplot.h>

#include "widgets/stability/region_view.hpp"

namespace wmr::widgets {

namespace {
constexpr int kTrail = 60;  // as in region_view.cpp
}

void RegionView::drawPoint(const RunTrace& rt, Lane& l, int term) {
  const double x = rt.termX[term], y = rt.termY[term];
  l.inside = rt.termInside[term];
  l.any = true;
  l.point->setData(QVector<double>{x}, QVector<double>{y});
  l.point->setScatterStyle(QCPScatterStyle(
      QCPScatterStyle::ssCircle,
      QPen(l.inside ? rt.color.darker(150) : QColor(211, 47, 47), l.inside ? 1.5 : 3.0), rt.color,
      l.inside ? 10 : 14));
}

QString RegionView::bannerLine(const RunTrace& rt, const Lane& l, int term, int solves) const {
  QString line = (l.inside ? tr("<span style='color:%1'>&#9679;</span> %2: x_eT = (%3, %4, %5) "
                                "<b>inside (18)</b>")
                           : tr("<span style='color:%1'>&#9679;</span> %2: x_eT = (%3, %4, %5) "
                                "<b style='color:#c62828'>OUTSIDE region (18)</b>"))
                     .arg(rt.color.name(), rt.label)
                     .arg(rt.termX[term], 0, 'f', 3)
                     .arg(rt.termY[term], 0, 'f', 3)
                     .arg(rt.termTheta[term], 0, 'f', 3);
  int exits = 0;
  for (int j = 0; j < solves; ++j) exits += rt.termInside[j] ? 0 : 1;
  if (exits > 0) line += tr(" — outside in %1 of %2 solves").arg(exits).arg(solves);
  return line;
}

void RegionView::showStep(const TraceSet& set, int k) {
  if (set.generation != generation_ || set.traces.size() != lanes_.size()) configure(set);
  QStringList lines;
  int primary = 0;  // the region design decides the shading when it runs
  for (std::size_t i = 0; i < set.traces.size(); ++i)
    if (set.traces[i].design == TerminalDesign::Region && !set.traces[i].overlay) primary = int(i);
  for (std::size_t i = 0; i < lanes_.size(); ++i) {
    const RunTrace& rt = set.traces[i];
    Lane& l = lanes_[i];
    if (rt.size() == 0) continue;
    // The latest solve at or before step k that predicted a terminal state.
    int term = -1;
    for (int s = std::clamp(k, 0, rt.size() - 1); s >= 0 && term < 0; --s) term = rt.termAt[s];
    if (term < 0) {
      l.trail->data()->clear();
      l.point->data()->clear();
      continue;
    }
    const int from = std::max(0, term + 1 - kTrail);
    l.trail->setData(rt.termX.mid(from, term + 1 - from), rt.termY.mid(from, term + 1 - from));
    drawPoint(rt, l, term);
    extent_ = std::max(extent_, 1.25 * std::max(std::abs(rt.termX[term]), std::abs(rt.termY[term])));
    lines << bannerLine(rt, l, term, term + 1);
    if (int(i) == primary) shadeSign(rt.termTheta[term]);
  }
  if (!lines.isEmpty()) banner_->setText(lines.join("<br>"));
  plot_->xAxis->setRange(-extent_, extent_);
  plot_->yAxis->setRange(-extent_, extent_);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

std::optional<QPointF> RegionView::shownTerminal(int trace) const {
  const QCPCurve* c = lanes_.at(trace).point;
  if (c->dataCount() == 0) return std::nullopt;
  return QPointF(c->data()->constBegin()->key, c->data()->constBegin()->value);
}

}  // namespace wmr::widgets
