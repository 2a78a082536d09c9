// Run logs (core/experiment/csv_log, run_metadata; docs/log-format.md): a run written with
// its metadata reads back field for field, metadata included, and malformed logs are refused
// with the line and the reason.
#include <QtTest>

#include <QTemporaryDir>
#include <algorithm>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/experiment/csv_log.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/run_metadata.hpp"
#include "core/experiment/runner.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/settings/scenario_io.hpp"
#include "core/scenario/scenario_label.hpp"
#include "core/simulation/simulator.hpp"
#include "tests/untimed.hpp"

using namespace wmr;

namespace {

struct Recorded {
  Scenario scenario;
  SolverSettings solver;
  SimulatorOptions sim;
  std::vector<StepRecord> records;
  RunOutcome outcome;
};

// A short run with every simulator effect on, so that no field is a default by accident.
Recorded record(TerminalDesign d) {
  Recorded r;
  r.scenario = *findScenario("forward-90");
  r.scenario.design = d;
  r.scenario.duration = 3.0;
  r.sim.noise = r.sim.actuationDelay = r.sim.accelerationLimits = r.sim.slip = r.sim.quantization = true;
  r.sim.seed = 7;
  r.sim.substeps = 13;
  RunSettings settings = testing::untimedRun(r.scenario);
  settings.solver.tolerance = 2.5e-7;
  settings.solver.maxIterations = 77;
  settings.simulator = r.sim;
  r.solver = settings.solver;
  Simulator plant(r.sim);
  ClosedLoopRunner runner(settings, plant);
  r.outcome = runner.run();
  r.records = runner.records();
  return r;
}

RunDescription describe(const Recorded& r) {
  RunDescription d;
  d.app = "test";
  d.version = "9.8.7";
  d.settings.scenario = r.scenario;
  d.settings.solver = r.solver;
  d.settings.substeps = 3;
  d.settings.simulator = r.sim;
  d.plant = "simulator (test)";
  d.outcome = r.outcome;
  return d;
}

std::string write(const std::vector<StepRecord>& recs, const CsvMetadata& m) {
  std::ostringstream os;
  writeCsvLog(os, recs, m);
  return os.str();
}

CsvLog read(const std::string& text) {
  std::istringstream is(text);
  return readCsvLog(is, "log.csv");
}

// Every field a log row holds.
void compareRecords(const std::vector<StepRecord>& a, const std::vector<StepRecord>& b) {
  QCOMPARE(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const StepRecord &x = a[i], &y = b[i];
    QCOMPARE(y.k, x.k);
    QCOMPARE(y.t, x.t);
    QVERIFY(y.x == x.x);
    QCOMPARE(y.ref.x, x.ref.x);
    QCOMPARE(y.ref.y, x.ref.y);
    QCOMPARE(y.ref.theta, x.ref.theta);
    QCOMPARE(y.ref.v, x.ref.v);
    QCOMPARE(y.ref.omega, x.ref.omega);
    QVERIFY(y.xe == x.xe);
    QVERIFY(y.u == x.u);
    QVERIFY(y.solve.cost == x.solve.cost);
    QCOMPARE(y.solve.iterations, x.solve.iterations);
    QCOMPARE(y.solve.solveMs, x.solve.solveMs);
    QVERIFY(y.solve.status == x.solve.status);
    QVERIFY(y.solve.fallback == x.solve.fallback);
    QCOMPARE(y.solve.constraintViolation, x.solve.constraintViolation);
    if (x.solve.failed()) {  // no plan, no cost, no terminal state, in the log and back
      QVERIFY(!y.solve.cost && !y.solve.terminalRegion && y.solve.predictedErrors.empty());
      continue;
    }
    QCOMPARE(y.solve.predictedErrors.size(), std::size_t(1));
    QVERIFY(y.solve.predictedErrors.back() == x.solve.predictedErrors.back());
    QVERIFY(y.solve.terminalRegion && x.solve.terminalRegion);
    QCOMPARE(y.solve.terminalRegion->insideClosed(), x.solve.terminalRegion->insideClosed());
    QCOMPARE(y.solve.predictedStates.size(), x.solve.predictedStates.size());
    for (std::size_t j = 0; j < x.solve.predictedStates.size(); ++j)
      QVERIFY(y.solve.predictedStates[j] == x.solve.predictedStates[j]);
  }
}

}  // namespace

