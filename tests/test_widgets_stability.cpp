// The stability panel: the interval bars follow their input and report picks, the buttons
// put the gain the panel then shows, and the region (18) view on real closed loops shows
// only what is true (a failed solve is no plan "inside (18)"; no "-0.000").
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>
#include <sstream>

#include "tests/gui_test_support.hpp"
#include "tests/untimed.hpp"

#include "core/experiment/csv_log.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/runner.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/simulation/simulator.hpp"
#include "core/stability/conditions.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/model/run_trace.hpp"
#include "widgets/stability/interval_bar.hpp"
#include "widgets/stability/region_view.hpp"
#include "widgets/stability/stability_panel.hpp"

using namespace wmr;

namespace {

struct Run {
  Scenario scenario;
  std::vector<StepRecord> records;
  RunOutcome outcome;
};

// A closed loop through core, as the app and the CLI run it (ideal simulator, no wall clock).
Run closedLoop(const std::string& name, TerminalDesign d, int N, const std::string& solver = {}) {
  Run r;
  r.scenario = *findScenario(name);
  r.scenario.design = d;
  r.scenario.N = N;
  Simulator plant;
  RunOptions ro = testing::untimedRun();
  if (!solver.empty()) ro.solver.solver = solver;
  ClosedLoopRunner runner(r.scenario, plant, ro);
  r.outcome = runner.run();
  r.records = runner.records();
  return r;
}

// The cells of one column of a CSV log, row by row.
QStringList column(const std::vector<StepRecord>& records, const QString& name) {
  std::ostringstream os;
  writeCsvLog(os, records);
  QStringList lines = QString::fromStdString(os.str()).split('\n', Qt::SkipEmptyParts);
  const int c = int(lines.takeFirst().split(',').indexOf(name));
  QStringList out;
  for (const QString& l : lines) out << l.split(',').value(c, "<missing>");
  return out;
}

}  // namespace

class TestWidgetsStability : public QObject {
  Q_OBJECT
 private slots:
  void barFollowsReport() {
    widgets::IntervalBar bar;
    bar.resize(300, 34);
    const Scenario s = *findScenario("circle");
    const StabilityReport r = checkStability(s.weights, s.gains);
    bar.setInterval(r.betaInterval.empty, r.betaInterval.lo, r.betaInterval.hi);
    bar.setValue(s.gains.beta);
    QVERIFY(!bar.valueInside());  // beta = 8 misses (17b)
    bar.setValue(r.betaInterval.nearest(8.0));
    QVERIFY(bar.valueInside());
    QSignalSpy picked(&bar, &widgets::IntervalBar::valuePicked);
    bar.show();
    QTest::mouseClick(&bar, Qt::LeftButton, {}, QPoint(150, 17));
    QCOMPARE(picked.count(), 1);
    QVERIFY(picked.first().first().toDouble() > 0.0);
    const QImage img = bar.grab().toImage();
    QVERIFY(!img.isNull());
  }

  // Issue: with q22 empty the table said "invalid input" while the bars kept the intervals
  // of the last valid weights, and a click on them still suggested a gain.
  void invalidInputClearsTheBars() {
    widgets::StabilityPanel panel;
    const Scenario s = *findScenario("forward-90");
    panel.setReport(checkStability(s.weights, s.gains), s.gains);
    auto* alpha = panel.findChild<widgets::IntervalBar*>("alphaBar");
    auto* beta = panel.findChild<widgets::IntervalBar*>("betaBar");
    QVERIFY(alpha && beta && alpha->known() && beta->known());
    panel.setInvalid({"q22: empty"});
    QVERIFY(!alpha->known() && !beta->known());
    QVERIFY(!alpha->valueInside());
    QSignalSpy picked(&panel, &widgets::StabilityPanel::alphaSuggested);
    panel.resize(400, 600);
    panel.show();
    QTest::mouseClick(alpha, Qt::LeftButton, {}, QPoint(alpha->width() / 2, alpha->height() / 2));
    QCOMPARE(picked.count(), 0);
    const QStringList texts = [&] {
      QStringList t;
      for (auto* l : panel.findChildren<QLabel*>()) t << l->text();
      return t;
    }();
    QVERIFY2(!texts.join('|').contains("admissible ["), qPrintable(texts.join('|')));
    // Valid input again: the intervals come back.
    panel.setReport(checkStability(s.weights, s.gains), s.gains);
    QVERIFY(alpha->known() && alpha->valueInside());
  }

  // forward-90 with the equality design and N = 2 fails every solve, and the view
  // printed the failed, infeasible plan in bold as "x_eT = (1.231, -0.362, 0.421) inside
  // (18)", the log wrote terminal_in_region=1 for it.
  void failedPlanIsNeverInsideRegion() {
    const Run run = closedLoop("forward-90", TerminalDesign::Equality, 2);
    const RunMetrics m = computeMetrics(run.scenario, run.records, run.outcome);
    QCOMPARE(m.failures, m.steps);  // every solve failed, by the metrics' count
    widgets::TraceSet set;
    set.reset({TerminalDesign::Equality});
    widgets::RegionView v;
    v.configure(set);
    for (const StepRecord& r : run.records) {
      set.traces[0].append(r);
      v.refresh(set);
      QVERIFY2(!v.banner().contains("inside (18)"), qPrintable(v.banner()));
      QVERIFY(!v.inside(0) && v.failed(0));
      QVERIFY(!v.shownTerminal(0));
    }
    QVERIFY2(v.banner().contains(QString("failed in %1 of %1 steps").arg(m.steps)), qPrintable(v.banner()));
    for (int k = 0; k < set.steps(); k += 7) {
      v.showStep(set, k);
      QVERIFY2(!v.banner().contains("inside (18)"), qPrintable(v.banner()));
      QVERIFY2(v.banner().contains("solve failed"), qPrintable(v.banner()));
    }
    // The log: a failed step has no terminal membership, no terminal state and no cost.
    for (const char* c : {"terminal_in_region", "x_eT", "y_eT", "theta_eT", "cost", "plan_x"})
      QCOMPARE(column(run.records, c), QStringList(qsizetype(m.steps), QString()));
    QCOMPARE(column(run.records, "fallback").count("none"), 0);
  }

