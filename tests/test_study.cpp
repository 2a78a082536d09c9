// Parameter studies (core/experiment/study): the grid as written, the (17) boundary, and the
// closed loops of the cells: the paper's questions answered (short horizons infeasible for
// the terminal equality, the stall falling with q22), each cell equal to the same settings
// run alone, cancel keeping the finished cells, and the thread count changing no number.
#include <QtTest>
#include <atomic>
#include <cmath>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/experiment/metrics.hpp"
#include "core/experiment/runner.hpp"
#include "core/experiment/study/presets.hpp"
#include "core/experiment/study/study.hpp"
#include "core/experiment/study/study_boundary.hpp"
#include "core/experiment/study/study_io.hpp"
#include "core/experiment/study/study_spread.hpp"
#include "core/experiment/study/study_ticks.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/simulation/simulator.hpp"

using namespace wmr;
using namespace wmr::study;

namespace {

StudyConfig config(const char* scenario, TerminalDesign d, std::vector<const char*> axes) {
  StudyConfig c;
  c.base.scenario = *findScenario(scenario);
  c.base.scenario.design = d;
  for (const char* a : axes) c.axes.push_back(parseAxis(a));
  return c;
}

QString errorOf(const char* text) {
  try {
    parseAxis(text);
  } catch (const StudyError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

// The numbers of two cells that do not depend on the clock.
void compareCells(const CellResult& a, const CellResult& b) {
  QCOMPARE(a.done, b.done);
  QCOMPARE(a.lanes.size(), b.lanes.size());
  for (std::size_t l = 0; l < a.lanes.size(); ++l)
    for (const MetricInfo& m : metrics())
      if (!m.timing) QCOMPARE(m.value(a.lanes[l]), m.value(b.lanes[l]));
}

}  // namespace

class TestStudy : public QObject {
  Q_OBJECT
 private slots:
  void parsesRangesAndLists() {
    const StudyAxis lin = parseAxis("alpha=1:30:16");
    QCOMPARE(lin.param, study::param("alpha"));
    QCOMPARE(lin.scale, AxisScale::Linear);
    QCOMPARE(int(lin.values.size()), 16);
    QCOMPARE(lin.values.front(), 1.0);
    QCOMPARE(lin.values.back(), 30.0);
    QCOMPARE(lin.values[1], 1.0 + 29.0 / 15.0);

    const StudyAxis lg = parseAxis("q22=log:0.5:20:16");
    QCOMPARE(lg.scale, AxisScale::Log);
    QCOMPARE(lg.values.front(), 0.5);
    QCOMPARE(lg.values.back(), 20.0);
    // Evenly spaced in log: a constant ratio.
    const double ratio = lg.values[1] / lg.values[0];
    for (std::size_t i = 2; i < lg.values.size(); ++i)
      QVERIFY(std::abs(lg.values[i] / lg.values[i - 1] - ratio) < 1e-12);

    const StudyAxis list = parseAxis("N=30,10,20");
    QCOMPARE(list.param, study::param("N"));
    QCOMPARE(list.values, (std::vector<double>{10, 20, 30}));  // a map's axis runs one way
    QCOMPARE(parseAxis("theta_r=1.5708").values.size(), std::size_t(1));
    QCOMPARE(parseAxis("Q22=1,2").param, study::param("q22"));  // names ignore case
    QCOMPARE(parseAxis("goal_x=1,2").param, study::param("x_r"));
    QCOMPARE(parseAxis("q22=log:0.5:20:16").text(), std::string("q22=log:0.5:20:16"));

    // Cell units: each grid value at its own index, between them linear (in log on a log axis).
    QCOMPARE(lg.indexOf(lg.values[5]), 5.0);
    QVERIFY(std::abs(lg.valueAt(lg.indexOf(3.0)) - 3.0) < 1e-12);
    QVERIFY(std::abs(lg.valueAt(0.5) - std::sqrt(lg.values[0] * lg.values[1])) < 1e-12);
    QVERIFY(std::abs(list.indexOf(15.0) - 0.5) < 1e-12);
  }

  void refusesWhatCannotBeSwept_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("says");
    QTest::newRow("unknown name") << "q23=1:2:3" << "unknown parameter 'q23'; the parameters are dt, N, q11, q22";
    QTest::newRow("no =") << "q22" << "NAME=LO:HI:COUNT";
    QTest::newRow("bad number") << "alpha=1:x:4" << "HI must be a number";
    QTest::newRow("two parts") << "alpha=1:4" << "a range is LO:HI:COUNT";
    QTest::newRow("count 0") << "alpha=1:4:0" << "COUNT must be a whole number";
    QTest::newRow("count fraction") << "alpha=1:4:2.5" << "COUNT must be a whole number";
    QTest::newRow("log of zero") << "q22=log:0:20:5" << "a log range needs LO > 0";
    QTest::newRow("equal ends") << "alpha=2:2:5" << "LO and HI are equal";
    QTest::newRow("negative weight") << "q22=-1:2:4" << "q22 = -1 is outside (0, 1000000]";
    QTest::newRow("N not whole") << "N=10.5,20" << "N takes whole numbers";
    QTest::newRow("N repeats") << "N=10:12:8" << "N takes whole numbers";
    QTest::newRow("N zero") << "N=0,10" << "N = 0 is outside";
    QTest::newRow("twice") << "alpha=1,2,1" << "listed twice";
    QTest::newRow("empty") << "alpha=" << "no values";
    QTest::newRow("delay 2") << "delay=0,2" << "delay = 2 is outside [0, 1]";
  }
  void refusesWhatCannotBeSwept() {
    QFETCH(QString, text);
    QFETCH(QString, says);
    const QString e = errorOf(text.toUtf8().constData());
    QVERIFY2(e.contains(says), qPrintable(e));
  }

  void validatesTheStudyAsAWhole() {
    StudyConfig same = config("forward-90", TerminalDesign::Region, {"alpha=1,2", "alpha=3,4"});
    QVERIFY_THROWS_EXCEPTION(StudyError, validate(same));
    StudyConfig tracking = config("circle", TerminalDesign::Region, {"theta_r=0,1"});
    try {
      validate(tracking);
      QFAIL("a goal swept on a tracking scenario");
    } catch (const StudyError& e) {
      QVERIFY(QString(e.what()).contains("tracks a trajectory"));
    }
    StudyConfig none;
    none.base.scenario = *findScenario("forward-90");
    QVERIFY_THROWS_EXCEPTION(StudyError, validate(none));
    for (const Preset& p : presets()) validate(p.config);  // every preset is a valid study
  }

  // The boundary of (17) lies where min((17a), (17b)) is zero, and it separates the cells
  // whose conditions hold from those whose do not.
  void boundaryOfTheConditions() {
    StudyConfig c = config("forward-90", TerminalDesign::Region, {"q22=log:0.2:5:9", "alpha=1:10:10"});
    const Admissibility a = admissibility(c);
    QCOMPARE(a.kind, Admissibility::Kind::Partly);
    QVERIFY(!a.boundary.empty());
    for (const Segment& s : a.boundary) {
      const double q22 = c.axes[0].valueAt(s.x0), alpha = c.axes[1].valueAt(s.y0);
      Weights w = c.base.scenario.weights;
      w.q22 = q22;
      // (17a): alpha - q11 - r11 alpha^2 = q22 on the line ((17b) holds for the paper's beta).
      QVERIFY2(std::abs(alpha - w.q11 - w.r11 * alpha * alpha - q22) < 0.05,
               qPrintable(QString("%1 %2").arg(q22).arg(alpha)));
    }
    const auto lines = polylines(a.boundary);
    QCOMPARE(int(lines.size()), 1);  // one arc of the parabola across the map
    int in = 0;
    for (int i = 0; i < c.cells(); ++i) {
      const CellSettings s = c.cell(i);
      const bool holds = checkStability(s.scenario.weights, s.scenario.gains).satisfied();
      QCOMPARE(admissibleAt(c, i % c.columns(), i / c.columns()), holds);
      in += holds;
    }
    QVERIFY(in > 0 && in < c.cells());
    // A study that sweeps nothing of (17) is admissible everywhere or nowhere.
    QCOMPARE(admissibility(config("forward-90", TerminalDesign::Region, {"N=10,20"})).kind,
             Admissibility::Kind::Everywhere);
    // Keeping the gains admissible leaves only the weights without any admissible alpha.
    StudyConfig keep = config("parallel-0", TerminalDesign::Region, {"q22=log:1:20:8", "r11=log:0.01:0.125:8"});
    keep.keepGainsAdmissible = true;
    for (int i = 0; i < keep.cells(); ++i) {
      const CellSettings s = keep.cell(i);
      const StabilityReport r = checkStability(s.scenario.weights, s.scenario.gains);
      QCOMPARE(r.c17a.satisfied, !r.alphaInterval.empty);
    }
  }

  // The terminal equality (8)-(9) cannot be met over a short horizon: at N = 10 forward-90's
  // solves fail and the robot does not reach the goal; from N = 20 on they succeed and it parks.
  void shortHorizonsAreInfeasibleForTheEquality() {
    const StudyConfig c = config("forward-90", TerminalDesign::Equality, {"N=10,20,30"});
    const std::vector<CellResult> r = Study(c).run();
    QCOMPARE(int(r.size()), 3);
    const CellMetrics& n10 = r[0].lanes.at(0);
    QVERIFY2(n10.run.failures > n10.run.steps / 2, qPrintable(QString::number(n10.run.failures)));
    QVERIFY(n10.run.finalPositionError > 0.1);
    for (int i : {1, 2}) {
      const CellMetrics& m = r[std::size_t(i)].lanes.at(0);
      QCOMPARE(m.run.failures, 0);
      QVERIFY2(m.run.finalPositionError < 1e-3, qPrintable(QString::number(m.run.finalPositionError)));
    }
  }

  // The stall of docs/reproduction.md: a heavier lateral weight q22 leaves a smaller offset.
  void stallFallsAsTheLateralWeightGrows() {
    StudyConfig c = config("parallel-0", TerminalDesign::Region, {"q22=1,5,10"});
    c.base.scenario.weights.r11 = 0.02;
    c.keepGainsAdmissible = true;
    const std::vector<CellResult> r = Study(c).run();
    double previous = 1e9;
    for (const CellResult& cell : r) {
      const CellMetrics& m = cell.lanes.at(0);
      QVERIFY(m.conditions.satisfied());
      const double ye = std::abs(m.run.finalError(1));
      QVERIFY2(ye < previous, qPrintable(QString::number(ye)));
      previous = ye;
    }
    QVERIFY2(std::abs(r[0].lanes[0].run.finalError(1)) > 0.01, "q22 = 1 stalls by centimetres");
    QVERIFY2(previous < 0.005, "q22 = 10 by millimetres");
  }

  // A cell is the closed loop of its settings run alone.
  void cellsAreSingleRuns() {
    StudyConfig c = config("forward-90", TerminalDesign::Region, {"alpha=3,6", "noise=0,0.01"});
    c.compare = true;
    const std::vector<CellResult> cells = Study(c, 2).run();
    for (const CellResult& cell : cells) {
      QVERIFY(cell.done);
      const CellSettings s = c.cell(cell.index);
      for (std::size_t lane = 0; lane < 2; ++lane) {
        RunSettings lone = s;  // the cell's solver: without a time limit, as a study solves
        lone.scenario.design = c.designs()[lane];
        Simulator plant(lone.simulator);
        ClosedLoopRunner runner(lone, plant);
        const RunOutcome out = runner.run();
        const RunMetrics alone = computeMetrics(lone.scenario, runner.records(), out);
        const RunMetrics& m = cell.lanes[lane].run;
        QCOMPARE(m.finalError(0), alone.finalError(0));
        QCOMPARE(m.finalError(1), alone.finalError(1));
        QCOMPARE(m.finalError(2), alone.finalError(2));
        QCOMPARE(m.gamma, alone.gamma);
        QCOMPARE(m.iterations.median, alone.iterations.median);
        QCOMPARE(m.failures, alone.failures);
      }
    }
  }

  void threadCountChangesNoNumber() {
    const StudyConfig c = config("parallel-0", TerminalDesign::Region, {"q22=0.5,1", "alpha=3,4,5"});
    const std::vector<CellResult> one = Study(c, 1).run();
    for (int threads : {2, 3}) {
      const std::vector<CellResult> many = Study(c, threads).run();
      QCOMPARE(many.size(), one.size());
      for (std::size_t i = 0; i < one.size(); ++i) compareCells(one[i], many[i]);
    }
  }

  // Cancelling keeps what finished: those cells as a full study has them, the others empty.
  void cancelKeepsTheFinishedCells() {
    const StudyConfig c = config("forward-90", TerminalDesign::Region, {"alpha=2:6:6"});
    const std::vector<CellResult> full = Study(c, 1).run();
    for (int threads : {1, 2}) {
      Study st(c, threads);
      std::vector<StudyProgress> progress;
      const std::vector<CellResult> part = st.run([&](const CellResult&, const StudyProgress& p) {
        progress.push_back(p);
        if (p.done == 2) st.cancel();
      });
      QCOMPARE(int(part.size()), c.cells());
      int done = 0;
      for (std::size_t i = 0; i < part.size(); ++i) {
        if (!part[i].done) {
          QVERIFY(part[i].lanes.empty());
          continue;
        }
        ++done;
        compareCells(part[i], full[i]);
      }
      QVERIFY2(done >= 2 && done < c.cells(), qPrintable(QString::number(done)));
      QCOMPARE(progress.front().total, c.cells());
      QCOMPARE(progress.front().done, 1);
      QVERIFY(progress.back().etaS > 0.0);
      // An estimate from the first finished cell on, carried on by a clock between cells.
      QVERIFY(progress.front().estimated());
      const StudyProgress& p = progress.back();
      QCOMPARE(*p.remainingAt(p.elapsedS), p.etaS);
      QVERIFY(*p.remainingAt(p.elapsedS + 0.5 * p.etaS) < p.etaS);
      QCOMPARE(*p.remainingAt(p.elapsedS + 2 * p.etaS), 0.0);
    }
    // A cancel from another thread stops the running cells at their next step.
    StudyConfig longRuns = c;
    longRuns.base.scenario.duration = 3600.0;
    Study st(longRuns, 2);
    std::thread canceller([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      st.cancel();
    });
    QElapsedTimer timer;
    timer.start();
    const std::vector<CellResult> none = st.run();
    canceller.join();
    QVERIFY2(timer.elapsed() < 60000, "a cancelled study returns without finishing its cells");
    for (const CellResult& r : none) QVERIFY(!r.done);
  }

  // Before any cell finished there is no basis for an estimate: none is given.
  void noEstimateBeforeTheFirstCell() {
    StudyProgress p;
    p.total = 42;
    p.elapsedS = 15.0;
    QVERIFY(!p.estimated());
    QVERIFY(!p.remainingAt(15.0));
  }

  // The equality design parks every cell to within rounding of the goal (1e-10 mm): the map
  // of y_e is constant within the solver's tolerance, not bands of noise; the region design's
  // stall is no noise and is not called constant.
  void equalityMapIsConstantWithinTolerance() {
    const StudyConfig c = config("forward-90", TerminalDesign::Equality, {"q22=log:0.5:20:3", "alpha=1:30:3"});
    const std::vector<CellResult> cells = Study(c).run();
    const MetricInfo& ye = *findMetric("ye_mm");
    const MetricSpread s = spreadOf(c, cells, ye, 0);
    QCOMPARE(s.cells, 9);
    QCOMPARE(s.total, 9);
    QVERIFY2(s.hi > s.lo, "the cells differ, by rounding");  // else the test shows nothing
    QCOMPARE(s.floor, noiseFloor(ye, c.base.solver.tolerance, std::max(std::abs(s.lo), std::abs(s.hi))));
    QVERIFY(s.floor >= 1000.0 * c.base.solver.tolerance);
    QVERIFY(s.constant());
    const QString text = QString::fromStdString(constantText(s, ye));
    QVERIFY2(text.startsWith("ye_mm: constant within 0.001 mm, the solver's tolerance (all 9 cells "),
             qPrintable(text));
    QVERIFY2(text.endsWith(QString::fromStdString(" to " + shortNumber(s.hi) + " mm)")), qPrintable(text));
    QCOMPARE(QString::fromStdString(spreadText(s, ye)), text);
    const json::Ordered j = toJson(s);
    QCOMPARE(j.at("constant").get<bool>(), true);
    QCOMPARE(j.at("cells").get<int>(), 9);
    // Exact metrics have no floor beyond rounding: 0 failures everywhere is "the same".
    const MetricSpread f = spreadOf(c, cells, *findMetric("failures"), 0);
    QVERIFY(f.constant());
    QCOMPARE(QString::fromStdString(constantText(f, *findMetric("failures"))),
             QString("failures: the same in all 9 cells (0 steps)"));

    StudyConfig region = c;
    region.base.scenario.design = TerminalDesign::Region;
    region.axes = {parseAxis("q22=0.5,20")};
    const MetricSpread r = spreadOf(region, Study(region).run(), ye, 0);
    QCOMPARE(r.cells, 2);
    QVERIFY2(!r.constant(), qPrintable(QString::fromStdString(spreadText(r, ye))));
    QVERIFY(constantText(r, ye).empty());
    QVERIFY(QString::fromStdString(spreadText(r, ye)).contains(" over 2 cells"));
  }

  void shortNumbersHaveNoPaddedExponent() {
    QCOMPARE(QString::fromStdString(shortNumber(1e-6)), QString("1e-6"));
    QCOMPARE(QString::fromStdString(shortNumber(1.4e-10)), QString("1.4e-10"));
    QCOMPARE(QString::fromStdString(shortNumber(0.001)), QString("0.001"));
    QCOMPARE(QString::fromStdString(shortNumber(63.2)), QString("63"));
    QCOMPARE(QString::fromStdString(shortNumber(351.7)), QString("350"));
    QCOMPARE(QString::fromStdString(shortNumber(-2.5e7)), QString("-2.5e7"));
  }

  // Ticks at round values wherever they fall between the cells; headings in pi or degrees.
  void ticksAtRoundValues() {
    const auto labels = [](const std::vector<AxisTick>& t) {
      QStringList out;
      for (const AxisTick& a : t) out << QString::fromStdString(a.label);
      return out;
    };
    const StudyAxis q22 = parseAxis("q22=log:0.5:20:8");
    const std::vector<AxisTick> logTicks = axisTicks(q22, 8);
    QCOMPARE(labels(logTicks), (QStringList{"0.5", "1", "2", "5", "10", "20"}));
    for (const AxisTick& t : logTicks) QCOMPARE(q22.valueAt(t.index), QString::fromStdString(t.label).toDouble());
    QCOMPARE(labels(axisTicks(parseAxis("alpha=1:30:8"), 8)), (QStringList{"5", "10", "15", "20", "25", "30"}));
    QCOMPARE(labels(axisTicks(parseAxis("alpha=1:30:8"), 3)), (QStringList{"10", "20", "30"}));
    QCOMPARE(labels(axisTicks(parseAxis("N=20:40:21"), 8)), (QStringList{"20", "25", "30", "35", "40"}));
    QCOMPARE(labels(axisTicks(parseAxis("q22=log:0.01:1000:6"), 4)), (QStringList{"0.01", "1", "100"}));
    // A short list: the user's own values, each at its cell.
    const std::vector<AxisTick> list = axisTicks(parseAxis("N=10,15,20,25,30,40"), 8);
    QCOMPARE(labels(list), (QStringList{"10", "15", "20", "25", "30", "40"}));
    QCOMPARE(list[5].index, 5.0);
    const QString pi = QString::fromUtf8("\u03c0"), minus = QString::fromUtf8("\u2212");
    // Headings in fractions of pi (the feasible-horizon preset's theta_r).
    const std::vector<AxisTick> heading = axisTicks(parseAxis("theta_r=0:4.71238898038469:7"), 8);
    QCOMPARE(labels(heading), (QStringList{"0", pi + "/4", pi + "/2", "3" + pi + "/4", pi, "5" + pi + "/4",
                                           "3" + pi + "/2"}));
    QCOMPARE(heading[2].index, 2.0);
    QCOMPARE(labels(axisTicks(parseAxis("start_theta=-3.14159265358979:3.14159265358979:9"), 5)),
             (QStringList{minus + pi, minus + pi + "/2", "0", pi + "/2", pi}));
    // A span narrower than pi/12: round degrees.
    const QStringList narrow = labels(axisTicks(parseAxis("theta_r=1.5:1.6:5"), 8));
    QCOMPARE(narrow, (QStringList{"86\u00b0", "87\u00b0", "88\u00b0", "89\u00b0", "90\u00b0", "91\u00b0"}));
    QCOMPARE(QString::fromStdString(valueText(study::param("theta_r"), 1.5707963267948966)), pi + "/2");
    QCOMPARE(QString::fromStdString(valueText(study::param("q22"), 0.84974)), QString("0.8497"));
  }

  void csvHasOneRowPerPointAndDesign() {
    StudyConfig c = config("forward-90", TerminalDesign::Region, {"alpha=3,5", "N=20,30"});
    c.compare = true;
    std::vector<CellResult> cells(4);
    // Two finished cells and two not run: the table holds the finished ones only.
    const std::vector<CellResult> all = Study(c).run();
    cells = all;
    cells[1].done = false;
    cells[2].done = false;
    std::ostringstream os;
    writeCsv(os, c, cells);
    const QStringList lines = QString::fromStdString(os.str()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 1 + 2 * 2);
    QVERIFY(lines[0].startsWith("alpha,N,design,end,error,steps,e_mm,"));
    QVERIFY(lines[1].startsWith("3,20,equality,completed,,100,"));
    QVERIFY(lines[2].startsWith("3,20,region,"));
    QCOMPARE(lines[1].count(','), lines[0].count(','));
    // JSON: the finished cells only, members in the order written (a saved file reads naturally).
    const json::Ordered j = toJson(c, cells);
    QCOMPARE(j.at("cells_done").get<int>(), 2);
    QCOMPARE(j.at("cells_total").get<int>(), 4);
    QCOMPARE(j.at("cells").size(), std::size_t(2));
    std::vector<std::string> keys;
    for (const auto& [k, v] : j.items()) keys.push_back(k);
    QCOMPARE(keys, (std::vector<std::string>{"scenario", "simulator", "solver", "axes", "cells_total",
                                             "cells_done", "cells"}));
    const json::Ordered& first = j.at("cells")[0];
    QCOMPARE(first.at("alpha").get<double>(), 3.0);
    QCOMPARE(first.at("N").get<double>(), 20.0);
    QVERIFY(first.at("designs").contains("region"));
    QVERIFY(first.at("designs").at("equality").contains("c17b_holds"));
  }
};

QTEST_GUILESS_MAIN(TestStudy)
#include "test_study.moc"
