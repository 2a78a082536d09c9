// Scenario files with the solver and simulator sections the app saves: every field comes
// back as written, over the catalogue and the ends of every range; a value beyond its range,
// a misspelt member and a wrong type are refused with the member's JSON path; and a file with
// the sections is not taken for a bare scenario, whose settings would then be lost unseen.
#include <QTemporaryDir>
#include <QtTest>

#include "core/settings/scenario_document.hpp"
#include "core/settings/scenario_io.hpp"
#include "tests/scenario_documents.hpp"

using namespace wmr;
using namespace wmr::testing;

namespace {

bool sameSolver(const SolverSettings& a, const SolverSettings& b) {
  return a.solver == b.solver && a.riccati.realTimeIteration == b.riccati.realTimeIteration && a.ipopt.linearSolver == b.ipopt.linearSolver && a.tolerance == b.tolerance &&
         a.maxIterations == b.maxIterations && a.timeLimit == b.timeLimit && a.ipopt.optionsFile == b.ipopt.optionsFile;
}

bool sameSimulator(const SimulatorOptions& a, const SimulatorOptions& b) {
  return a.noise == b.noise && a.noisePosition == b.noisePosition && a.noiseHeading == b.noiseHeading &&
         a.actuationDelay == b.actuationDelay && a.accelerationLimits == b.accelerationLimits &&
         a.maxLinearAcceleration == b.maxLinearAcceleration && a.maxAngularAcceleration == b.maxAngularAcceleration &&
         a.slip == b.slip && a.slipLinear == b.slipLinear && a.slipAngular == b.slipAngular &&
         a.slipSpread == b.slipSpread && a.quantization == b.quantization && a.seed == b.seed &&
         a.substeps == b.substeps;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  if (p == std::string::npos) throw std::runtime_error("test fixture: '" + from + "' not found");
  return text.replace(p, from.size(), to);
}

}  // namespace