class TestCsvLog : public QObject {
  Q_OBJECT
 private slots:
  void roundTripOfRecordsAndMetadata_data() {
    QTest::addColumn<int>("design");
    QTest::newRow("equality") << TerminalDesign::Equality.index();
    QTest::newRow("region") << TerminalDesign::Region.index();
  }
  void roundTripOfRecordsAndMetadata() {
    QFETCH(int, design);
    const Recorded r = record(TerminalDesign::at(design));
    QVERIFY(r.records.size() == 10);
    const CsvMetadata meta = runMetadata(describe(r), "2026-12-16T09:00:00Z");
    QTemporaryDir dir;
    const std::string path = dir.filePath("run.csv").toStdString();
    writeCsvLog(path, r.records, meta);
    const CsvLog log = readCsvLog(path);
    QVERIFY(log.metadata == meta);
    compareRecords(r.records, log.records);
    // Written again, the log is the same bytes.
    std::ifstream in(path);
    std::stringstream original;
    original << in.rdbuf();
    QCOMPARE(write(log.records, log.metadata), original.str());

    const LoggedRun info = describeLog(log, path);
    QCOMPARE(info.description.app, std::string("test"));
    QCOMPARE(info.description.version, std::string("9.8.7"));
    QCOMPARE(info.date, std::string("2026-12-16T09:00:00Z"));
    QCOMPARE(info.description.plant, std::string("simulator (test)"));
    QVERIFY(info.hasScenario);
    QCOMPARE(scenarioToJson(info.settings().scenario), scenarioToJson(r.scenario));
    QVERIFY(info.settings().scenario.design == r.scenario.design);
    QCOMPARE(info.settings().substeps, 3);
    QCOMPARE(info.settings().solver.tolerance, r.solver.tolerance);
    QCOMPARE(info.settings().solver.maxIterations, r.solver.maxIterations);
    QCOMPARE(info.settings().solver.timeLimit, r.solver.timeLimit);
    QCOMPARE(info.settings().solver.warmStart, r.solver.warmStart);
    QCOMPARE(info.settings().solver.ipopt.linearSolver, r.solver.ipopt.linearSolver);
    QVERIFY(info.settings().solver.solver == r.solver.solver);
    QCOMPARE(info.ipoptOptionsFile, r.solver.ipopt.optionsFile);
    QVERIFY(info.settings().solver.ipopt.optionsFile.empty());  // named, never applied
    QVERIFY(info.description.simulated);
    const SimulatorOptions& s = info.settings().simulator;
    QCOMPARE(s.noise, r.sim.noise);
    QCOMPARE(s.noisePosition, r.sim.noisePosition);
    QCOMPARE(s.noiseHeading, r.sim.noiseHeading);
    QCOMPARE(s.actuationDelay, r.sim.actuationDelay);
    QCOMPARE(s.accelerationLimits, r.sim.accelerationLimits);
    QCOMPARE(s.maxLinearAcceleration, r.sim.maxLinearAcceleration);
    QCOMPARE(s.maxAngularAcceleration, r.sim.maxAngularAcceleration);
    QCOMPARE(s.slip, r.sim.slip);
    QCOMPARE(s.slipLinear, r.sim.slipLinear);
    QCOMPARE(s.slipAngular, r.sim.slipAngular);
    QCOMPARE(s.slipSpread, r.sim.slipSpread);
    QCOMPARE(s.quantization, r.sim.quantization);
    QCOMPARE(s.seed, r.sim.seed);
    QCOMPARE(s.substeps, r.sim.substeps);
    QVERIFY(info.description.outcome.end == r.outcome.end);
    QCOMPARE(info.description.outcome.message, r.outcome.message);
    QCOMPARE(info.description.outcome.steps, r.outcome.steps);
    QCOMPARE(info.description.outcome.finalTime, r.outcome.finalTime);
    QVERIFY(info.description.outcome.finalState == r.outcome.finalState);
    QVERIFY(info.description.outcome.finalVelocity == r.outcome.finalVelocity);
    // Table I from the log is Table I of the run.
    const RunMetrics a = computeMetrics(r.scenario, r.records, r.outcome);
    const RunMetrics b = computeMetrics(info.settings().scenario, log.records, info.description.outcome);
    QCOMPARE(b.gamma, a.gamma);
    QCOMPARE(b.finalPositionError, a.finalPositionError);
    QCOMPARE(b.failures, a.failures);
  }

