// The loop's handling of a link on the embedded simulator, where nothing depends on the
// clock: the prediction through the delay (docs/theory.md, "Prediction through the delay")
// lands on the pose the plant then reports, the rounding of commands as the robot rounds
// them, and runs with the link's handling asked for but with nothing to act on (the ideal
// simulator, delay 0) identical to runs without it.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/experiment/csv_log.hpp"
#include "core/experiment/delay_prediction.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/runner.hpp"
#include "core/model/angle.hpp"
#include "core/model/unicycle.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/simulation/simulator.hpp"
#include "tests/untimed.hpp"

using namespace wmr;
using wmr::testing::untimedRun;

namespace {

struct Run {
  RunOutcome out;
  std::vector<StepRecord> records;
  double delay = 0.0;
};

Run runOn(const std::string& name, TerminalDesign d, SimulatorOptions so, LinkOptions link,
          double duration = 0.0) {
  Scenario s = *findScenario(name);
  s.design = d;
  if (duration > 0.0) s.duration = duration;
  Simulator sim(so);
  RunOptions o;
  o.link = link;
  ClosedLoopRunner runner(untimedRun(s), sim, o);
  Run r;
  r.out = runner.run();
  r.records = runner.records();
  r.delay = runner.predictionDelay();
  return r;
}

std::string logOf(const std::vector<StepRecord>& records) {
  std::ostringstream os;
  writeCsvLog(os, records);
  std::string text = os.str();
  // solve_ms is the one measured column: blank it in every row.
  std::istringstream in(text);
  std::string out, line;
  const auto& cols = csvColumns();
  const std::size_t at = std::size_t(std::find(cols.begin(), cols.end(), "solve_ms") - cols.begin());
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string c;
    std::istringstream row(line);
    while (std::getline(row, c, ',')) cells.push_back(c);
    if (cells.size() > at) cells[at].clear();
    for (const auto& x : cells) out += x + ",";
    out += "\n";
  }
  return out;
}

double maxErrorAfter(const std::vector<StepRecord>& records, double t0) {
  double e = 0.0;
  for (const StepRecord& r : records)
    if (r.t >= t0) e = std::max(e, r.xe.head<2>().norm());
  return e;
}

}  // namespace

class TestLinkPrediction : public QObject {
  Q_OBJECT
 private slots:
  // The buffer's arcs: a command sent at t_j acts from t_j + D; before the first, none.
  void bufferCarriesThePoseOverTheCommandsInEffect() {
    CommandBuffer b(0.3);
    b.sent(0.0, Control(0.5, 0.0));
    b.sent(0.2, Control(0.0, 1.0));
    const State x0(1.0, 2.0, 0.0);
    // Over [0, 0.3) nothing acts, then v = 0.5 until 0.5, then the turn until 0.6.
    const State x = b.predict(x0, 0.0, 0.6);
    const State want = exactUnicycle(exactUnicycle(x0, Control(0.5, 0.0), 0.2), Control(0.0, 1.0), 0.1);
    QVERIFY2((x - want).norm() < 1e-12, qPrintable(QString("%1 %2 %3").arg(x(0)).arg(x(1)).arg(x(2))));
    QCOMPARE(b.inEffect(0.29)(0), 0.0);
    QCOMPARE(b.inEffect(0.31)(0), 0.5);
    QCOMPARE(b.inEffect(0.55)(1), 1.0);
  }

  // (4): whole mm/s and deg/s, the nearest inside (21), never outside, whatever comes in.
  void roundingStaysInsideTheBounds() {
    const InputBounds b;  // v in [-0.25, 0.6], omega in [-0.7, 0.7]
    const Control r = roundedAsRobot(Control(0.30049, -0.24993), b);
    QCOMPARE(std::lround(r(0) * 1000.0), 300L);
    QCOMPARE(std::lround(radToDeg(r(1))), -14L);
    QVERIFY(std::abs(r(1) - degToRad(-14.0)) < 1e-12);
    const Control top = roundedAsRobot(Control(0.6, 0.7), b);
    QVERIFY(b.contains(top, 0.0));
    QCOMPARE(std::lround(radToDeg(top(1))), 40L);  // 40 deg/s = 0.698 rad/s, never 41
    const Control nan = roundedAsRobot(Control(std::nan(""), INFINITY), b);
    QVERIFY(nan.allFinite() && b.contains(nan, 0.0));
  }

  // The simulator's one-step delay is dt: the predicted state of step k is exactly where the
  // plant reports the robot at step k + 1 (exact arcs on both sides).
  void predictionLandsOnTheDelayedPlant() {
    SimulatorOptions delayed;
    delayed.actuationDelay = true;
    LinkOptions link;
    link.delay = -1.0;  // the plant's own: dt
    const Run on = runOn("circle", TerminalDesign::Region, delayed, link);
    QCOMPARE(on.delay, 0.2);
    QVERIFY(on.records.size() > 100);
    for (std::size_t k = 0; k + 1 < on.records.size(); ++k) {
      const double d = (on.records[k].predicted - on.records[k + 1].x).norm();
      QVERIFY2(d < 1e-9, qPrintable(QString("step %1: %2 m").arg(k).arg(d)));
    }
  }

