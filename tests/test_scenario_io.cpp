// Scenario files: every catalogued scenario round-trips, and broken files say which
// field is wrong and why.
#include <QTemporaryDir>
#include <QtTest>

#include "core/scenario/catalogue.hpp"
#include "core/scenario/scenario_io.hpp"

using namespace wmr;

namespace {

bool same(const Scenario& a, const Scenario& b) {
  const auto& w = a.weights;
  const auto& v = b.weights;
  return a.name == b.name && a.description == b.description &&
         a.reference.kind == b.reference.kind && a.reference.goal.x == b.reference.goal.x &&
         a.reference.goal.y == b.reference.goal.y &&
         a.reference.goal.theta == b.reference.goal.theta &&
         a.reference.sinusoid.ax == b.reference.sinusoid.ax &&
         a.reference.sinusoid.wy == b.reference.sinusoid.wy && a.start.x == b.start.x &&
         a.start.theta == b.start.theta && a.duration == b.duration && a.design == b.design &&
         a.dt == b.dt && a.N == b.N && w.q11 == v.q11 && w.q22 == v.q22 && w.q33 == v.q33 &&
         w.r11 == v.r11 && w.r22 == v.r22 && a.gains.alpha == b.gains.alpha &&
         a.gains.beta == b.gains.beta && a.bounds.vMin == b.bounds.vMin &&
         a.bounds.omegaMax == b.bounds.omegaMax;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  if (p == std::string::npos) throw std::runtime_error("test fixture: '" + from + "' not found");
  return text.replace(p, from.size(), to);
}

}  // namespace

class TestScenarioIo : public QObject {
  Q_OBJECT
 private slots:
  void catalogueHasPaperExperiments() {
    QCOMPARE(int(paperScenarios().size()), 10);
    const Scenario p = *findScenario("parallel-270");
    QCOMPARE(p.reference.goal.x, 0.0);
    QCOMPARE(p.reference.goal.y, 2.0);
    QVERIFY(std::abs(p.reference.goal.theta - 3 * M_PI / 2) < 1e-12);
    QCOMPARE(p.dt, 0.3);
    QCOMPARE(p.N, 30);
    const Scenario e = *findScenario("eight");
    QCOMPARE(e.duration, 45.0);
    QCOMPARE(e.dt, 0.2);
    QCOMPARE(e.weights.r22, 0.125);
    QCOMPARE(e.gains.beta, 8.0);
    QVERIFY(!findScenario("forward-45"));
  }

  void roundTripEveryScenario() {
    QTemporaryDir dir;
    for (const auto& s : paperScenarios()) {
      const Scenario back = scenarioFromJson(scenarioToJson(s));
      QVERIFY2(same(s, back), s.name.c_str());
      const std::string path = dir.filePath(QString::fromStdString(s.name + ".json")).toStdString();
      saveScenarioFile(s, path);
      QVERIFY2(same(s, loadScenarioFile(path)), s.name.c_str());
      QVERIFY(same(s, resolveScenario(path)));
    }
  }

  void brokenFiles_data() {
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reason");
    QTest::newRow("negative weight") << "\"Q\": [1," << "\"Q\": [-1,"
                                     << "controller.Q[0]" << "out of range";
    QTest::newRow("string weight") << "\"alpha\": 4" << "\"alpha\": \"four\""
                                   << "controller.alpha" << "must be a number";
    QTest::newRow("unknown design") << "\"equality\"" << "\"terminal\""
                                    << "controller.design" << "unknown design";
    QTest::newRow("fractional N") << "\"N\": 30" << "\"N\": 30.5" << "controller.N"
                                  << "whole number";
    QTest::newRow("unknown member") << "\"duration\"" << "\"durration\": 1, \"duration\"" << "durration"
                                    << "unknown member";
    QTest::newRow("short Q") << "\"Q\": [1, 1," << "\"Q\": [" << "controller.Q"
                             << "must have 3 entries";
    QTest::newRow("positive v_min") << "\"v_min\": -0.25" << "\"v_min\": 0.25" << "bounds.v_min"
                                    << "out of range";
    QTest::newRow("syntax") << "\"name\":" << "\"name\" " << "" << "line";
  }
  void brokenFiles() {
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, field);
    QFETCH(QString, reason);
    const std::string good = scenarioToJson(*findScenario("forward-0"));
    const std::string bad = replaced(good, from.toStdString(), to.toStdString());
    try {
      scenarioFromJson(bad);
      QFAIL("a broken file was accepted");
    } catch (const ScenarioError& e) {
      QCOMPARE(QString::fromStdString(e.field), field);
      QVERIFY2(QString::fromStdString(e.reason).contains(reason), e.what());
    }
  }

  void missingFileAndUnknownName() {
    QVERIFY_THROWS_EXCEPTION(ScenarioError, loadScenarioFile("/nonexistent/x.json"));
    try {
      resolveScenario("forward-45");
      QFAIL("unknown name accepted");
    } catch (const ScenarioError& e) {
      QVERIFY(QString(e.what()).contains("forward-90"));  // lists the catalogue
    }
  }
};

QTEST_GUILESS_MAIN(TestScenarioIo)
#include "test_scenario_io.moc"