  // A robot run's log names the robot and has no simulator settings.
  void robotRunHasNoSimulatorSettings() {
    const Recorded r = record(TerminalDesign::Equality);
    RunDescription d = describe(r);
    d.simulated = false;
    d.plant = "Pioneer robot 'emu' (p3at) at tcp:127.0.0.1:8101";
    const CsvLog log = read(write(r.records, runMetadata(d)));
    for (const auto& [k, v] : log.metadata.entries) QVERIFY2(k.rfind("simulator.", 0) != 0, k.c_str());
    const LoggedRun info = describeLog(log);
    QVERIFY(!info.description.simulated);
    QCOMPARE(info.description.plant, d.plant);
    compareRecords(r.records, log.records);
  }

  // Metadata lines come first and start with '#'; the body is plain CSV with one header.
  void bodyStaysPlainCsv() {
    const Recorded r = record(TerminalDesign::Equality);
    const std::string text = write(r.records, runMetadata(describe(r)));
    std::istringstream is(text);
    std::string line;
    int comments = 0, rows = 0;
    bool header = false;
    while (std::getline(is, line)) {
      if (line[0] == '#') {
        QVERIFY2(!header, "metadata after the header");
        QVERIFY(line.rfind("# ", 0) == 0 && line.find(": ") != std::string::npos);
        ++comments;
        continue;
      }
      const auto cells = std::count(line.begin(), line.end(), ',') + 1;
      QCOMPARE(std::size_t(cells), csvColumns().size());
      if (!header) {
        QVERIFY(line.rfind("t,x,y,theta,", 0) == 0);
        header = true;
      } else {
        ++rows;
      }
    }
    QVERIFY(comments >= 20);
    QCOMPARE(rows, int(r.records.size()));
    QVERIFY(text.find("# format: wmr-nmpc-log 1\n") == 0);
    QVERIFY(text.find("# scenario: forward-90\n") != std::string::npos);
    QVERIFY(text.find("# solver.max_iterations: 77\n") != std::string::npos);
  }

  // A log of the old format (no metadata, no plan columns) still loads.
  void logWithoutMetadataOrPlan() {
    const Recorded r = record(TerminalDesign::Region);
    std::string text = write(r.records, {});
    std::string old;
    std::istringstream is(text);
    std::string line;
    while (std::getline(is, line)) {
      // Cut the three plan columns.
      for (int i = 0; i < 3; ++i) line.erase(line.rfind(','));
      old += line + "\n";
    }
    const CsvLog log = read(old);
    QVERIFY(log.metadata.entries.empty());
    QCOMPARE(log.records.size(), r.records.size());
    QCOMPARE(log.records[4].t, r.records[4].t);
    QVERIFY(log.records[4].solve.predictedStates.empty());
    QCOMPARE(log.records[4].solve.predictedErrors.size(), std::size_t(1));
    const LoggedRun info = describeLog(log);
    QVERIFY(!info.hasScenario);
    QCOMPARE(info.description.outcome.steps, int(r.records.size()));
  }

  // t = k dt was written with its float noise, "t=599.8000000000001".
  void timeColumnHasNoFloatNoise_data() {
    QTest::addColumn<double>("dt");
    QTest::addColumn<int>("decimals");  // of dt
    QTest::newRow("0.2 s") << 0.2 << 1;
    QTest::newRow("0.3 s") << 0.3 << 1;
    QTest::newRow("6 ms") << 0.006 << 3;
    QTest::newRow("0.05 s") << 0.05 << 2;
  }
  void timeColumnHasNoFloatNoise() {
    QFETCH(double, dt);
    QFETCH(int, decimals);
    std::vector<StepRecord> recs(3000);
    for (int k = 0; k < int(recs.size()); ++k) {
      recs[std::size_t(k)].k = k;
      recs[std::size_t(k)].t = k * dt;  // as the runner computes it
      recs[std::size_t(k)].solve.cost = 1.0;
      recs[std::size_t(k)].solve.predictedErrors = {ErrorState::Zero()};
      recs[std::size_t(k)].solve.terminalRegion = terminalRegionMembership(ErrorState::Zero());
    }
    const std::string text = write(recs, {});
    std::istringstream is(text);
    std::string line;
    std::getline(is, line);  // the header
    int noisy = 0;
    for (int k = 0; std::getline(is, line); ++k) {
      const std::string t = line.substr(0, line.find(','));
      const auto point = t.find('.');
      if (point != std::string::npos && int(t.size() - point - 1) > decimals) ++noisy;
      if (k == 2999 && dt == 0.2) QCOMPARE(t, std::string("599.8"));
    }
    QCOMPARE(noisy, 0);
    const CsvLog log = read(text);
    QCOMPARE(log.records.size(), recs.size());
    for (std::size_t k = 0; k < recs.size(); ++k)
      QVERIFY2(std::abs(log.records[k].t - recs[k].t) <= 1e-12, qPrintable(QString::number(k)));
    // Written again, the same bytes.
    QCOMPARE(write(log.records, {}), text);
  }

