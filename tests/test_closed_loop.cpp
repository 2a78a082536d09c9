// The paper's experiments in closed loop on the ideal simulator: every parking case and
// both tracking cases, under each stabilizing design (Table I and section V, docs/reproduction.md).
#include <QtTest>

#include <QFile>
#include <QTemporaryDir>

#include <limits>

#include "core/experiment/csv_log.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/runner.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/simulation/simulator.hpp"
#include "tests/untimed.hpp"

using namespace wmr;
using wmr::testing::untimedRun;

namespace {

struct Run {
  RunOutcome out;
  RunMetrics m;
  std::vector<StepRecord> records;
};

Run runScenario(const std::string& name, TerminalDesign d) {
  Scenario s = *findScenario(name);
  s.design = d;
  Simulator sim;
  ClosedLoopRunner runner(untimedRun(s), sim);
  Run r;
  r.out = runner.run();
  r.records = runner.records();
  r.m = computeMetrics(s, r.records, r.out);
  return r;
}

void addParkingRows() {
  QTest::addColumn<QString>("scenario");
  for (const auto& s : paperScenarios())
    if (s.reference.kind == ReferenceKind::Parking) QTest::newRow(s.name.c_str()) << QString::fromStdString(s.name);
}

// A controller that breaks its promise: its plans leave (21) in turn upward, downward and
// as NaN, so that the runner's own clamp is what stands between them and the plant.
class LawlessController final : public Controller {
 public:
  StepResult solve(const State&, double, const Reference&) override {
    StepResult r;
    r.status = SolveStatus::Solved;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    switch (k_++ % 3) {
      case 0: r.u = Control(5.0, -9.0); break;
      case 1: r.u = Control(-3.0, 2.0); break;
      default: r.u = Control(nan, 0.3); break;
    }
    return r;
  }
  void reset() override { k_ = 0; }
  std::string describe() const override { return "a controller whose plans leave (21)"; }

 private:
  int k_ = 0;
};

}  // namespace

class TestClosedLoop : public QObject {
  Q_OBJECT
 private slots:
  void equalityParksExactly_data() { addParkingRows(); }
  void equalityParksExactly() {
    QFETCH(QString, scenario);
    const Run r = runScenario(scenario.toStdString(), TerminalDesign::Equality);
    QCOMPARE(int(r.out.end), int(RunEnd::Completed));
    QVERIFY2(std::abs(r.m.finalError(0)) < 1e-3 && std::abs(r.m.finalError(1)) < 1e-3,
             qPrintable(QString("x_e = (%1, %2) m").arg(r.m.finalError(0)).arg(r.m.finalError(1))));
    QVERIFY2(std::abs(r.m.finalError(2)) < 1e-3, qPrintable(QString::number(r.m.finalError(2))));
    QCOMPARE(r.m.plansOutsideBounds, 0);  // the solver kept (21) itself, before any clamp
    QCOMPARE(r.m.failures, 0);
  }

  // The region design with the paper's settings stalls short of some goals on the edge
  // of region (18): at rest, within 80 mm and 0.01 rad. The offsets are printed.
  void regionComesToRest_data() { addParkingRows(); }
  void regionComesToRest() {
    QFETCH(QString, scenario);
    const Run r = runScenario(scenario.toStdString(), TerminalDesign::Region);
    QCOMPARE(int(r.out.end), int(RunEnd::Completed));
    QVERIFY2(std::abs(r.m.finalVelocity(0)) < 1e-3 && std::abs(r.m.finalVelocity(1)) < 1e-3,
             qPrintable(QString("v = %1, omega = %2").arg(r.m.finalVelocity(0)).arg(r.m.finalVelocity(1))));
    QVERIFY2(r.m.finalPositionError < 0.080, qPrintable(QString::number(r.m.finalPositionError)));
    QVERIFY(std::abs(r.m.finalError(2)) < 0.01);
    QCOMPARE(r.m.plansOutsideBounds, 0);  // the solver kept (21) itself, before any clamp
    qInfo("%s region: final x_e = (%.1f mm, %.1f mm, %.4f rad)", qPrintable(scenario),
          r.m.finalError(0) * 1000, r.m.finalError(1) * 1000, r.m.finalError(2));
    // At the stall the plan's terminal state lies on the edge of (18): |x_eT| = |y_eT|
    // or y_eT theta_eT = 0, never strictly inside.
    const StepResult& last = r.records.back().solve;
    QVERIFY(last.terminalRegion && last.terminalRegion->insideClosed());
  }