  // With N = 1 failed steps were logged and plotted with cost J = 0 (Ipopt's
  // last iterate; the Riccati solver's is another number, no more a cost).
  void failedStepsOfNOneHaveNoCost_data() {
    QTest::addColumn<QString>("solver");
    QTest::newRow("ipopt") << "ipopt";
    QTest::newRow("riccati") << "riccati";
  }
  void failedStepsOfNOneHaveNoCost() {
    QFETCH(QString, solver);
    const Run run = closedLoop("forward-90", TerminalDesign::Equality, 1, solver.toStdString());
    widgets::TraceSet set;
    set.reset({TerminalDesign::Equality});
    for (const StepRecord& r : run.records) set.traces[0].append(r);
    const QStringList cost = column(run.records, "cost");
    int failed = 0;
    for (std::size_t k = 0; k < run.records.size(); ++k) {
      const StepResult& s = run.records[k].solve;
      if (!s.failed()) {
        QVERIFY(s.cost && cost[qsizetype(k)].toDouble() == *s.cost);
        continue;
      }
      ++failed;
      QVERIFY(!s.cost);
      QCOMPARE(cost[qsizetype(k)], QString());
      QVERIFY(std::isnan(set.traces[0].cost[qsizetype(k)]));  // a gap in the plot of J
    }
    QVERIFY2(failed > 0, "forward-90 / equality / N = 1 no longer fails a solve: pick another case");
  }

  // At the end of forward-90 (region) the view printed "-0.000" and chose the
  // shaded half by the sign of rounding noise.
  void endOfForward90ShowsNoNegativeZero() {
    const Run run = closedLoop("forward-90", TerminalDesign::Region, 30);
    widgets::TraceSet set;
    set.reset({TerminalDesign::Region});
    widgets::RegionView v;
    v.configure(set);
    for (const StepRecord& r : run.records) set.traces[0].append(r);
    v.refresh(set);
    QVERIFY2(!v.banner().contains("-0.000"), qPrintable(v.banner()));
    QVERIFY2(!v.signText().contains("-0.00"), qPrintable(v.signText()));
    const StepResult& last = run.records.back().solve;
    QVERIFY(!last.failed() && !last.predictedErrors.empty());
    const double thetaT = last.predictedErrors.back()(2);
    qInfo("final x_eT = (%.3g, %.3g, %.3g)", last.predictedErrors.back()(0), last.predictedErrors.back()(1), thetaT);
    if (std::abs(thetaT) <= kRegionTolerance)
      QVERIFY2(v.signText().startsWith("theta_eT = 0"), qPrintable(v.signText()));
    for (int k = 0; k < set.steps(); ++k) {
      v.showStep(set, k);
      QVERIFY2(!v.banner().contains("-0.000"), qPrintable(QString("step %1: %2").arg(k).arg(v.banner())));
    }
  }

  // "Put beta inside" set the field to 7.989987468652 while the label said
  // 7.98999 and the bar 7.99: the button puts the number that the panel then shows.
  void putBetaInsideSetsTheShownValue() {
    const Scenario s = *findScenario("circle");
    widgets::StabilityPanel panel;
    widgets::ControllerPanel controller;
    controller.setScenario(s);
    QObject::connect(&panel, &widgets::StabilityPanel::betaSuggested, &controller, &widgets::ControllerPanel::setBeta);
    panel.setReport(checkStability(s.weights, s.gains), s.gains);
    QVERIFY(panel.betaFix()->isEnabled());  // beta = 8 misses (17b)
    panel.betaFix()->click();
    const QString field = controller.field("beta")->text();
    const double beta = controller.field("beta")->value().value_or(-1.0);
    TerminalGains g = s.gains;
    g.beta = beta;
    const StabilityReport r = checkStability(s.weights, g);
    panel.setReport(r, g);
    QVERIFY(r.c17b.satisfied);
    QVERIFY(!panel.betaFix()->isEnabled());
    QVERIFY(panel.betaBar()->valueInside());
    QString label;
    for (auto* l : panel.findChildren<QLabel*>())
      if (l->text().startsWith("beta = ")) label = l->text();
    QVERIFY2(label.startsWith("beta = " + field + ","), qPrintable(label + " vs the field's " + field));
    QCOMPARE(widgets::gainText(beta), field);
    // The interval's end reads alike on the bar and in the label.
    QVERIFY2(label.contains(widgets::gainText(r.betaInterval.hi) + "]"), qPrintable(label));
  }
};

WMR_GUI_TEST_MAIN(TestWidgetsStability)
#include "test_widgets_stability.moc"