  // A failed step's cost and terminal state were logged (terminal_in_region=1 for
  // an infeasible plan); they are empty cells now, and read back as absent, also from a log
  // written before that held numbers there.
  void failedStepsHaveNoCostOrTerminalState() {
    Scenario s = *findScenario("forward-90");
    s.design = TerminalDesign::Equality;
    s.N = 2;
    s.duration = 3.0;
    Simulator plant;
    ClosedLoopRunner runner(testing::untimedRun(s), plant);
    runner.run();
    const std::vector<StepRecord> recs = runner.records();
    QVERIFY(!recs.empty());
    for (const StepRecord& r : recs) QVERIFY(r.solve.failed() && !r.solve.cost && !r.solve.terminalRegion);
    std::string text = write(recs, {});
    CsvLog log = read(text);
    compareRecords(recs, log.records);
    // An older log: the failed iterate's numbers in those cells.
    std::istringstream is(text);
    std::string header, row, old;
    std::getline(is, header);
    old = header + "\n";
    while (std::getline(is, row)) {
      std::vector<std::string> cells;
      std::istringstream c(row);
      for (std::string x; std::getline(c, x, ',');) cells.push_back(x);
      cells.resize(csvColumns().size());
      for (const char* col : {"cost", "x_eT", "y_eT", "theta_eT"})
        cells[std::size_t(std::find(csvColumns().begin(), csvColumns().end(), col) - csvColumns().begin())] = "0.25";
      cells[std::size_t(std::find(csvColumns().begin(), csvColumns().end(), "terminal_in_region") - csvColumns().begin())] = "1";
      for (std::size_t i = 0; i < cells.size(); ++i) old += (i ? "," : "") + cells[i];
      old += "\n";
    }
    log = read(old);
    QCOMPARE(log.records.size(), recs.size());
    for (const StepRecord& r : log.records)
      QVERIFY(r.solve.failed() && !r.solve.cost && !r.solve.terminalRegion && r.solve.predictedErrors.empty());
  }