  // On parking the reference does not move, so the prediction undoes the one-step delay
  // exactly: the delayed plant with the prediction is the ideal plant one step later, and
  // its controls are the ideal run's (without the prediction the delay changes them).
  void predictionUndoesTheDelayOnParking_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<int>("design");
    QTest::newRow("forward-90 equality") << "forward-90" << TerminalDesign::Equality.index();
    QTest::newRow("parallel-0 region") << "parallel-0" << TerminalDesign::Region.index();
  }
  void predictionUndoesTheDelayOnParking() {
    QFETCH(QString, scenario);
    QFETCH(int, design);
    const std::string name = scenario.toStdString();
    const auto d = TerminalDesign::at(design);
    SimulatorOptions delayed;
    delayed.actuationDelay = true;
    LinkOptions link;
    link.delay = -1.0;
    const Run ideal = runOn(name, d, {}, {});
    const Run on = runOn(name, d, delayed, link);
    const Run off = runOn(name, d, delayed, {});
    QCOMPARE(on.records.size(), ideal.records.size());
    double worst = 0.0, offWorst = 0.0;
    for (std::size_t k = 0; k + 1 < on.records.size(); ++k) {
      worst = std::max(worst, (on.records[k].u - ideal.records[k].u).norm());
      worst = std::max(worst, (on.records[k + 1].x - ideal.records[k].x).norm());
      offWorst = std::max(offWorst, (off.records[k].u - ideal.records[k].u).norm());
    }
    qInfo("%s: predicted vs ideal %.3g, not predicted vs ideal %.3g", qPrintable(scenario), worst, offWorst);
    QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst)));
    QVERIFY2(offWorst > 1e-3, qPrintable(QString::number(offWorst)));
  }

  // Nothing to act on: the ideal simulator reports poses of age 0 and its default delay is
  // 0, so asking for the age, the plant's delay or an explicit 0 changes no cell of the log.
  void idealSimulatorRunsStayIdentical_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<int>("design");
    QTest::newRow("circle equality") << "circle" << TerminalDesign::Equality.index();
    QTest::newRow("eight region") << "eight" << TerminalDesign::Region.index();
    QTest::newRow("forward-90 region") << "forward-90" << TerminalDesign::Region.index();
  }
  void idealSimulatorRunsStayIdentical() {
    QFETCH(QString, scenario);
    QFETCH(int, design);
    const auto d = TerminalDesign::at(design);
    const std::string plain = logOf(runOn(scenario.toStdString(), d, {}, {}, 12.0).records);
    LinkOptions asked;
    asked.poseAge = true;
    asked.delay = -1.0;
    const Run r = runOn(scenario.toStdString(), d, {}, asked, 12.0);
    QCOMPARE(r.delay, 0.0);
    QVERIFY(plain == logOf(r.records));
    for (const StepRecord& rec : r.records) {
      QCOMPARE(rec.poseAge, 0.0);
      QVERIFY(rec.predicted == rec.x);
    }
  }

  // (4) on: every control recorded is what the robot executes, whole units inside (21).
  void roundedCommandsAreRecorded() {
    LinkOptions link;
    link.roundCommands = true;
    const Scenario s = *findScenario("eight");
    const Run r = runOn("eight", TerminalDesign::Equality, {}, link, 10.0);
    QCOMPARE(int(r.out.end), int(RunEnd::Completed));
    for (const StepRecord& rec : r.records) {
      QVERIFY(s.bounds.contains(rec.u, 0.0));
      QVERIFY(std::abs(rec.u(0) * 1000.0 - std::round(rec.u(0) * 1000.0)) < 1e-9);
      QVERIFY(std::abs(radToDeg(rec.u(1)) - std::round(radToDeg(rec.u(1)))) < 1e-9);
    }
  }

  // The log keeps the pose's age and the period; a log without those columns still loads.
  void logKeepsTheTiming() {
    StepRecord r;
    r.x = State(1, 2, 3);
    r.xe = ErrorState::Zero();
    r.u = Control::Zero();
    r.poseAge = 0.0375;
    r.period = 0.10072;
    // A failed step: no cost, plan or terminal cells to fill in.
    r.solve.status = SolveStatus::IterationLimit;
    r.solve.fallback = StepResult::Fallback::Stop;
    std::ostringstream os;
    writeCsvLog(os, {r});
    std::istringstream in(os.str());
    const CsvLog back = readCsvLog(in);
    QCOMPARE(back.records.size(), std::size_t(1));
    QCOMPARE(back.records[0].poseAge, 0.0375);
    QCOMPARE(back.records[0].period, 0.10072);
    // Without the two columns (a log of an older version).
    std::string text = os.str();
    std::istringstream lines(text);
    std::string older, line;
    while (std::getline(lines, line)) {
      if (!line.empty() && line[0] != '#') {
        for (int i = 0; i < 2; ++i) line = line.substr(0, line.rfind(','));
      }
      older += line + "\n";
    }
    std::istringstream oldIn(older);
    const CsvLog o = readCsvLog(oldIn);
    QCOMPARE(o.records.size(), std::size_t(1));
    QCOMPARE(o.records[0].poseAge, 0.0);
  }
};

QTEST_APPLESS_MAIN(TestLinkPrediction)
#include "test_link_prediction.moc"
