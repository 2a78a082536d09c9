#include "widgets/report/paper_figures.hpp"

#include "widgets/common/view_style.hpp"

#include <qcustomplot.h>

#include <cmath>
#include <iterator>
#include <set>
#include <stdexcept>

namespace wmr::widgets {

namespace {

const QColor kDesignColour[] = {QColor(25, 118, 210), QColor(211, 47, 47), QColor(110, 110, 110)};

// The paper's two designs and the baseline in its colours; a registered design in grey.
QColor colourOf(TerminalDesign d) {
  return d.index() < int(std::size(kDesignColour)) ? kDesignColour[d.index()] : QColor(60, 60, 60);
}

QString designLabel(TerminalDesign d) { return QString::fromStdString(info(d).legend); }

// A plot with rows x cols axis rects, each with a title.
struct Grid {
  QCustomPlot plot;
  std::vector<QCPAxisRect*> rects;
  Grid(int rows, int cols, const QStringList& titles) {
    plot.setLocale(numberLocale());  // a figure is a file: the point, whatever the locale
    plot.plotLayout()->clear();
    int i = 0;
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c, ++i) {
        auto* title = new QCPTextElement(&plot, i < titles.size() ? titles[i] : QString(),
                                         QFont("sans", 10, QFont::Bold));
        auto* rect = new QCPAxisRect(&plot);
        plot.plotLayout()->addElement(2 * r, c, title);
        plot.plotLayout()->addElement(2 * r + 1, c, rect);
        rects.push_back(rect);
      }
  }
  QCPCurve* curve(int i, const QVector<double>& x, const QVector<double>& y, const QPen& pen) {
    auto* c = new QCPCurve(rects[i]->axis(QCPAxis::atBottom), rects[i]->axis(QCPAxis::atLeft));
    c->setData(x, y);
    c->setPen(pen);
    return c;
  }
  QCPGraph* graph(int i, const QVector<double>& x, const QVector<double>& y, const QPen& pen) {
    auto* g = plot.addGraph(rects[i]->axis(QCPAxis::atBottom), rects[i]->axis(QCPAxis::atLeft));
    g->setData(x, y, true);
    g->setPen(pen);
    return g;
  }
  void labels(int i, const QString& x, const QString& y) {
    rects[i]->axis(QCPAxis::atBottom)->setLabel(x);
    rects[i]->axis(QCPAxis::atLeft)->setLabel(y);
  }
  void legend(int i, Qt::Alignment where = Qt::AlignTop | Qt::AlignRight) {
    auto* l = new QCPLegend;
    rects[i]->insetLayout()->addElement(l, where);
    l->setLayer("legend");
    l->setFont(QFont("sans", 8));
    for (int k = 0; k < plot.plottableCount(); ++k) {
      QCPAbstractPlottable* p = plot.plottable(k);
      if (p->keyAxis()->axisRect() == rects[i] && !p->name().isEmpty()) p->addToLegend(l);
    }
  }
  void fit() {
    std::set<QCPAxisRect*> seen;
    for (int k = 0; k < plot.plottableCount(); ++k) {
      QCPAbstractPlottable* p = plot.plottable(k);
      QCPAxisRect* rect = p->keyAxis()->axisRect();
      p->rescaleAxes(seen.count(rect) > 0);
      seen.insert(rect);
    }
    for (QCPAxisRect* r : rects)
      for (QCPAxis* a : {r->axis(QCPAxis::atBottom), r->axis(QCPAxis::atLeft)}) a->scaleRange(1.08);
  }
  void save(const QString& path, int w, int h, QStringList& written) {
    plot.resize(w, h);
    plot.replot();
    if (!plot.savePng(path, w, h)) throw std::runtime_error("cannot write " + path.toStdString());
    written << path;
  }
};

QPen pen(TerminalDesign d, qreal width = 1.6) {
  QPen p(colourOf(d), width);
  if (d == TerminalDesign::Region) p.setStyle(Qt::DashLine);
  if (d == TerminalDesign::None) p.setStyle(Qt::DotLine);
  return p;
}

void pathOf(const ReproducedRun& run, QVector<double>& x, QVector<double>& y) {
  for (const StepRecord& s : run.records) x << s.x(0), y << s.x(1);
  x << run.outcome.finalState(0), y << run.outcome.finalState(1);
}

void parkingPaths(const Reproduction& r, bool forward, const QString& path, QStringList& written) {
  QStringList titles;
  std::vector<const ReproducedRun*> cases;
  for (const auto& run : r.runs)
    if (run.scenario.reference.kind == ReferenceKind::Parking &&
        run.scenario.name.rfind(forward ? "forward" : "parallel", 0) == 0 &&
        run.scenario.design == TerminalDesign::Equality) {
      cases.push_back(&run);
      titles << QString::fromStdString(run.scenario.description);
    }
  Grid g(2, 2, titles);
  for (std::size_t i = 0; i < cases.size() && i < 4; ++i) {
    for (const auto& run : r.runs) {
      if (run.scenario.name != cases[i]->scenario.name) continue;
      QVector<double> x, y;
      pathOf(run, x, y);
      g.curve(int(i), x, y, pen(run.scenario.design))->setName(designLabel(run.scenario.design));
    }
    const Pose goal = cases[i]->scenario.reference.goal;
    QVector<double> ax{goal.x, goal.x + 0.3 * std::cos(goal.theta)}, ay{goal.y, goal.y + 0.3 * std::sin(goal.theta)};
    g.curve(int(i), ax, ay, QPen(Qt::black, 2.5))->setName("goal pose");
    g.labels(int(i), "x (m)", "y (m)");
    g.rects[i]->axis(QCPAxis::atLeft)->setScaleRatio(g.rects[i]->axis(QCPAxis::atBottom), 1.0);
  }
  g.legend(0, Qt::AlignBottom | Qt::AlignRight);
  g.fit();
  for (QCPAxisRect* rect : g.rects) rect->axis(QCPAxis::atLeft)->setScaleRatio(rect->axis(QCPAxis::atBottom), 1.0);
  g.save(path, 1200, 1000, written);
}

void parkingControls(const Reproduction& r, const QString& path, QStringList& written) {
  Grid g(2, 2, {"v (m/s), terminal equality", "v (m/s), terminal region", "omega (rad/s), terminal equality",
                "omega (rad/s), terminal region"});
  int shade = 0;
  for (const auto& run : r.runs) {
    if (run.scenario.reference.kind != ReferenceKind::Parking || run.scenario.design == TerminalDesign::None) continue;
    const int col = run.scenario.design == TerminalDesign::Equality ? 0 : 1;
    QVector<double> t, v, w;
    for (const StepRecord& s : run.records) t << s.t, v << s.u(0), w << s.u(1);
    const QColor c = QColor::fromHsv((shade++ / 2) * 45 % 360, 200, 200);
    g.graph(col, t, v, QPen(c, 1.2))->setName(col == 0 ? QString::fromStdString(run.scenario.name) : "");
    g.graph(2 + col, t, w, QPen(c, 1.2));
  }
  for (int i = 0; i < 4; ++i) g.labels(i, "t (s)", i < 2 ? "v (m/s)" : "omega (rad/s)");
  g.legend(0);
  g.fit();
  for (int i = 0; i < 4; ++i) g.rects[i]->axis(QCPAxis::atLeft)->setRange(i < 2 ? QCPRange(-0.3, 0.65) : QCPRange(-0.75, 0.75));
  g.save(path, 1200, 900, written);
}

void trackingFigures(const Reproduction& r, const QString& dir, QStringList& written) {
  Grid paths(1, 2, {"Circle (19)", "Figure eight (20)"});
  Grid errs(3, 2, {"position error |(x_e, y_e)| (m), circle", "eight", "theta_e (rad), circle", "eight",
                   "v (m/s) and omega (rad/s), circle", "eight"});
  for (const auto& run : r.runs) {
    if (run.scenario.reference.kind == ReferenceKind::Parking || run.scenario.design == TerminalDesign::None) continue;
    const int col = run.scenario.name == "circle" ? 0 : 1;
    QVector<double> x, y, t, e, th, v, w, rx, ry;
    pathOf(run, x, y);
    for (const StepRecord& s : run.records) {
      t << s.t, e << std::hypot(s.xe(0), s.xe(1)), th << s.xe(2), v << s.u(0), w << s.u(1);
      rx << s.ref.x, ry << s.ref.y;
    }
    paths.curve(col, x, y, pen(run.scenario.design))->setName(designLabel(run.scenario.design));
    if (run.scenario.design == TerminalDesign::Equality) paths.curve(col, rx, ry, QPen(Qt::black, 1, Qt::DotLine))->setName("reference");
    errs.graph(col, t, e, pen(run.scenario.design))->setName(designLabel(run.scenario.design));
    errs.graph(2 + col, t, th, pen(run.scenario.design));
    errs.graph(4 + col, t, v, pen(run.scenario.design));
    QPen wp = pen(run.scenario.design);
    wp.setColor(wp.color().darker(160));
    errs.graph(4 + col, t, w, wp);
  }
  for (int i = 0; i < 2; ++i) paths.labels(i, "x (m)", "y (m)");
  for (int i = 0; i < 6; ++i) errs.labels(i, "t (s)", "");
  paths.legend(0);
  errs.legend(0);
  paths.fit();
  for (QCPAxisRect* rect : paths.rects) rect->axis(QCPAxis::atLeft)->setScaleRatio(rect->axis(QCPAxis::atBottom), 1.0);
  errs.fit();
  paths.save(dir + "/fig4-tracking-paths.png", 1200, 650, written);
  errs.save(dir + "/fig5-tracking-errors.png", 1200, 1000, written);
}

}  // namespace

QStringList renderPaperFigures(const Reproduction& r, const QString& dir) {
  QStringList written;
  parkingPaths(r, true, dir + "/fig2-forward.png", written);
  parkingPaths(r, false, dir + "/fig2-parallel.png", written);
  parkingControls(r, dir + "/fig3-controls.png", written);
  trackingFigures(r, dir, written);
  return written;
}

}  // namespace wmr::widgets
