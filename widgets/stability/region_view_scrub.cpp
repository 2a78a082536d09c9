// The region view at one step of a recorded run.
#include <QLabel>
#include <algorithm>
#include <cmath>
#include <qcustomplot.h>

#include "widgets/common/number_format.hpp"
#include "widgets/stability/region_view.hpp"

namespace wmr::widgets {

namespace {
constexpr int kTrail = 60;  // as in region_view.cpp
}

void RegionView::drawPoint(const RunTrace& rt, Lane& l, int step) {
  l.any = true;
  const int term = rt.termAt[step];
  l.failed = rt.failed[step];
  if (term < 0) {
    // A failed solve has no terminal state: no point, and nothing inside (18).
    l.inside = false;
    l.point->data()->clear();
    return;
  }
  const double x = rt.termX[term], y = rt.termY[term];
  l.inside = rt.termInside[term];
  l.point->setData(QVector<double>{x}, QVector<double>{y});
  l.point->setScatterStyle(QCPScatterStyle(
      QCPScatterStyle::ssCircle,
      QPen(l.inside ? rt.color.darker(150) : QColor(211, 47, 47), l.inside ? 1.5 : 3.0), rt.color,
      l.inside ? 10 : 14));
  extent_ = std::max(extent_, 1.25 * std::max(std::abs(x), std::abs(y)));
}

QString RegionView::bannerLine(const RunTrace& rt, int step, int exits, int failures, int steps) const {
  const QString dot = tr("<span style='color:%1'>&#9679;</span> %2: ").arg(rt.color.name(), rt.label);
  QString line;
  const int term = rt.termAt[step];
  if (rt.failed[step]) {
    line = dot + tr("<b style='color:#c62828'>solve failed</b> (%1): no plan, so no terminal "
                    "state x_eT to judge against (18)")
                     .arg(rt.failedStatus[step].toHtmlEscaped());
  } else if (term >= 0) {
    const QString at = tr("x_eT = (%1, %2, %3) ")
                           .arg(fixedText(rt.termX[term], 3), fixedText(rt.termY[term], 3),
                                fixedText(rt.termTheta[term], 3));
    line = dot + at + (rt.termInside[term] ? tr("<b>inside (18)</b>")
                                           : tr("<b style='color:#c62828'>OUTSIDE region (18)</b>"));
  } else {
    line = dot + tr("no plan at this step");
  }
  const int solved = steps - failures;
  if (exits > 0) line += tr(" — outside in %1 of %2 solves").arg(exits).arg(solved);
  if (failures > 0) line += tr(" — <b style='color:#c62828'>failed in %1 of %2 steps</b>").arg(failures).arg(steps);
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
    const int step = std::clamp(k, 0, rt.size() - 1);
    // The trail: the terminal states predicted up to step k.
    int term = -1;
    for (int s = step; s >= 0 && term < 0; --s) term = rt.termAt[s];
    const int from = std::max(0, term + 1 - kTrail);
    l.trail->setData(rt.termX.mid(from, term + 1 - from), rt.termY.mid(from, term + 1 - from));
    drawPoint(rt, l, step);
    int exits = 0, failures = 0;
    for (int j = 0; j <= step; ++j) {
      if (rt.failed[j]) ++failures;
      else if (rt.termAt[j] >= 0 && !rt.termInside[rt.termAt[j]]) ++exits;
    }
    lines << bannerLine(rt, step, exits, failures, step + 1);
    if (int(i) == primary) {
      const int own = rt.termAt[step];
      shadeSign(own >= 0 ? std::optional<double>(rt.termTheta[own]) : std::nullopt);
      noteMargins(rt, step);
    }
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