class TestScenarioDocument : public QObject {
  Q_OBJECT
 private slots:
  void everyFieldRoundTrips() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("doc.wmr.json").toStdString();
    const auto cases = documentCases();
    QVERIFY(cases.size() > 200);
    for (const DocumentCase& c : cases) {
      const ScenarioDocument& d = c.document;
      saveScenarioDocument(d, path);
      ScenarioDocument back;
      try {
        back = loadScenarioDocument(path);
      } catch (const ScenarioError& e) {
        QFAIL(qPrintable(QString::fromStdString(c.label + ": " + e.what())));
      }
      QVERIFY2(back.solver.has_value() == d.solver.has_value(), c.label.c_str());
      QVERIFY2(back.simulator.has_value() == d.simulator.has_value(), c.label.c_str());
      if (d.solver) QVERIFY2(sameSolver(*d.solver, *back.solver), c.label.c_str());
      if (d.simulator) QVERIFY2(sameSimulator(*d.simulator, *back.simulator), c.label.c_str());
      // The scenario's every member, and the file's text itself, come back unchanged.
      QCOMPARE(scenarioToJson(back.scenario), scenarioToJson(d.scenario));
      QCOMPARE(scenarioDocumentToJson(back), scenarioDocumentToJson(d));
    }
  }

  // A catalogue name is the scenario alone; a file without sections reads as one too.
  void catalogueNamesHaveNoSettings() {
    const ScenarioDocument d = resolveScenarioDocument("forward-90");
    QCOMPARE(d.scenario.name, std::string("forward-90"));
    QVERIFY(!d.solver && !d.simulator);
    const ScenarioDocument f = scenarioDocumentFromJson(scenarioToJson(d.scenario));
    QVERIFY(!f.solver && !f.simulator);
  }

  // Members left out keep their defaults.
  void membersAreOptional() {
    const std::string text = scenarioToJson(*findScenario("parallel-0"));
    const std::string withSections =
        replaced(text, "\"bounds\"", "\"solver\": {\"tolerance\": 1e-8}, \"simulator\": {\"slip\": true}, \"bounds\"");
    const ScenarioDocument d = scenarioDocumentFromJson(withSections);
    QCOMPARE(d.solver->tolerance, 1e-8);
    QCOMPARE(d.solver->maxIterations, SolverSettings{}.maxIterations);
    QVERIFY(d.simulator->slip);
    QCOMPARE(d.simulator->slipLinear, SimulatorOptions{}.slipLinear);
  }

  void badSettingsNameTheMember_data() {
    QTest::addColumn<QString>("section");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reason");
    QTest::newRow("misspelt") << "\"solver\": {\"tol\": 1e-6}" << "solver.tol" << "unknown member";
    QTest::newRow("solver name") << "\"solver\": {\"solver\": \"acados\"}" << "solver.solver" << "riccati, ipopt";
    QTest::newRow("rti on ipopt") << "\"solver\": {\"solver\": \"ipopt\", \"rti\": true}" << "solver.rti" << "riccati";
    QTest::newRow("kkt name") << "\"solver\": {\"linear_solver\": \"ma57\"}" << "solver.linear_solver" << "ldl, mumps";
    QTest::newRow("fractional") << "\"solver\": {\"max_iterations\": 2.5}" << "solver.max_iterations" << "whole";
    QTest::newRow("zero tolerance") << "\"solver\": {\"tolerance\": 0}" << "solver.tolerance" << "(0, 1]";
    QTest::newRow("bool as number") << "\"simulator\": {\"noise\": 1}" << "simulator.noise" << "true or false";
    QTest::newRow("seed") << "\"simulator\": {\"seed\": 4294967296}" << "simulator.seed" << "4294967295";
    QTest::newRow("not an object") << "\"simulator\": []" << "simulator" << "must be an object";
  }
  void badSettingsNameTheMember() {
    QFETCH(QString, section);
    QFETCH(QString, field);
    QFETCH(QString, reason);
    const std::string text =
        replaced(scenarioToJson(*findScenario("forward-90")), "\"bounds\"", section.toStdString() + ", \"bounds\"");
    try {
      scenarioDocumentFromJson(text);
      QFAIL("accepted");
    } catch (const ScenarioError& e) {
      QCOMPARE(QString::fromStdString(e.field), field);
      QVERIFY2(QString::fromStdString(e.reason).contains(reason), e.what());
    }
  }

  // Every limited setting just beyond the top of its range is refused by name.
  void beyondTheRangeIsRefused() {
    for (const SettingEdge& e : settingEdges()) {
      ScenarioDocument d{*findScenario("circle"), SolverSettings{}, SimulatorOptions{}};
      const double beyond = e.range->hi * (1 + 1e-12) + 1;
      // Written through the JSON text: the integers of the options cannot hold it.
      std::string text = scenarioDocumentToJson(d);
      const std::string key = std::string("\"") + (std::strchr(e.field, '.') + 1) + "\": ";
      const bool solver = std::string(e.field).rfind("solver.", 0) == 0;
      const auto at = text.find(key, text.find(solver ? "\"solver\": {" : "\"simulator\": {"));
      QVERIFY2(at != std::string::npos, e.field);
      const auto end = text.find_first_of(",\n}", at + key.size());
      text.replace(at + key.size(), end - at - key.size(), QString::number(beyond, 'g', 17).toStdString());
      try {
        scenarioDocumentFromJson(text);
        QFAIL(qPrintable(QString("%1 beyond its range was accepted").arg(e.field)));
      } catch (const ScenarioError& err) {
        QCOMPARE(QString::fromStdString(err.field), QString(e.field));
        QVERIFY2(QString::fromStdString(err.reason).contains(QString::fromStdString(e.range->text())), err.what());
      }
    }
  }

  // A bare-scenario reader does not drop the sections silently: it refuses them by name.
  void bareScenarioReaderRefusesSettings() {
    const ScenarioDocument d{*findScenario("eight"), SolverSettings{}, SimulatorOptions{}};
    try {
      scenarioFromJson(scenarioDocumentToJson(d));
      QFAIL("accepted");
    } catch (const ScenarioError& e) {
      QVERIFY2(e.field == "solver" || e.field == "simulator", e.what());
    }
  }
};

QTEST_APPLESS_MAIN(TestScenarioDocument)
#include "test_scenario_document.moc"
