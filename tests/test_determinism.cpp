// The same run gives the same control on every machine: unless a run keeps a real-time
// schedule (a robot, `run --paced`) or the user sets a time limit, no solve is cut short by
// the clock, so a loaded machine changes the measured times and nothing else. Checked beside
// a CPU hog that keeps both cores busy, on both solvers and both designs, and at dt = 6 ms,
// where a limit of 80 % of dt cut Ipopt's solves short in 95 of 250 steps.
#include <QtTest>

#include <atomic>
#include <sstream>
#include <thread>

#include "core/experiment/csv_log.hpp"
#include "core/experiment/run_verdict.hpp"
#include "core/experiment/runner.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/simulation/simulator.hpp"

using namespace wmr;

namespace {

// Threads that spin until destroyed: as many as the machine has cores, and at least two.
class CpuHog {
 public:
  CpuHog() {
    const unsigned n = std::max(2u, std::thread::hardware_concurrency());
    for (unsigned i = 0; i < n; ++i)
      threads_.emplace_back([this] {
        volatile double x = 1.0;
        while (!stop_.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
      });
  }
  ~CpuHog() {
    stop_ = true;
    for (std::thread& t : threads_) t.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

// The run's log with the measured times (solve_ms) emptied: every other column must agree.
std::vector<std::string> logWithoutTimes(const std::vector<StepRecord>& records) {
  std::ostringstream os;
  writeCsvLog(os, records, {});
  std::vector<std::string> lines;
  std::istringstream in(os.str());
  const auto& cols = csvColumns();
  const std::size_t timeCol =
      std::size_t(std::find(cols.begin(), cols.end(), "solve_ms") - cols.begin());
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream row(line);
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    if (cells.size() > timeCol) cells[timeCol].clear();
    std::string joined;
    for (const std::string& c : cells) joined += c + ",";
    lines.push_back(joined);
  }
  return lines;
}

struct Result {
  std::vector<std::string> log;
  RunOutcome outcome;
};

Result run(const Scenario& s, const SolverSettings& o) {
  Simulator sim;
  ClosedLoopRunner runner(RunSettings{.scenario = s, .solver = o}, sim);
  Result r;
  r.outcome = runner.run();
  r.log = logWithoutTimes(runner.records());
  return r;
}

int differingRows(const Result& a, const Result& b) {
  int n = 0;
  for (std::size_t i = 0; i < std::max(a.log.size(), b.log.size()); ++i)
    n += i >= a.log.size() || i >= b.log.size() || a.log[i] != b.log[i] ? 1 : 0;
  return n;
}

Scenario scenario(const std::string& name, TerminalDesign d, double dt = 0.0, int steps = 0) {
  Scenario s = *findScenario(name);
  s.design = d;
  if (dt > 0.0) s.dt = dt;
  if (steps > 0) s.duration = steps * s.dt;
  return s;
}

}  // namespace

class TestDeterminism : public QObject {
  Q_OBJECT
 private slots:
  void defaultLimitIsIterationsUnlessRealTime() {
    SolverSettings o;
    QVERIFY(!o.dependsOnMachine());
    QCOMPARE(o.wallClockLimit(0.2), SolverSettings::kLongestTimeLimit);
    o.realTime = true;  // a robot, --paced
    QVERIFY(o.dependsOnMachine());
    QCOMPARE(o.wallClockLimit(0.2), 0.8 * 0.2);
    o.realTime = false;
    o.timeLimit = 0.05;  // set by the user
    QVERIFY(o.dependsOnMachine());
    QCOMPARE(o.wallClockLimit(0.2), 0.05);
  }

  void sameLogBesideACpuHog_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("design");
    QTest::addColumn<QString>("solver");
    QTest::addColumn<double>("dt");
    QTest::addColumn<int>("steps");
    // dt = 6 ms: 80 % of it is less than many of Ipopt's solves of the eight take.
    QTest::newRow("eight/region/ipopt/dt6ms") << "eight" << TerminalDesign::Region.index() << "ipopt" << 0.006 << 250;
    QTest::newRow("eight/region/riccati/dt6ms") << "eight" << TerminalDesign::Region.index() << "riccati" << 0.006 << 250;
    QTest::newRow("circle/region/ipopt") << "circle" << TerminalDesign::Region.index() << "ipopt" << 0.0 << 60;
    QTest::newRow("parallel-270/region/riccati") << "parallel-270" << TerminalDesign::Region.index() << "riccati" << 0.0 << 0;
    QTest::newRow("forward-90/equality/ipopt") << "forward-90" << TerminalDesign::Equality.index() << "ipopt" << 0.0 << 0;
  }
  void sameLogBesideACpuHog() {
    QFETCH(QString, name);
    QFETCH(int, design);
    QFETCH(QString, solver);
    QFETCH(double, dt);
    QFETCH(int, steps);
    const Scenario s = scenario(name.toStdString(), TerminalDesign::at(design), dt, steps);
    SolverSettings o;  // as `run` without --paced, and the app on the simulator
    o.solver = *solverKind(solver.toStdString());
    QVERIFY(!o.dependsOnMachine());
    const Result quiet = run(s, o);
    Result loaded;
    {
      CpuHog hog;
      loaded = run(s, o);
    }
    const Result again = run(s, o);
    QCOMPARE(int(quiet.log.size()), s.steps() + 1);  // the header and a row per step
    QCOMPARE(differingRows(quiet, loaded), 0);
    QCOMPARE(differingRows(quiet, again), 0);
    QCOMPARE(describeOutcome(quiet.outcome), describeOutcome(loaded.outcome));
    QCOMPARE(quiet.outcome.failedSolves, loaded.outcome.failedSolves);
  }
};

QTEST_GUILESS_MAIN(TestDeterminism)
#include "test_determinism.moc"
