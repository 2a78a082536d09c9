// The one table of parameters (core/settings/parameter.hpp): one spelling per quantity, and a
// weight added as one row (tests/new_weight.cpp, linked into this suite and into a second CLI)
// that the scenario files, the log's metadata, the CLI's flags and help, the studies and the
// Controller panel all see. And the files that main wrote before the table still open.
#include <QFile>
#include <QGroupBox>
#include <QTemporaryDir>
#include <QtTest>
#include <set>

#include "core/experiment/csv_log.hpp"
#include "core/experiment/run_metadata.hpp"
#include "core/experiment/study/param_spec.hpp"
#include "core/experiment/study/study.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/settings/parameter.hpp"
#include "core/settings/run_settings.hpp"
#include "core/settings/scenario_document.hpp"
#include "core/settings/scenario_io.hpp"
#include "tests/cli_process.hpp"
#include "tests/gui_test_support.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/number_field.hpp"

namespace wmr::test {
const settings::Parameter& newWeight();  // tests/new_weight.cpp
}

using namespace wmr;

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

QString dataFile(const char* name) { return QStringLiteral(WMR_TEST_DATA) + "/main-2026-12/" + name; }

}  // namespace

class TestParameters : public QObject {
  Q_OBJECT
 private slots:
  // One spelling: no two rows share a name, an alias, a file member or a flag; every name is
  // a flag CLI11 takes and a JSON key without quoting; every catalogue scenario's values lie
  // inside the ranges (or the reader would refuse the catalogue's own files).
  void oneSpellingPerQuantity() {
    std::set<std::string> names, paths;
    for (const settings::Parameter& p : settings::parameters()) {
      QVERIFY2(names.insert(std::string(p.name)).second, p.name.data());
      if (!p.alias.empty()) QVERIFY2(names.insert(std::string(p.alias)).second, p.alias.data());
      if (p.inFile()) QVERIFY2(paths.insert(p.path()).second, p.path().c_str());
      QVERIFY(!p.help.empty());
      QCOMPARE(settings::findParameter(p.name), &p);
      for (const Scenario& s : paperScenarios()) {
        RunSettings rs;
        rs.scenario = s;
        if (!p.appliesTo(s)) continue;
        QVERIFY2(p.range.contains(p.value(rs)), qPrintable(qs(s.name + " " + std::string(p.name))));
      }
    }
    QCOMPARE(settings::findParameter("V_MIN"), settings::findParameter("v_min"));  // case ignored
    QCOMPARE(settings::findParameter("goal_x"), settings::findParameter("x_r"));    // the alias
    QVERIFY(settings::findParameter("vMin") == nullptr);  // the C++ spelling of before is gone
    QCOMPARE(settings::findParameter("v_min")->path(), std::string("bounds.v_min"));
    QCOMPARE(settings::findParameter("start_x")->path(), std::string("start.x"));
    QCOMPARE(settings::findParameter("duration")->path(), std::string("duration"));
  }

  // What registerParameter() refuses: a name taken, one that is no flag, a range without its
  // initial value, half of get/set.
  void registrationRefusesWhatWouldBreakTheTable() {
    const auto refused = [](settings::Parameter p) {
      try {
        settings::registerParameter(p);
      } catch (const std::invalid_argument&) {
        return true;
      }
      return false;
    };
    QVERIFY(refused({.name = "q11", .range = limits::kWeight, .help = "x", .initial = 1.0}));
    QVERIFY(refused({.name = "Q-2", .range = limits::kWeight, .help = "x", .initial = 1.0}));
    QVERIFY(refused({.name = "q_range", .range = limits::kWeight, .help = "x", .initial = 0.0}));
    QVERIFY(refused({.name = "q_half", .range = limits::kWeight, .help = "x",
                     .get = [](const RunSettings&) { return 1.0; }, .initial = 1.0}));
    QVERIFY(settings::findParameter("q_range") == nullptr);
  }

