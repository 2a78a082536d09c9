// The views on their own: number fields, the region (18) view, the map's goal drag and
// horizon, the time plot's read-out, the metrics table.
#include <QSignalSpy>
#include <numbers>
#include <QToolTip>
#include <QtTest>

#include "tests/gui_test_support.hpp"

#include "core/control/fallback_plan.hpp"
#include "core/scenario/catalogue.hpp"
#include "widgets/common/number_format.hpp"
#include "widgets/editors/number_field.hpp"
#include "widgets/map/map_view.hpp"
#include "widgets/metrics/metrics_table.hpp"
#include "widgets/model/run_trace.hpp"
#include "widgets/plots/time_plot.hpp"
#include "widgets/stability/interval_bar.hpp"
#include "widgets/stability/region_view.hpp"

using namespace wmr;
using namespace wmr::widgets;

namespace {
// A step whose plan ends at the terminal error `eT`, with a 3-state horizon.
StepRecord step(int k, const ErrorState& eT) {
  StepRecord r;
  r.k = k;
  r.t = 0.3 * k;
  r.x = State(0.1 * k, 0.05 * k, 0.0);
  r.xe = ErrorState(1.0, 1.0, 0.0);
  r.u = Control(0.1, 0.0);
  r.solve.predictedStates = {r.x, r.x + State(0.1, 0, 0), r.x + State(0.2, 0, 0)};
  r.solve.predictedErrors = {r.xe, r.xe, eT};
  r.solve.terminalRegion = terminalRegionMembership(eT);
  return r;
}
}  // namespace

class TestWidgetsViews : public QObject {
  Q_OBJECT
 private slots:
  void numberFieldRules() {
    NumberField q("q11", NumberRule::positive("Q positive definite (13)"));
    q.setValue(0.125);
    QCOMPARE(q.text(), QString("0.125"));
    QVERIFY(q.valid());
    QSignalSpy edited(&q, &NumberField::edited);
    q.selectAll();
    QTest::keyClicks(&q, "-2");
    QVERIFY(edited.count() >= 1);
    QVERIFY(!q.valid());
    QVERIFY(!q.value());
    QVERIFY(q.error().contains("q11: must be > 0 (Q positive definite (13))"));
    QVERIFY(q.toolTip().contains("must be > 0"));
    NumberField n("N", NumberRule::integerAtLeast(1, {}));
    n.setValue(30);
    QCOMPARE(n.value().value_or(0), 30.0);
    n.setText("0");
    n.setValue(0);
    QVERIFY(!n.valid());
    NumberField a("alpha", NumberRule::nonNegative({}));
    a.setValue(0);
    QVERIFY(a.valid());
    a.setExtraError("must exceed something");
    QVERIFY(!a.valid());
    QVERIFY(a.value());  // parses; only the cross-field check fails
    a.setExtraError({});
    QVERIFY(a.valid());
  }

  void regionViewFlagsExits() {
    TraceSet set;
    set.reset({TerminalDesign::Region});
    RegionView v;
    v.configure(set);
    // Inside (18): |x| >= |y| and y theta < 0.
    set.traces[0].append(step(0, ErrorState(0.2, 0.05, -0.1)));
    v.refresh(set);
    QVERIFY(v.inside(0));
    QCOMPARE(v.exits(0), 0);
    QVERIFY(v.banner().contains("inside (18)"));
    // |y| > |x|: outside, and the banner says so.
    set.traces[0].append(step(1, ErrorState(0.02, 0.08, -0.1)));
    v.refresh(set);
    QVERIFY(!v.inside(0));
    QCOMPARE(v.exits(0), 1);
    QVERIFY(v.banner().contains("OUTSIDE region (18)"));
    QVERIFY(v.banner().contains("outside in 1 of 2 solves"));
    // Wrong sign of y theta: outside as well.
    set.traces[0].append(step(2, ErrorState(0.2, 0.05, 0.1)));
    v.refresh(set);
    QVERIFY(!v.inside(0));
    QCOMPARE(v.exits(0), 2);
    QVERIFY(v.findChild<QLabel*>("regionSign")->text().contains("needs y_eT < 0"));
  }

