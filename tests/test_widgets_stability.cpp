// The stability panel: the interval bars follow their input and report picks, the buttons
// put the gain the panel then shows, and the region (18) view on real closed loops shows
// only what is true (a failed solve is no plan "inside (18)"; no "-0.000").
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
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
#include "widgets/stability/condition_note.hpp"
#include "widgets/stability/interval_bar.hpp"
#include "widgets/stability/region_view.hpp"
#include "widgets/stability/stability_panel.hpp"

using namespace wmr;

Q_DECLARE_METATYPE(wmr::Weights)
Q_DECLARE_METATYPE(wmr::TerminalGains)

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
  RunSettings settings = testing::untimedRun(r.scenario);
  if (!solver.empty()) settings.solver.solver = *solverKind(solver);
  ClosedLoopRunner runner(settings, plant);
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

  // (17a), (17b) read as ASCII ("alpha^2") in a tooltip: they are set as equations beside
  // their checks, with what they mean, the margin with its sign and a move that makes a
  // failing one hold. Every number the note suggests is applied here and must make it hold.
  void notesRenderTheConditionsAndMovesThatHold_data() {
    QTest::addColumn<Weights>("w");
    QTest::addColumn<TerminalGains>("g");
    const Scenario circle = *findScenario("circle");
    QTest::newRow("circle: (17b) by 0.01") << circle.weights << circle.gains;
    QTest::newRow("parking, alpha 3") << Weights{} << TerminalGains{3.0, 1.0};
    QTest::newRow("no alpha can do it") << Weights{1.0, 1.0, 0.2, 1.0, 0.8} << TerminalGains{4.0, 1.0};
    QTest::newRow("beta too large") << Weights{} << TerminalGains{4.0, 1.2};
  }
  void notesRenderTheConditionsAndMovesThatHold() {
    QFETCH(Weights, w);
    QFETCH(TerminalGains, g);
    widgets::StabilityPanel panel;
    panel.evaluate(w, g);
    const StabilityReport r = checkStability(w, g);
    const std::pair<widgets::ConditionNote*, const ConditionCheck*> notes[] = {
        {panel.note17a(), &r.c17a}, {panel.note17b(), &r.c17b}};
    int moves = 0;
    for (const auto& [note, check] : notes) {
      const QString html = note->text();
      QVERIFY2(!html.contains("^2") && !html.contains(">="), qPrintable(html));
      QVERIFY2(html.contains("<sup>2</sup>") && html.contains("≥"), qPrintable(html));
      QVERIFY2(html.contains(note == panel.note17a() ? "r<sub>11</sub>" : "r<sub>22</sub>"), qPrintable(html));
      QVERIFY2(html.contains(QString("Margin <b>%1</b>").arg(widgets::signedText(check->margin))), qPrintable(html));
      if (check->margin < 0) QVERIFY2(html.contains("<b>−"), qPrintable(html));
      if (check->satisfied) {
        QVERIFY2(!html.contains("To make it hold"), qPrintable(html));
        continue;
      }
      QVERIFY2(html.contains("To make it hold"), qPrintable(html));
      static const QRegularExpression move(R"((raise|lower) (\w+) to (-?[0-9]+(?:\.[0-9]+)?(?:e[-+]?[0-9]+)?))");
      for (auto m = move.globalMatch(html); m.hasNext();) {
        const auto hit = m.next();
        Weights w2 = w;
        TerminalGains g2 = g;
        const QString name = hit.captured(2);
        const double v = hit.captured(3).toDouble();
        double* p = name == "alpha" ? &g2.alpha : name == "beta" ? &g2.beta : name == "q11" ? &w2.q11
                  : name == "q22" ? &w2.q22 : name == "q33" ? &w2.q33 : name == "r11" ? &w2.r11
                  : name == "r22" ? &w2.r22 : nullptr;
        QVERIFY2(p, qPrintable(name));
        QCOMPARE(hit.captured(1) == "raise", v > *p);
        *p = v;
        const StabilityReport after = checkStability(w2, g2);
        QVERIFY2((note == panel.note17a() ? after.c17a : after.c17b).satisfied,
                 qPrintable(hit.captured(0) + " leaves it failing: " + html));
        ++moves;
      }
    }
    QVERIFY(r.satisfied() || moves > 0);
  }

  // (18) beside its view: the equation, and the margins of the region design's terminal
  // state at every step shown, as core's membership computes them.
  void regionNoteShowsTheMarginsOfTheTerminalState() {
    const Run run = closedLoop("forward-90", TerminalDesign::Region, 30);
    widgets::TraceSet set;
    set.reset({TerminalDesign::Region});
    widgets::RegionView v;
    v.configure(set);
    QVERIFY2(v.note()->text().contains("|x<sub>eT</sub>| ≥ |y<sub>eT</sub>|"), qPrintable(v.note()->text()));
    QVERIFY(!v.note()->text().contains("Margins: |"));
    for (const StepRecord& r : run.records) set.traces[0].append(r);
    for (int k = 0; k < set.steps(); k += 5) {
      v.showStep(set, k);
      const StepResult& s = run.records[std::size_t(k)].solve;
      const QString html = v.note()->text();
      if (s.failed() || s.predictedErrors.empty()) {
        QVERIFY(!html.contains("Margins: |"));
        continue;
      }
      const RegionMembership m = terminalRegionMembership(s.predictedErrors.back());
      QVERIFY2(html.contains(widgets::signedText(m.xDominance)), qPrintable(html));
      QVERIFY2(html.contains(widgets::signedText(-m.signProduct)), qPrintable(html));
      QCOMPARE(html.contains("outside."), !m.insideClosed());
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