  // The registered weight in a scenario file: written in "controller" under its name, read
  // back, its initial value where a file leaves it out, refused out of range by name.
  void newWeightInScenarioFiles() {
    const settings::Parameter& w = test::newWeight();
    QCOMPARE(w.path(), std::string("controller.q_test"));
    Scenario s = *findScenario("forward-90");
    QCOMPARE(s.extra.count("q_test"), std::size_t(0));
    RunSettings rs;
    rs.scenario = s;
    QCOMPARE(w.value(rs), 1.0);
    QVERIFY(!w.apply(rs, 2.5));
    const std::string text = scenarioToJson(rs.scenario);
    QVERIFY2(text.find("\"q_test\": 2.5") != std::string::npos, text.c_str());
    const Scenario back = scenarioFromJson(text);
    QCOMPARE(back.extra.at("q_test"), 2.5);
    // A file of before, without the member: the row's initial value.
    RunSettings old;
    old.scenario = scenarioFromJson(scenarioToJson(s));
    QCOMPARE(w.value(old), 1.0);
    try {
      std::string bad = text;
      bad.replace(bad.find("\"q_test\": 2.5"), 13, "\"q_test\": -1");
      scenarioFromJson(bad);
      QFAIL("a negative weight was read");
    } catch (const ScenarioError& e) {
      QCOMPARE(qs(e.field), QString("controller.q_test"));
      QVERIFY2(e.reason.find("(0, 1000000]") != std::string::npos, e.what());
    }
    const auto refused = w.apply(rs, 0.0);
    QVERIFY(refused && refused->find("q_test = 0 is outside (0, 1000000]") != std::string::npos);
  }

  // The log records every row at its path, the registered one too.
  void newWeightInTheLog() {
    RunDescription d;
    d.app = "test";
    d.settings.scenario = *findScenario("forward-90");
    d.settings.scenario.extra["q_test"] = 3.25;
    const CsvMetadata m = runMetadata(d, "2026-12-21T00:00:00Z");
    QVERIFY(m.find("controller.q_test") != nullptr);
    QCOMPARE(qs(*m.find("controller.q_test")), QString("3.25"));
    QCOMPARE(qs(*m.find("controller.q22")), QString("1"));
    QCOMPARE(qs(*m.find("bounds.v_min")), QString("-0.25"));
    QVERIFY(qs(*m.find("scenario.json")).contains("\"q_test\":3.25"));
  }

  // A study sweeps it by name, the cells set it, and the axis is labelled with it.
  void newWeightInStudies() {
    const study::StudyAxis a = study::parseAxis("q_test=0.5,2,8");
    QCOMPARE(a.param, &test::newWeight());
    QCOMPARE(a.text(), std::string("q_test=0.5,2,8"));
    study::StudyConfig c;
    c.base.scenario = *findScenario("forward-90");
    c.base.scenario.duration = 0.6;
    c.axes = {a};
    QCOMPARE(c.cell(2).scenario.extra.at("q_test"), 8.0);
    QVERIFY_THROWS_EXCEPTION(study::StudyError, study::parseAxis("q_test=-1,1"));
    QVERIFY(QString::fromStdString(study::paramNames()).endsWith("q_test"));
  }

  // The Controller panel has a field for it without an edit of its own: in "More
  // parameters", ranged by the row, bound to the scenario both ways.
  void newWeightInThePanel() {
    widgets::ControllerPanel panel;
    widgets::NumberField* f = panel.field("q_test");
    QVERIFY(f != nullptr);
    QVERIFY(panel.findChild<QGroupBox*>("moreParameters") != nullptr);
    QVERIFY(panel.findChild<QGroupBox*>("moreParameters")->isAncestorOf(f));
    Scenario s = *findScenario("forward-90");
    s.extra["q_test"] = 2.5;
    panel.setScenario(s);
    QCOMPARE(f->text(), QString("2.5"));
    test::typeInto(f, "4");
    Scenario out = *findScenario("forward-90");
    panel.applyTo(out);
    QCOMPARE(out.extra.at("q_test"), 4.0);
    test::typeInto(f, "-1");
    QVERIFY(!f->valid());
    QVERIFY2(panel.errors().join(' ').contains("q_test"), qPrintable(panel.errors().join(' ')));
    QVERIFY(f->toolTip().contains("extra weight"));
  }