  // Issue: the exported region plot had four unlabeled legend entries, and its PDF made
  // poppler report "No current point in closepath" (zero-area halves at theta_eT = 0).
  void regionLegendNamesEveryEntry() {
    TraceSet set;
    set.reset({TerminalDesign::Equality, TerminalDesign::Region});
    RegionView v;
    v.configure(set);
    QCustomPlot* p = v.plot();
    const auto names = [p] {
      QStringList n;
      for (int i = 0; i < p->legend->itemCount(); ++i)
        if (auto* item = qobject_cast<QCPPlottableLegendItem*>(p->legend->item(i)))
          n << item->plottable()->name();
      return n;
    };
    // theta_eT = 0: the halves have no area, so they are neither drawn nor listed.
    const QString eq = set.traces[0].label, reg = set.traces[1].label;
    QCOMPARE(names(), (QStringList{"|x_eT| >= |y_eT| (18)", eq, reg}));
    for (int i = 0; i < p->plottableCount(); ++i) {
      auto* c = qobject_cast<QCPCurve*>(p->plottable(i));
      if (c && c->visible() && c->brush() != Qt::NoBrush) {
        double area = 0.0;  // shoelace: every drawn polygon has an inside
        for (auto a = c->data()->constBegin(); a != c->data()->constEnd(); ++a) {
          auto b = a + 1 == c->data()->constEnd() ? c->data()->constBegin() : a + 1;
          area += a->key * b->value - b->key * a->value;
        }
        QVERIFY(std::abs(area) > 0.0);
      }
    }
    set.traces[1].append(step(0, ErrorState(0.2, -0.05, 0.1)));
    v.refresh(set);
    QStringList shown = names();
    shown.sort();
    QStringList expected{"|x_eT| >= |y_eT| (18)", "and y_eT theta_eT < 0 (18)", eq, reg};
    expected.sort();
    QCOMPARE(shown, expected);
    QVERIFY(!names().contains(QString()));
  }

  // Issue: in compare mode the two robots blended into one brown shape, and in parallel
  // parking the legend covered the goal at (0, 2).
  void mapKeepsRobotsAndGoalVisible() {
    MapView m;
    m.resize(600, 600);
    m.show();
    QVERIFY(QTest::qWaitForWindowExposed(&m));
    m.setStart(Pose{0, 0, 0});
    m.setGoal(Pose{0.0, 2.0, std::numbers::pi / 2});
    TraceSet set;
    set.reset({TerminalDesign::Equality, TerminalDesign::Region});
    m.configure(set);
    m.replot();
    QVERIFY(!m.legend->outerRect().intersects(m.axisRect()->rect()));
    const QPointF goal(m.xAxis->coordToPixel(0.0), m.yAxis->coordToPixel(2.0));
    QVERIFY(m.axisRect()->rect().contains(goal.toPoint()));
    // Both robots stand on the start pose: each colour must still be seen there.
    const QImage img = m.grab().toImage();
    const QPoint c(int(m.xAxis->coordToPixel(0.0)), int(m.yAxis->coordToPixel(0.0)));
    const int r = int(std::abs(m.xAxis->coordToPixel(0.3) - c.x()));
    int blue = 0, orange = 0;
    for (int y = c.y() - r; y <= c.y() + r; ++y)
      for (int x = c.x() - r; x <= c.x() + r; ++x) {
        const QColor p = img.pixelColor(x * img.width() / m.width(), y * img.height() / m.height());
        if (p.blue() - p.red() > 40) ++blue;
        if (p.red() - p.blue() > 80 && p.green() < p.red()) ++orange;
      }
    QVERIFY2(blue > 50 && orange > 20, qPrintable(QString("blue %1, orange %2").arg(blue).arg(orange)));
  }