  void malformedLogsAreRefused_data() {
    QTest::addColumn<QString>("edit");   // what is done to a good log
    QTest::addColumn<int>("line");       // the line the error names (0: none)
    QTest::addColumn<QString>("reason");
    QTest::newRow("empty") << "empty" << 0 << "no header row";
    QTest::newRow("not a log") << "header:a,b,c" << 0 << "has no column \"t\"";
    QTest::newRow("bad number") << "cell:x=abc" << 0 << "column x: \"abc\" is not a number";
    QTest::newRow("infinite") << "cell:cost=inf" << 0 << "not a finite number";
    QTest::newRow("few cells") << "cut" << 0 << "cells where the header has";
    QTest::newRow("status") << "cell:status=melted" << 0 << "unknown solver status";
    QTest::newRow("fallback") << "cell:fallback=maybe" << 0 << "unknown fallback";
    QTest::newRow("flag") << "cell:terminal_in_region=2" << 0 << "not 0 or 1";
    // Only a failed step may leave its cost empty (docs/log-format.md).
    QTest::newRow("no cost") << "cell:cost=" << 0 << "column cost: \"\" is not a number";
    QTest::newRow("no flag") << "cell:terminal_in_region=" << 0 << "not 0 or 1";
    QTest::newRow("plan") << "cell:plan_x=1 2" << 0 << "plan_x, plan_y and plan_theta hold 2";
    QTest::newRow("metadata line") << "meta:nonsense" << 2 << "# key: value";
    QTest::newRow("binary") << "binary" << 0 << "binary data";
  }
  void malformedLogsAreRefused() {
    QFETCH(QString, edit);
    QFETCH(int, line);
    QFETCH(QString, reason);
    const Recorded r = record(TerminalDesign::Equality);
    std::vector<std::string> lines;
    {
      std::istringstream is(write(r.records, {{{"format", kLogFormat}}}));
      std::string l;
      while (std::getline(is, l)) lines.push_back(l);
    }
    // lines[0] metadata, [1] header, [2..] rows; a row edit hits the third row (file line 5).
    const int row = 4;
    const std::string e = edit.toStdString();
    int expectLine = line;
    if (e == "empty") lines.clear();
    else if (e.rfind("header:", 0) == 0) lines[1] = e.substr(7), expectLine = 2;
    else if (e == "cut") lines[row] = lines[row].substr(0, lines[row].find(',', 10)), expectLine = row + 1;
    else if (e.rfind("meta:", 0) == 0) lines.insert(lines.begin() + 1, "# " + e.substr(5));
    else if (e == "binary") lines[row] += std::string(1, '\0'), expectLine = row + 1;
    else {
      const auto eq = e.find('=');
      const std::string col = e.substr(5, eq - 5), value = e.substr(eq + 1);
      std::vector<std::string> header, cells;
      std::istringstream h(lines[1]), c(lines[row]);
      for (std::string x; std::getline(h, x, ',');) header.push_back(x);
      for (std::string x; std::getline(c, x, ',');) cells.push_back(x);
      cells[std::size_t(std::find(header.begin(), header.end(), col) - header.begin())] = value;
      lines[row].clear();
      for (std::size_t i = 0; i < cells.size(); ++i) lines[row] += (i ? "," : "") + cells[i];
      expectLine = row + 1;
    }
    std::string text;
    for (const std::string& l : lines) text += l + "\n";
    try {
      read(text);
      QFAIL("a malformed log was read");
    } catch (const CsvLogError& err) {
      QVERIFY2(QString::fromStdString(err.reason).contains(reason), err.what());
      QCOMPARE(err.line, expectLine);
      QCOMPARE(err.file, std::string("log.csv"));
    }
  }

  void malformedMetadataIsRefused_data() {
    QTest::addColumn<QString>("key");
    QTest::addColumn<QString>("value");
    QTest::newRow("tolerance") << "solver.tolerance" << "small";
    QTest::newRow("iterations") << "solver.max_iterations" << "1.5";
    QTest::newRow("solver") << "solver.solver" << "magic";
    QTest::newRow("switch") << "simulator.noise" << "maybe";
    QTest::newRow("design") << "design" << "square";
    QTest::newRow("scenario") << "scenario.json" << "{\"format\": 1";
    QTest::newRow("outcome") << "outcome.end" << "exploded";
    QTest::newRow("real-time plant") << "outcome.real_time_plant" << "perhaps";
    QTest::newRow("final state") << "outcome.final_state" << "1 2";
    QTest::newRow("newer format") << "format" << "wmr-nmpc-log 2";
  }
  void malformedMetadataIsRefused() {
    QFETCH(QString, key);
    QFETCH(QString, value);
    const Recorded r = record(TerminalDesign::Equality);
    CsvLog log = read(write(r.records, runMetadata(describe(r))));
    log.metadata.set(key.toStdString(), value.toStdString());
    try {
      describeLog(log, "log.csv");
      QFAIL("malformed metadata was accepted");
    } catch (const CsvLogError& e) {
      QVERIFY2(QString::fromStdString(e.reason).contains(key), e.what());
    }
  }