  // The CLI built with the row: a flag in --help (and so in the man page, made from it), a
  // run that records the value, a flag refused out of range with its range, a sweep over it.
  void newWeightOnTheCommandLine() {
    const auto cli = [](const QStringList& args) { return test::runProgram(QStringLiteral(WMR_CLI_EXTENDED), args); };
    const test::Result help = cli({"run", "--help"});
    QCOMPARE(help.code, 0);
    QVERIFY2(help.out.contains("--q_test X") && help.out.contains("extra weight"), qPrintable(help.out));
    QTemporaryDir dir;
    const QString csv = dir.filePath("run.csv");
    const test::Result run = cli({"run", "--scenario", "forward-90", "--duration", "0.6", "--q_test", "2.5", "--csv", csv});
    QCOMPARE(run.code, 0);
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString log = QString::fromUtf8(f.readAll());
    QVERIFY2(log.contains("# controller.q_test: 2.5\n"), qPrintable(log.left(3000)));
    QVERIFY(log.contains("\"q_test\":2.5"));
    const test::Result bad = cli({"run", "--scenario", "forward-90", "--q_test", "-1"});
    QCOMPARE(bad.code, 64);
    QVERIFY2(bad.err.contains("--q_test must be in (0, 1000000]"), qPrintable(bad.err));
    const QString sweepCsv = dir.filePath("sweep.csv");
    const test::Result sweep = cli({"sweep", "--scenario", "forward-90", "--duration", "0.6", "--param",
                                    "q_test=1,2", "--csv", sweepCsv, "--quiet"});
    QCOMPARE(sweep.code, 0);
    QFile sf(sweepCsv);
    QVERIFY(sf.open(QIODevice::ReadOnly));
    QVERIFY(QString::fromUtf8(sf.readLine()).startsWith("q_test,"));
    // The product's own CLI has no such row.
    const test::Result plain = test::runProgram(QStringLiteral(WMR_CLI), {"run", "--help"});
    QVERIFY(!plain.out.contains("q_test"));
  }

  // Files of main before the table (tests/data/main-2026-12): version 1's Q and R arrays,
  // the solver and simulator sections, and a log with the old metadata keys, all read with
  // their values; written again they are version 2 and read back the same.
  void filesOfTheMainBeforeStillOpen() {
    const ScenarioDocument lateral = loadScenarioDocument(dataFile("parallel-0-lateral.wmr.json").toStdString());
    QCOMPARE(lateral.scenario.weights.q22, 5.0);
    QCOMPARE(lateral.scenario.weights.r11, 0.03);
    QCOMPARE(lateral.scenario.gains.alpha, 10.0);
    QVERIFY(lateral.scenario.design == TerminalDesign::Region);

    const ScenarioDocument saved = loadScenarioDocument(dataFile("eight-saved-by-the-app.wmr.json").toStdString());
    const Scenario& s = saved.scenario;
    QVERIFY(s.reference.kind == ReferenceKind::Eight);
    QCOMPARE(s.N, 25);
    QCOMPARE(s.dt, 0.2);
    QCOMPARE(s.weights.q11, 2.0);
    QCOMPARE(s.weights.q33, 0.4);
    QCOMPARE(s.weights.r22, 0.5);
    QCOMPARE(s.bounds.omega_max, 0.9);
    QVERIFY(saved.solver && saved.solver->solver == SolverKind::Ipopt);
    QCOMPARE(saved.solver->maxIterations, 80);
    QVERIFY(saved.simulator && saved.simulator->actuationDelay);
    QCOMPARE(saved.simulator->seed, std::uint32_t(7));

    const std::string again = scenarioDocumentToJson(saved);
    QVERIFY(again.find("\"version\": 2") != std::string::npos);
    QVERIFY(again.find("\"Q\"") == std::string::npos);
    QVERIFY(again.find("\"q33\": 0.4") != std::string::npos);
    const ScenarioDocument back = scenarioDocumentFromJson(again);
    QCOMPARE(scenarioDocumentToJson(back), again);

    const CsvLog log = readCsvLog(dataFile("parallel-0-region.csv").toStdString());
    const LoggedRun run = describeLog(log);
    QVERIFY(run.hasScenario);
    QCOMPARE(run.settings().scenario.name, std::string("parallel-0"));
    QCOMPARE(run.settings().scenario.weights.r11, 0.125);
    QCOMPARE(run.settings().scenario.bounds.v_min, -0.25);
    QVERIFY(run.description.simulated && run.settings().simulator.noise);
    QCOMPARE(int(log.records.size()), 5);
  }
};

QTEST_MAIN(TestParameters)
#include "test_parameters.moc"