  void mapShowsHorizonAndDragsGoal() {
    MapView m;
    m.resize(600, 600);
    m.show();
    QVERIFY(QTest::qWaitForWindowExposed(&m));
    m.setStart(Pose{0, 0, 0});
    m.setGoal(Pose{2.0, 2.0, 1.0});
    TraceSet set;
    set.reset({TerminalDesign::Equality, TerminalDesign::Region});
    m.configure(set);
    set.traces[0].append(step(0, ErrorState::Zero()));
    set.traces[0].append(step(1, ErrorState::Zero()));
    set.traces[1].append(step(0, ErrorState::Zero()));
    m.refresh(set);
    QCOMPARE(m.travelledPoints(0), 2);
    QCOMPARE(m.travelledPoints(1), 1);
    QCOMPARE(m.horizonPoints(0), 3);
    QVERIFY(m.terminalMarked(1));
    m.replot();

    QSignalSpy dragged(&m, &MapView::goalDragged);
    const QPoint goal(int(m.xAxis->coordToPixel(2.0)), int(m.yAxis->coordToPixel(2.0)));
    const QPoint target(int(m.xAxis->coordToPixel(1.0)), int(m.yAxis->coordToPixel(1.5)));
    QTest::mousePress(&m, Qt::LeftButton, {}, goal);
    QMouseEvent move(QEvent::MouseMove, target, m.mapToGlobal(target), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QCoreApplication::sendEvent(&m, &move);
    QTest::mouseRelease(&m, Qt::LeftButton, {}, target);
    QVERIFY(dragged.count() >= 1);
    const Pose g = dragged.last().first().value<Pose>();
    QVERIFY(std::abs(g.x - 1.0) < 0.05);
    QVERIFY(std::abs(g.y - 1.5) < 0.05);
    QCOMPARE(g.theta, 1.0);  // a plain drag moves, Shift+drag turns
    // A new generation of traces clears the paths.
    set.reset({TerminalDesign::Equality});
    m.refresh(set);
    QCOMPARE(m.travelledPoints(0), 0);
  }

  void timePlotReadout() {
    TimePlot p("theta_e", "rad");
    QCPGraph* g = p.addSeries("theta_e region", QPen(Qt::red));
    g->addData({0.0, 0.3, 0.6}, {1.0, 0.5, 0.25}, true);
    p.addLevel(0.7, QPen(Qt::black), "bound");
    const QString at = p.readoutAt(0.32);
    QVERIFY2(at.contains("theta_e region = 0.5"), qPrintable(at));
    QVERIFY(p.readoutAt(10.0).contains("= 0.25"));
    // Issue: the readout stayed after the mouse left, and the tooltip covered it.
    p.resize(400, 300);
    p.show();
    QVERIFY(QTest::qWaitForWindowExposed(&p));
    p.setHoverEnabled(true);
    p.fitAll();
    p.replot();
    const QPoint inside = p.axisRect()->rect().center();
    QTest::mouseMove(&p, inside);
    QTRY_VERIFY(p.readoutShown());
    QHelpEvent tip(QEvent::ToolTip, inside, p.mapToGlobal(inside));
    QCoreApplication::sendEvent(&p, &tip);
    QVERIFY(!QToolTip::isVisible());
    QEvent leave(QEvent::Leave);
    QCoreApplication::sendEvent(&p, &leave);
    QVERIFY(!p.readoutShown());
    p.fitAll();
    QCOMPARE(p.xAxis->range().upper, 0.6);
    QVERIFY(p.yAxis->range().contains(0.7));  // the level stays in view
    QVERIFY(p.yAxis->range().contains(0.25));
  }

  // The value axis shows the data, however often a frame is redrawn: a constant series (a
  // design that holds still after failed solves) keeps a small fixed range, a diverging one
  // is shown whole, and a cleared plot forgets the last run's ranges.
  void timePlotAxesFollowTheData() {
    TimePlot p("position error", "m");
    p.resize(600, 300);
    QCPGraph* g = p.addSeries("x_e", QPen(Qt::blue));
    for (int k = 0; k < 300; ++k) g->addData(0.1 * k, 0.0);
    for (int frame = 0; frame < 500; ++frame) p.follow(30.0, 30.0);
    QVERIFY2(p.yAxis->range().lower >= -0.01 && p.yAxis->range().upper <= 0.01,
             qPrintable(QString("[%1, %2]").arg(p.yAxis->range().lower).arg(p.yAxis->range().upper)));
    QVERIFY(p.yAxis->range().size() > 0.0);
    const QCPRange constant = p.yAxis->range();
    p.follow(30.0, 30.0);
    QCOMPARE(p.yAxis->range(), constant);  // the same data, the same range

    for (int k = 300; k < 400; ++k) g->addData(0.1 * k, std::pow(1.2, k - 300));  // diverging
    p.fitAll();
    const double top = std::pow(1.2, 99);
    QVERIFY(p.yAxis->range().upper >= top && p.yAxis->range().upper < 1.2 * top);
    p.fitAll();
    QVERIFY(p.yAxis->range().upper < 1.2 * top);

    // A constant non-zero level: a span of its own size.
    p.clearAll();
    QCPGraph* v = p.addSeries("v", QPen(Qt::red));
    p.addLevel(0.6, QPen(Qt::gray), "v max");
    for (int k = 0; k < 100; ++k) v->addData(0.1 * k, 0.6);
    for (int frame = 0; frame < 100; ++frame) p.follow(10.0, 10.0);
    QVERIFY(p.yAxis->range().lower > 0.5 && p.yAxis->range().upper < 0.7);

    // Reset: the next run's empty plot does not keep the diverged range.
    p.clearAll();
    p.addSeries("x_e", QPen(Qt::blue))->addData(0.0, 0.01);
    p.follow(0.0, 10.0);
    QVERIFY(p.yAxis->range().upper < 1.0);
  }

  // Numbers as a reader wants them (no "-0.0", no rounding noise, a click rounded to a pixel).
  void numbersReadAsMeant() {
    QCOMPARE(fixedText(-1e-5, 1), QString("0.0"));
    QCOMPARE(fixedText(-0.04, 1), QString("0.0"));
    QCOMPARE(fixedText(-0.06, 1), QString("-0.1"));
    QCOMPARE(fixedText(33.44, 1), QString("33.4"));
    QCOMPARE(significantText(8.88178e-16), QString("0"));
    QCOMPARE(significantText(-2.5e-3), QString("-0.0025"));
    QCOMPARE(roundToResolution(2.2598997359646504, 0.013, 0.0, 4.0), 2.26);
    QCOMPARE(roundToResolution(0.25001, 0.004, 0.25, 1.0), 0.25);
    QCOMPARE(roundToResolution(3.99999, 0.02, 0.0, 4.0), 4.0);

    // A click on a gain bar picks a value with no more digits than the pixel can mean.
    IntervalBar bar;
    bar.resize(317, 30);
    bar.setInterval(false, 0.25, 1.0);
    bar.setValue(1.0);
    QSignalSpy picked(&bar, &IntervalBar::valuePicked);
    QTest::mouseClick(&bar, Qt::LeftButton, {}, QPoint(123, 15));
    QCOMPARE(picked.count(), 1);
    const double v = picked.first().first().toDouble();
    const QString text = QString::number(v, 'g', QLocale::FloatingPointShortest);
    QVERIFY2(text.size() <= 6, qPrintable(text));
  }

  // At the end of forward-90 the view said "theta_eT < 0 (-2.84e-07 rad): (18)
  // needs y_eT > 0" beside "(-0.033, -0.033, -0.000) inside (18)": rounding noise chose the
  // shaded half, and its sign was printed.
  void regionSignWithinTheTolerance() {
    TraceSet set;
    set.reset({TerminalDesign::Region});
    RegionView v;
    v.configure(set);
    set.traces[0].append(step(0, ErrorState(-0.0331, -0.0329, -2.84e-07)));
    v.refresh(set);
    QVERIFY2(v.signText().startsWith("theta_eT = 0"), qPrintable(v.signText()));
    QVERIFY(!v.signText().contains("needs y_eT"));
    QVERIFY2(!v.banner().contains("-0.000"), qPrintable(v.banner()));
    QVERIFY2(v.banner().contains("(-0.033, -0.033, 0.000)"), qPrintable(v.banner()));
    // No half is shaded for a sign that is noise: only the cone's two polygons are filled.
    int filled = 0;
    for (int i = 0; i < v.plot()->plottableCount(); ++i) {
      auto* c = qobject_cast<QCPCurve*>(v.plot()->plottable(i));
      if (c && c->visible() && c->brush() != Qt::NoBrush) ++filled;
    }
    QCOMPARE(filled, 2);
    // Beyond the tolerance the sign counts again.
    set.traces[0].append(step(1, ErrorState(-0.0331, 0.0329, -2.0 * kRegionTolerance)));
    v.refresh(set);
    QVERIFY2(v.signText().contains("needs y_eT > 0"), qPrintable(v.signText()));
    // Scrubbing back decides the same way.
    v.showStep(set, 0);
    QVERIFY2(v.signText().startsWith("theta_eT = 0"), qPrintable(v.signText()));
  }

  // A failed solve's last iterate was drawn and judged "inside (18)", and its cost
  // plotted; a failed step has no terminal state and no cost in any view.
  void failedStepHasNoTerminalStateOrCost() {
    TraceSet set;
    set.reset({TerminalDesign::Equality});
    RegionView v;
    v.configure(set);
    set.traces[0].append(step(0, ErrorState(0.2, -0.05, 0.1)));
    v.refresh(set);
    QVERIFY(v.inside(0) && !v.failed(0));
    StepRecord bad = step(1, ErrorState(1.231, -0.362, 0.421));
    bad.solve.status = SolveStatus::Infeasible;
    bad.solve.cost = 12.5;
    FallbackPlan fallback;
    fallback.apply(InputBounds{}, bad.solve);  // what every controller does on a failure
    QVERIFY(bad.solve.failed());
    set.traces[0].append(bad);
    v.refresh(set);
    QVERIFY(!v.inside(0) && v.failed(0));
    QVERIFY2(!v.banner().contains("inside (18)"), qPrintable(v.banner()));
    QVERIFY2(v.banner().contains("solve failed</b> (infeasible)"), qPrintable(v.banner()));
    QVERIFY2(v.banner().contains("failed in 1 of 2 steps"), qPrintable(v.banner()));
    QVERIFY(!v.shownTerminal(0));
    QVERIFY(v.signText().contains("the latest solve failed"));
    QVERIFY(std::isnan(set.traces[0].cost[1]));
    QVERIFY(set.traces[0].planX[1].isEmpty());
    MapView m;
    m.configure(set);
    m.refresh(set);
    QCOMPARE(m.horizonPoints(0), 0);
    QVERIFY(!m.terminalMarked(0));
    // The step before still shows its own plan when scrubbed to.
    v.showStep(set, 0);
    QVERIFY(v.inside(0) && v.banner().contains("inside (18)"));
    v.showStep(set, 1);
    QVERIFY(!v.banner().contains("inside (18)"));
  }

  // The real-time iteration's C median read "0.00 ms" where the CLI said 0.0014.
  void metricsTableShowsMicroseconds() {
    MetricsTable t;
    RunMetrics m;
    m.solveMs.median = 0.0014;
    m.solveMs.mean = 0.00213;
    m.solveMs.max = 45.234;
    t.setColumns({{"region", Qt::red, m, "completed"}});
    QCOMPARE(t.text(MetricsTable::kSolveMedian, 0), QString("0.00140"));
    QCOMPARE(t.text(MetricsTable::kSolveMean, 0), QString("0.00213"));
    QCOMPARE(t.text(MetricsTable::kSolveMax, 0), QString("45.23"));
  }

  void metricsTableShowsColumns() {
    MetricsTable t;
    RunMetrics m;
    m.finalError = ErrorState(0.0012, -0.0034, 0.0005);
    m.gamma = 2.3141;
    m.tracking = true;
    m.positionBand = 0.025;
    t.setColumns({{"equality", Qt::blue, m, "completed"}, {"region", Qt::red, m, "stopped"}});
    QCOMPARE(t.columnCount(), 2);
    QCOMPARE(t.text(MetricsTable::kFinalX, 0), QString("1.2"));
    QCOMPARE(t.text(MetricsTable::kFinalY, 1), QString("-3.4"));
    QCOMPARE(t.text(MetricsTable::kGamma, 0), QString("2.314"));
    QCOMPARE(t.text(MetricsTable::kPositionBand, 1), QString("2.50"));
    QCOMPARE(t.text(MetricsTable::kOutcome, 1), QString("stopped"));
  }
};

WMR_GUI_TEST_MAIN(TestWidgetsViews)
#include "test_widgets_views.moc"
