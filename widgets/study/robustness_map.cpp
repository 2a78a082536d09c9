#include "widgets/study/robustness_map.hpp"

#include <qcustomplot.h>

#include <cmath>

namespace wmr::widgets {

namespace {

struct Outcome {
  const char* name;
  QColor colour;
  QCPScatterStyle::ScatterShape shape;
};

// In the order a reader ranks them: the good, then worse and worse.
const Outcome kOutcomes[] = {
    {"at the goal", QColor(46, 139, 87), QCPScatterStyle::ssDisc},
    {"ends away", QColor(230, 145, 30), QCPScatterStyle::ssDisc},
    {"failed steps", QColor(200, 30, 30), QCPScatterStyle::ssCircle},
    {"every solve failed", QColor(20, 20, 20), QCPScatterStyle::ssCross},
};

int outcomeOf(const study::RobustnessLoop& l, double away) {
  if (l.verdict == RunVerdict::EverySolveFailed) return 3;
  if (l.failed()) return 2;
  return l.endsAway(away) ? 1 : 0;
}

}  // namespace

bool saveRobustnessMap(const study::RobustnessConfig& c, const std::vector<Pose>& starts,
                       const std::vector<std::optional<study::RobustnessLoop>>& loops, const QString& path,
                       int width, int height) {
  QCustomPlot plot;
  plot.resize(width, height);
  plot.plotLayout()->clear();
  plot.setAutoAddPlottableToLegend(false);
  const int n = c.combinations();
  const int columns = n <= 3 ? n : int(std::ceil(std::sqrt(double(n))));
  const Pose goal = c.base.reference.goal;
  QCPLegend* legend = nullptr;
  for (int k = 0; k < n; ++k) {
    auto* rect = new QCPAxisRect(&plot);
    plot.plotLayout()->addElement(2 * (k / columns) + 1, k % columns, rect);
    auto* title = new QCPTextElement(&plot, QString::fromStdString(c.combination(k).text()));
    plot.plotLayout()->addElement(2 * (k / columns), k % columns, title);
    rect->axis(QCPAxis::atBottom)->setLabel("x (m)");
    rect->axis(QCPAxis::atLeft)->setLabel("y (m)");
    const double r = c.outer * 1.05;
    rect->axis(QCPAxis::atBottom)->setRange(goal.x - r, goal.x + r);
    rect->axis(QCPAxis::atLeft)->setRange(goal.y - r, goal.y + r);
    int counts[4] = {0, 0, 0, 0};
    QVector<double> xs[4], ys[4];
    for (int s = 0; s < c.starts; ++s) {
      const auto& l = loops[std::size_t(s * n + k)];
      if (!l) continue;
      const int o = outcomeOf(*l, c.away);
      ++counts[o];
      xs[o] << starts[std::size_t(s)].x;
      ys[o] << starts[std::size_t(s)].y;
    }
    for (int o = 0; o < 4; ++o) {
      QCPGraph* g = plot.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
      g->setLineStyle(QCPGraph::lsNone);
      g->setScatterStyle(QCPScatterStyle(kOutcomes[o].shape, kOutcomes[o].colour, kOutcomes[o].colour,
                                         o >= 2 ? 7 : 5));
      g->setData(xs[o], ys[o]);
      g->setName(kOutcomes[o].name);
    }
    // The panel's counts in its title; the outcomes' legend once, in the first panel.
    title->setText(QString("%1: %2 at the goal, %3 away, %4 with failed steps, %5 all failed")
                       .arg(QString::fromStdString(c.combination(k).text()))
                       .arg(counts[0]).arg(counts[1]).arg(counts[2]).arg(counts[3]));
    if (k == 0) {
      legend = new QCPLegend;
      rect->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignRight);
      legend->setLayer("legend");
      legend->setFont(QFont(plot.font().family(), 8));
      for (int o = 0; o < 4; ++o) plot.graph(o)->addToLegend(legend);
    }
    QCPGraph* mark = plot.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    mark->setLineStyle(QCPGraph::lsNone);
    mark->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssStar, Qt::blue, 14));
    mark->setData(QVector<double>{goal.x}, QVector<double>{goal.y});
    mark->setName("goal");
    if (k == 0) mark->addToLegend(legend);
  }
  plot.replot();
  return plot.savePng(path, width, height);
}

}  // namespace wmr::widgets
