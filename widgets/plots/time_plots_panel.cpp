#include "widgets/plots/time_plots_panel.hpp"

#include <QGridLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "widgets/plots/time_plot.hpp"

namespace wmr::widgets {

namespace {
const QColor kRef(90, 90, 90);
const QColor kBound(198, 40, 40);
}  // namespace

const std::vector<QString>& TimePlotsPanel::plotNames() {
  static const std::vector<QString> names = {"position-error", "heading-error", "v", "omega",
                                             "computation", "cost"};
  return names;
}

TimePlotsPanel::TimePlotsPanel(QWidget* parent) : QWidget(parent) {
  auto* top = new QVBoxLayout(this);
  top->setContentsMargins(2, 2, 2, 2);
  top->setSpacing(2);
  key_ = new QLabel;
  key_->setObjectName("plotKey");
  key_->setTextFormat(Qt::RichText);
  // Wrapped, so that a long key never widens the dock and squeezes its neighbours.
  key_->setWordWrap(true);
  top->addWidget(key_);
  auto* grid = new QGridLayout;
  grid->setSpacing(2);
  top->addLayout(grid, 1);
  plots_ = {new TimePlot(tr("Position error x_e, y_e (3)"), "m"),
            new TimePlot(tr("Heading error theta_e (3)"), "rad"),
            new TimePlot(tr("Linear velocity v, bounds (21)"), "m/s"),
            new TimePlot(tr("Angular velocity omega, bounds (21)"), "rad/s"),
            new TimePlot(tr("Computation per step C, deadline dt"), "ms", tr("iterations")),
            new TimePlot(tr("Cost J (7)"), "J")};
  const QString tips[] = {
      tr("x_e and y_e of the error state (3), in the robot frame; solid x_e, dashed y_e."),
      tr("theta_e = theta_r - theta of (3), wrapped to (-pi, pi]."),
      tr("Applied v (inside (21)), the reference v_r of (2) dashed, and the bounds of (21)."),
      tr("Applied omega (inside (21)), the reference omega_r of (2) dashed, and the bounds of (21)."),
      tr("Wall-clock time of each solve (the paper's C) against the deadline dt; Ipopt "
         "iterations on the right axis (dotted)."),
      tr("Optimal cost J of (7) at each step (plus the terminal cost (12) for the region "
         "design); it decreases along a stabilizing closed loop.")};
  const QStringList shorter[] = {{tr("x_e, y_e (3)")},
                                 {tr("theta_e (3)")},
                                 {tr("v, bounds (21)"), tr("v (21)")},
                                 {tr("omega, bounds (21)"), tr("omega (21)")},
                                 {tr("Computation C, deadline dt"), tr("C per step")},
                                 {tr("J (7)")}};
  for (int i = 0; i < kCount; ++i) {
    plots_[i]->setShortTitles(shorter[i]);
    plots_[i]->setObjectName("plot-" + plotNames()[i]);
    plots_[i]->setToolTip(tips[i]);
    grid->addWidget(plots_[i], i / 3, i % 3);
  }
  plots_[kSolver]->setLogarithmic(true);
}

int TimePlotsPanel::seriesPoints(int plot, int series) const {
  return plots_.at(plot)->graph(series)->dataCount();
}

void TimePlotsPanel::configure(const TraceSet& set, double dt, const InputBounds& b, bool tracking) {
  tracking_ = tracking;
  for (TimePlot* p : plots_) {
    p->clearAll();
    p->setHoverEnabled(false);
  }
  lanes_.assign(set.traces.size(), Lane{});
  generation_ = set.generation;
  // Series are added trace by trace in a fixed order that refresh() repeats.
  for (const RunTrace& tr : set.traces) {
    const QString n = tr.label;
    plots_[kPosition]->addSeries("x_e " + n, QPen(tr.color, 1.6));
    plots_[kPosition]->addSeries("y_e " + n, QPen(tr.color, 1.6, Qt::DashLine));
    plots_[kHeading]->addSeries("theta_e " + n, QPen(tr.color, 1.6));
    plots_[kV]->addSeries("v " + n, QPen(tr.color, 1.6));
    plots_[kOmega]->addSeries("omega " + n, QPen(tr.color, 1.6));
    plots_[kSolver]->addSeries("C " + n, QPen(tr.color, 1.4));
    QCPGraph* it = plots_[kSolver]->addSeries("iter " + n, QPen(tr.color.lighter(130), 1.0, Qt::DotLine), true);
    it->setLineStyle(QCPGraph::lsStepLeft);
    plots_[kCost]->addSeries("J " + n, QPen(tr.color, 1.6));
  }
  QStringList key;
  for (const RunTrace& tr : set.traces)
    key << QStringLiteral("<span style='color:%1'><b>&#9472;&#9472;</b> %2</span>").arg(tr.color.name(), tr.label);
  key << tr("solid x_e, dashed y_e") << tr("<span style='color:#c62828'>-·- bounds (21), deadline dt</span>");
  if (tracking) key << tr("grey dashed: reference u_r (2)");
  key << tr("dotted: solver iterations (right axis)");
  key_->setText(key.join(QStringLiteral(" &nbsp;&nbsp; ")));
  if (tracking && !set.traces.empty()) {
    plots_[kV]->addSeries("v_r", QPen(kRef, 1.4, Qt::DashLine));
    plots_[kOmega]->addSeries("omega_r", QPen(kRef, 1.4, Qt::DashLine));
  }
  const QPen bound(kBound, 1.2, Qt::DashDotLine);
  plots_[kV]->addLevel(b.v_max, bound, tr("v_max (21)"));
  plots_[kV]->addLevel(b.v_min, bound, tr("v_min (21)"));
  plots_[kOmega]->addLevel(b.omega_max, bound, tr("omega_max (21)"));
  plots_[kOmega]->addLevel(b.omega_min, bound, tr("omega_min (21)"));
  plots_[kSolver]->addLevel(dt * 1000.0, QPen(kBound, 1.5, Qt::DashLine), tr("deadline dt"));
  plots_[kPosition]->addLevel(0.0, QPen(QColor(0, 0, 0, 60)), tr("zero"));
  for (TimePlot* p : plots_) {
    p->follow(0.0, window_);
    p->replot(QCustomPlot::rpQueuedReplot);
  }
}

void TimePlotsPanel::refresh(const TraceSet& set, double now, bool running) {
  if (set.generation != generation_ || set.traces.size() != lanes_.size()) return;
  const int traces = int(set.traces.size());
  bool added = false;
  for (int i = 0; i < traces; ++i) {
    const RunTrace& tr = set.traces[i];
    const int from = lanes_[i].drawn;
    const int n = tr.size() - from;
    if (n <= 0) continue;
    const QVector<double> t = tr.t.mid(from);
    const auto put = [&](int plot, int series, const QVector<double>& col) {
      plots_[plot]->graph(series)->addData(t, col.mid(from, n), true);
    };
    put(kPosition, 2 * i, tr.xe);
    put(kPosition, 2 * i + 1, tr.ye);
    put(kHeading, i, tr.thetaE);
    put(kV, i, tr.v);
    put(kOmega, i, tr.omega);
    put(kSolver, 2 * i, tr.solveMs);
    put(kSolver, 2 * i + 1, tr.iterations);
    put(kCost, i, tr.cost);
    for (double at : tr.controllerChanges)
      if (at >= t.front())
        for (TimePlot* p : plots_) p->addEventLine(at);
    if (tracking_ && i == 0) {
      put(kV, traces, tr.vRef);
      put(kOmega, traces, tr.omegaRef);
    }
    lanes_[i].drawn = tr.size();
    added = true;
  }
  // A paused run still moves on by Step: follow it then too, but leave a paused view
  // that the user zoomed alone while nothing new arrives.
  if (!running && !added) return;
  for (TimePlot* p : plots_) {
    p->follow(now, window_);
    p->replot(QCustomPlot::rpQueuedReplot);
  }
}

void TimePlotsPanel::finish() {
  for (TimePlot* p : plots_) {
    p->fitAll();
    p->setHoverEnabled(true);
  }
}

}  // namespace wmr::widgets