  // A log cut off mid-row (a run killed while writing) was refused whole.
  void truncatedLogOpensItsCompleteRows() {
    const Recorded r = record(TerminalDesign::Equality);
    const std::string text = write(r.records, runMetadata(describe(r)));
    const auto lastRow = text.rfind('\n', text.size() - 2) + 1;
    const int metadataLines = int(runMetadata(describe(r)).entries.size());
    const int cutLine = metadataLines + 1 + int(r.records.size());  // the last row's line
    for (const std::size_t keep : {std::size_t(3), std::size_t(40), text.size() - 1 - lastRow}) {
      const std::string cut = text.substr(0, lastRow + keep);  // no newline at the end
      const CsvLog log = read(cut);
      QCOMPARE(log.records.size(), r.records.size() - 1);
      QCOMPARE(log.truncatedLine, cutLine);
      compareRecords(std::vector<StepRecord>(r.records.begin(), r.records.end() - 1), log.records);
      const std::string note = truncationNote(log);
      QVERIFY2(note.find("truncated") == 0 && note.find("line " + std::to_string(cutLine)) != std::string::npos &&
                   note.find(std::to_string(log.records.size()) + " complete rows") != std::string::npos,
               note.c_str());
      QCOMPARE(describeLog(log).description.outcome.steps, int(r.records.size()));  // what the run said it had
    }
    // A whole log is not truncated.
    QCOMPARE(read(text).truncatedLine, 0);
    QCOMPARE(truncationNote(read(text)), std::string());
    // A malformed row before the last is still an error with its line, and so is a last
    // row that ends with its newline: only a cut-off end is a truncation.
    std::vector<std::string> lines;
    {
      std::istringstream is(text);
      for (std::string l; std::getline(is, l);) lines.push_back(l);
    }
    lines[std::size_t(metadataLines + 3)] += ",1";  // the third row, file line M + 4
    std::string middle;
    for (const std::string& l : lines) middle += l + "\n";
    try {
      read(middle.substr(0, middle.size() - 20));
      QFAIL("a malformed middle row was read");
    } catch (const CsvLogError& e) {
      QCOMPARE(e.line, metadataLines + 4);
      QVERIFY2(e.reason.find("cells where the header has") != std::string::npos, e.what());
    }
    try {
      read(text.substr(0, lastRow + 40) + "\n");
      QFAIL("a malformed last row with its newline was read");
    } catch (const CsvLogError& e) {
      QCOMPARE(e.line, cutLine);
    }
  }

  // The reader of a large log says how far it is and stops when asked.
  void readingReportsProgressAndCanBeCancelled() {
    const Recorded r = record(TerminalDesign::Region);
    std::vector<StepRecord> many;
    for (int i = 0; i < 1000; ++i) many.insert(many.end(), r.records.begin(), r.records.end());
    const std::string text = write(many, runMetadata(describe(r)));
    std::vector<std::uint64_t> seen;
    std::istringstream is(text);
    const CsvLog log = readCsvLog(is, "big.csv", [&](std::uint64_t read, std::uint64_t total) {
      seen.push_back(read);
      return total == text.size();
    });
    QCOMPARE(log.records.size(), many.size());
    QVERIFY(seen.size() > 1);
    QVERIFY(std::is_sorted(seen.begin(), seen.end()));
    QCOMPARE(seen.back(), std::uint64_t(text.size()));
    int calls = 0;
    std::istringstream again(text);
    QVERIFY_THROWS_EXCEPTION(CsvLogCancelled, readCsvLog(again, "big.csv", [&](std::uint64_t, std::uint64_t) {
      return ++calls < 2;
    }));
    QCOMPARE(calls, 2);
  }

  // The log says which scenario it holds: a catalogue one changed is custom.
  void logNamesACustomScenarioByItsContent() {
    const Recorded r = record(TerminalDesign::Equality);
    RunDescription d = describe(r);
    d.settings.scenario.reference.goal = Pose{1.0, 1.0, std::numbers::pi / 2};
    const std::string text = write(r.records, runMetadata(d));
    QVERIFY2(text.find("# scenario: custom-forward-90\n") != std::string::npos, text.substr(0, 400).c_str());
    QVERIFY(text.find("# description: Custom parking to (1 m, 1 m, 90 deg), from forward-90 (changed: goal)\n") !=
            std::string::npos);
    QCOMPARE(describeLog(read(text)).settings().scenario.name, std::string("custom-forward-90"));
    // A log written before names followed content reads as what it holds.
    CsvLog old = read(text);
    Scenario claimed = d.settings.scenario;
    claimed.name = "forward-90";
    claimed.description = findScenario("forward-90")->description;
    old.metadata.set("scenario.json", scenarioToJson(claimed).substr(0, scenarioToJson(claimed).size() - 1));
    const LoggedRun info = describeLog(old);
    QCOMPARE(info.settings().scenario.name, std::string("custom-forward-90"));
    QVERIFY(info.settings().scenario.description.find("Custom parking to (1 m, 1 m, 90 deg)") == 0);
    // The catalogue's own keeps its name.
    QCOMPARE(describeLog(read(write(r.records, runMetadata(describe(r))))).settings().scenario.name, std::string("forward-90"));
  }