  void trackingConverges_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<int>("design");
    for (const char* s : {"circle", "eight"}) {
      QTest::newRow((std::string(s) + "/equality").c_str()) << s << TerminalDesign::Equality.index();
      QTest::newRow((std::string(s) + "/region").c_str()) << s << TerminalDesign::Region.index();
    }
  }
  void trackingConverges() {
    QFETCH(QString, scenario);
    QFETCH(int, design);
    const Run r = runScenario(scenario.toStdString(), TerminalDesign::at(design));
    QCOMPARE(int(r.out.end), int(RunEnd::Completed));
    QVERIFY(r.m.tracking);
    QVERIFY2(r.m.settlingTime > 0.0 && r.m.settlingTime < 0.5 * r.out.finalTime,
             qPrintable(QString::number(r.m.settlingTime)));
    QVERIFY2(r.m.positionBand < 0.005, qPrintable(QString::number(r.m.positionBand)));
    QVERIFY2(r.m.orientationBand < 0.02, qPrintable(QString::number(r.m.orientationBand)));
    QCOMPARE(r.m.plansOutsideBounds, 0);  // the solver kept (21) itself, before any clamp
    qInfo("%s: settles at %.1f s, then within %.1f mm and %.4f rad", qPrintable(scenario),
          r.m.settlingTime, r.m.positionBand * 1000, r.m.orientationBand);
  }

  // The robot's unmodelled effects (the paper blames its oscillations on them): the loop
  // stays stable and inside (21) with acceleration limits and noise on.
  void robustToAccelerationLimitsAndNoise_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<int>("design");
    for (const char* s : {"forward-90", "parallel-0", "eight"})
      for (const TerminalDesign d : {TerminalDesign::Equality, TerminalDesign::Region})
        QTest::newRow((std::string(s) + "/" + std::string(toString(d))).c_str()) << s << d.index();
  }
  void robustToAccelerationLimitsAndNoise() {
    QFETCH(QString, scenario);
    QFETCH(int, design);
    Scenario s = *findScenario(scenario.toStdString());
    s.design = TerminalDesign::at(design);
    SimulatorOptions o;
    o.accelerationLimits = true;
    o.noise = true;
    o.seed = 7;
    Simulator sim(o);
    ClosedLoopRunner runner(untimedRun(s), sim);
    const RunOutcome out = runner.run();
    const RunMetrics m = computeMetrics(s, runner.records(), out);
    QCOMPARE(int(out.end), int(RunEnd::Completed));
    QCOMPARE(m.plansOutsideBounds, 0);  // the solver kept (21) itself, before any clamp
    // Stable: the error at the end is a small fraction of the initial one.
    const double e0 = std::hypot(runner.records().front().xe(0), runner.records().front().xe(1));
    QVERIFY2(m.finalPositionError < 0.1 * e0, qPrintable(QString::number(m.finalPositionError)));
    qInfo("%s: final |e| = %.1f mm with acceleration limits and noise", qPrintable(QTest::currentDataTag()),
          m.finalPositionError * 1000);
  }

  // The CSV log reads back, and gamma recomputed from it equals the reported one.
  // Random starts from which every cold Ipopt solve failed, so that the robot, at rest,
  // failed the same way at every step (found on 2026-12-16, seed 1, by the benchmark that the
  // `robustness` verb replaced): a cold start that fails now tries the next (the seeded
  // start, the roll-out), and the loops park.
  void coldStartsThatFailTryTheNext_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<double>("x0");
    QTest::addColumn<double>("y0");
    QTest::addColumn<double>("theta0");
    QTest::newRow("equality, forward-90, (3.74, 0.33, -0.51)")
        << "forward-90" << 3.7379118170389019 << 0.32980204396037793 << -0.51102070134310917;
    QTest::newRow("equality, parallel-0, (-1.39, 4.73, -2.70)")
        << "parallel-0" << -1.3898338011227613 << 4.7251986158942074 << -2.7006057701540813;
  }
  void coldStartsThatFailTryTheNext() {
    QFETCH(QString, scenario);
    QFETCH(double, x0);
    QFETCH(double, y0);
    QFETCH(double, theta0);
    Scenario s = *findScenario(scenario.toStdString());
    s.design = TerminalDesign::Equality;
    s.start = Pose{x0, y0, theta0};
    Simulator sim;
    ClosedLoopRunner runner(untimedRun(s), sim);
    const RunOutcome out = runner.run();
    const RunMetrics m = computeMetrics(s, runner.records(), out);
    QCOMPARE(m.failures, 0);
    QVERIFY2(m.finalPositionError < 1e-3, qPrintable(QString::number(m.finalPositionError)));
  }

  void csvLogReadsBack() {
    Scenario s = *findScenario("forward-180");
    Simulator sim;
    ClosedLoopRunner runner(untimedRun(s), sim);
    const RunOutcome out = runner.run();
    const RunMetrics m = computeMetrics(s, runner.records(), out);
    QTemporaryDir dir;
    const QString path = dir.filePath("log.csv");
    writeCsvLog(path.toStdString(), runner.records());
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QStringList lines = QString(f.readAll()).split('\n', Qt::SkipEmptyParts);
    const QStringList header = lines[0].split(',');
    QCOMPARE(header.size(), int(csvColumns().size()));
    QCOMPARE(lines.size() - 1, int(runner.records().size()));
    const int v = header.indexOf("v"), w = header.indexOf("omega"), t = header.indexOf("t");
    QVERIFY(v >= 0 && w >= 0 && t == 0);
    double gamma = 0.0;
    for (const QString& line : lines.mid(1)) {
      const QStringList f = line.split(',');
      QCOMPARE(f.size(), header.size());
      bool okV = false, okW = false;
      const double vv = f[v].toDouble(&okV), ww = f[w].toDouble(&okW);
      QVERIFY(okV && okW);
      gamma += (vv * vv + ww * ww) * s.dt;
    }
    QVERIFY2(std::abs(gamma - m.gamma) < 1e-9 * std::max(1.0, m.gamma),
             qPrintable(QString("%1 vs %2").arg(gamma).arg(m.gamma)));
  }

  // The clamp on its own: whatever a controller plans, the plant receives a finite control
  // inside (21), the record keeps the plan beside it, and the metrics count the plans.
  void runnerClampsWhatAControllerPlans() {
    Scenario s = *findScenario("forward-90");
    s.duration = 30 * s.dt;
    Simulator sim;
    std::vector<RunLane> lanes;
    lanes.emplace_back(untimedRun(s), sim, std::make_unique<LawlessController>());
    ClosedLoopRunner runner(std::move(lanes));
    const RunOutcome out = runner.run();
    QCOMPARE(out.steps, 30);
    const InputBounds& b = s.bounds;
    for (const StepRecord& r : runner.records()) {
      QVERIFY2(r.u.allFinite() && b.contains(r.u), qPrintable(QString("k = %1").arg(r.k)));
      QVERIFY(!r.solve.u.allFinite() || !b.contains(r.solve.u));
    }
    const StepRecord& up = runner.records()[0];
    QCOMPARE(up.u(0), b.v_max);
    QCOMPARE(up.u(1), b.omega_min);
    const StepRecord& down = runner.records()[1];
    QCOMPARE(down.u(0), b.v_min);
    QCOMPARE(down.u(1), b.omega_max);
    const StepRecord& nan = runner.records()[2];
    QCOMPARE(nan.u(0), 0.0);  // NaN is a stop, not a clamp to either edge
    QCOMPARE(nan.u(1), 0.3);
    const RunMetrics m = computeMetrics(s, runner.records(), out);
    QVERIFY(m.controlsInsideBounds);
    QCOMPARE(m.plansOutsideBounds, 30);
    // The simulator moved as the clamped controls say: the robot's velocity is the last one.
    QCOMPARE(sim.trueVelocity()(0), runner.records().back().u(0));
  }

  // The baseline without terminal ingredients is what the stabilizing designs improve on.
  void noTerminalBaselineRuns() {
    const Run r = runScenario("forward-0", TerminalDesign::None);
    QCOMPARE(int(r.out.end), int(RunEnd::Completed));
    QCOMPARE(r.m.plansOutsideBounds, 0);  // the solver kept (21) itself, before any clamp
    const Run eq = runScenario("forward-0", TerminalDesign::Equality);
    QVERIFY(r.m.finalPositionError > eq.m.finalPositionError);
  }
};

QTEST_GUILESS_MAIN(TestClosedLoop)
#include "test_closed_loop.moc"