  void missingFileAndFolder() {
    QTemporaryDir dir;
    QVERIFY_THROWS_EXCEPTION(CsvLogError, readCsvLog(dir.filePath("none.csv").toStdString()));
    QVERIFY_THROWS_EXCEPTION(CsvLogError, readCsvLog(dir.path().toStdString()));
  }

  // The log says what the Ipopt options file held, and a log that is read names the file
  // without making it the options of the next run (the app's File > Open run).
  void theOptionsFileIsRecordedButNeverApplied() {
    QTemporaryDir dir;
    const QString opt = dir.filePath("ok.opt");
    QFile f(opt);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("tol 1e-7\nmax_iter 50\n");
    f.close();
    RunDescription d;
    d.settings.scenario = *findScenario("forward-90");
    d.settings.solver.solver = SolverKind::Ipopt;
    d.settings.solver.ipopt.optionsFile = opt.toStdString();
    const CsvMetadata m = runMetadata(d, "2026-12-16T09:00:00Z");
    QVERIFY(m.find("solver.ipopt_options_content"));
    QCOMPARE(*m.find("solver.ipopt_options_content"), std::string("tol=1e-07; max_iter=50"));
    std::vector<StepRecord> one(1);
    one[0].solve.status = SolveStatus::Solved;  // a solved step has its cost and (18) flag
    one[0].solve.cost = 1.0;
    one[0].solve.terminalRegion = RegionMembership{};
    one[0].solve.predictedErrors.push_back(ErrorState::Zero());
    const LoggedRun info = describeLog(read(write(one, m)));
    QVERIFY(info.settings().solver.ipopt.optionsFile.empty());
    QCOMPARE(info.ipoptOptionsFile, opt.toStdString());
    QCOMPARE(info.ipoptOptionsContent, std::string("tol=1e-07; max_iter=50"));
    d.settings.solver.ipopt.optionsFile.clear();
    QVERIFY(!runMetadata(d).find("solver.ipopt_options_content"));
  }

  // Each metadata line cost a search of all before it: 100 000 lines took 8-11 s to load, so
  // 10^6 would take about 15 minutes; linear, about 2 s (docs/performance.md, "Reading a
  // log's metadata": bench-metadata). Not timed: QTest's function timeout (5 minutes) is the
  // generous bound, and the case checks the values, a repeated key's last value included.
  void manyMetadataLinesLoad() {
    const int n = 1000000;
    std::string text;
    text.reserve(std::size_t(n) * 16);
    for (int i = 0; i < n; ++i) text += "# k" + std::to_string(i) + ": " + std::to_string(3 * i) + "\n";
    text += "# k7: again\n";
    std::vector<StepRecord> one(1);
    one[0].solve.status = SolveStatus::Solved;  // a solved step has its cost and (18) flag
    one[0].solve.cost = 1.0;
    one[0].solve.terminalRegion = RegionMembership{};
    one[0].solve.predictedErrors.push_back(ErrorState::Zero());
    text += write(one, {});
    const CsvLog log = read(std::move(text));
    QCOMPARE(log.metadata.entries.size(), std::size_t(n));
    for (int i = 0; i < n; i += 997)
      QCOMPARE(*log.metadata.find("k" + std::to_string(i)), std::to_string(3 * i));
    QCOMPARE(*log.metadata.find("k7"), std::string("again"));
    QVERIFY(!log.metadata.find("k-1"));
    // Entries added behind set()'s back are still found, and set() indexes them.
    CsvMetadata m{{{"a", "0"}, {"b", "1"}}};
    m.entries.emplace_back("late", "1");
    QCOMPARE(*m.find("late"), std::string("1"));
    m.set("late", "2");
    QCOMPARE(*m.find("late"), std::string("2"));
    QCOMPARE(m.entries.size(), std::size_t(3));
    QCOMPARE(*m.find("b"), std::string("1"));
  }
};

QTEST_GUILESS_MAIN(TestCsvLog)
#include "test_csv_log.moc"
