// A terminal design added as one class and one registration (tests/terminal_penalty.cpp,
// linked, with tests/new_weight.cpp, into this suite and into a second CLI): the Controller panel and the study panel
// list it, its parameter's field shows while it is chosen, the scenario files and the logs
// carry it, the CLI's --design takes it, and the window runs it to the goal. The same suite
// holds the product to its own list: its CLI refuses the design by the names it has.
#include <QComboBox>
#include <QFile>
#include <QGroupBox>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>

#include "app/gui/main_window.hpp"
#include "core/experiment/csv_log.hpp"
#include "core/experiment/run_metadata.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/settings/parameter.hpp"
#include "core/settings/scenario_io.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/number_field.hpp"
#include "widgets/study/study_panel.hpp"

#include "tests/cli_process.hpp"
#include "tests/gui_run_support.hpp"
#include "tests/gui_test_support.hpp"
#include "tests/terminal_penalty.hpp"

using namespace wmr;
using widgets::DesignChoice;

namespace {

test::Result extended(const QStringList& args) { return test::runProgram(QStringLiteral(WMR_CLI_EXTENDED), args); }

QString readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

}  // namespace

class TestTerminalDesigns : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  // Listed after the built-in ones, by the words it registered.
  void theListHasIt() {
    const TerminalDesign penalty = test::terminalPenalty();
    const auto all = terminalDesigns();
    QCOMPARE(int(all.size()), 4);
    QVERIFY(all.back() == penalty);
    QCOMPARE(toString(penalty), std::string_view("penalty"));
    QVERIFY(terminalDesignNames().ends_with("none or penalty"));
    QVERIFY(settings::parameter("penalty_p").design == penalty);
    QVERIFY(DesignChoice::parse("penalty") == DesignChoice::of(penalty));
    QVERIFY(DesignChoice::of(penalty).designs() == std::vector{penalty});
  }

  // The panel's menu has it; its parameter's field shows while it is chosen, is checked
  // against its row's range only then, and reaches the scenario.
  void theControllerPanelOffersIt() {
    const TerminalDesign penalty = test::terminalPenalty();
    widgets::ControllerPanel panel;
    auto* menu = panel.findChild<QComboBox*>("design");
    QVERIFY(menu != nullptr);
    QCOMPARE(menu->count(), 5);  // compare and the four designs
    QVERIFY(menu->itemText(4).contains("Terminal penalty"));
    auto* group = panel.findChild<QGroupBox*>("designParameters-penalty");
    QVERIFY(group != nullptr);
    widgets::NumberField* f = panel.field("penalty_p");
    QVERIFY(f != nullptr && group->isAncestorOf(f));
    QVERIFY(!panel.findChild<QGroupBox*>("moreParameters")->isAncestorOf(f));  // that is q_test's

    panel.setDesignChoice(DesignChoice::Equality);
    QVERIFY(!group->isVisibleTo(&panel));
    menu->setCurrentIndex(4);  // as a user picks it
    QVERIFY(panel.designChoice() == DesignChoice::of(penalty));
    QVERIFY(group->isVisibleTo(&panel));
    QCOMPARE(f->text(), QString("50"));  // the row's initial value

    test::typeInto(f, "200");
    Scenario s = *findScenario("forward-90");
    panel.applyTo(s);
    QVERIFY(s.design == penalty);
    QCOMPARE(s.extra.at("penalty_p"), 200.0);

    test::typeInto(f, "-1");
    QVERIFY2(panel.errors().join(' ').contains("penalty_p"), qPrintable(panel.errors().join(' ')));
    panel.setDesignChoice(DesignChoice::Region);  // another design's field is not in effect
    QVERIFY(panel.errors().isEmpty());
    QVERIFY(!group->isVisibleTo(&panel));
    Scenario region = *findScenario("forward-90");
    panel.applyTo(region);
    QVERIFY(region.design == TerminalDesign::Region);
    QVERIFY(!region.extra.contains("penalty_p"));

    // A scenario of that design shows its value.
    s.extra["penalty_p"] = 7.5;
    panel.setScenario(s);
    QCOMPARE(f->text(), QString("7.5"));
  }

  void theStudyPanelOffersIt() {
    widgets::StudyPanel panel;
    auto* design = panel.findChild<QComboBox*>("studyDesign");
    QVERIFY(design != nullptr);
    QVERIFY(design->findText("penalty") >= 0);
    design->setCurrentText("penalty");
    study::CellSettings base;
    base.scenario = *findScenario("forward-90");
    QVERIFY(panel.config(base).base.scenario.design == test::terminalPenalty());
  }

  // A file names the design and holds its parameter; another design's file may not.
  void scenarioFilesCarryIt() {
    Scenario s = *findScenario("forward-90");
    s.design = test::terminalPenalty();
    s.extra["penalty_p"] = 200.0;
    const std::string text = scenarioToJson(s);
    QVERIFY2(text.find("\"design\": \"penalty\"") != std::string::npos, text.c_str());
    QVERIFY2(text.find("\"penalty_p\": 200") != std::string::npos, text.c_str());
    const Scenario back = scenarioFromJson(text);
    QVERIFY(back.design == s.design);
    QCOMPARE(back.extra.at("penalty_p"), 200.0);

    // Written for another design, the member is left out; put back by hand, it is refused.
    s.design = TerminalDesign::Equality;
    std::string equality = scenarioToJson(s);
    QVERIFY(equality.find("penalty_p") == std::string::npos);
    const std::string marker = "\"design\": \"equality\",";
    equality.replace(equality.find(marker), marker.size(), marker + " \"penalty_p\": 3,");
    try {
      scenarioFromJson(equality);
      QFAIL("another design's parameter was read");
    } catch (const ScenarioError& e) {
      QVERIFY2(QString(e.what()).contains("controller.penalty_p") && QString(e.what()).contains("penalty design's"), e.what());
    }
  }

  // The second CLI: --design takes it (and lists it), --penalty_p sets its parameter, the
  // log records both and reads back, and the run parks. The product's CLI has neither.
  void theCommandLineRunsIt() {
    const test::Result help = extended({"run", "--help"});
    QCOMPARE(help.code, 0);
    QVERIFY2(help.out.contains("none or penalty") && help.out.contains("--penalty_p X"), qPrintable(help.out));
    const test::Result table = extended({"parameters"});
    QVERIFY2(table.out.contains("penalty_p") && table.out.contains("(the penalty design's only)"), qPrintable(table.out));
    QTemporaryDir dir;
    const QString csv = dir.filePath("penalty.csv");
    const test::Result run = extended({"run", "--scenario", "forward-90", "--design", "penalty", "--penalty_p", "200",
                                       "--csv", csv});
    QVERIFY2(run.code == 0, qPrintable(run.err));
    const QString log = readAll(csv);
    QVERIFY2(log.contains("# controller.design: penalty\n") || log.contains("# design: penalty\n"), qPrintable(log.left(2500)));
    QVERIFY2(log.contains("# controller.penalty_p: 200\n"), qPrintable(log.left(2500)));
    const CsvLog read = readCsvLog(csv.toStdString());
    const LoggedRun info = describeLog(read);
    QVERIFY(info.settings().scenario.design == test::terminalPenalty());
    const StepRecord& last = read.records.back();
    QVERIFY2(std::hypot(last.xe(0), last.xe(1)) < 0.05,
             qPrintable(QString("final error %1, %2 m").arg(last.xe(0)).arg(last.xe(1))));

    const test::Result wrongDesign = extended({"run", "--scenario", "forward-90", "--design", "region", "--penalty_p", "2"});
    QCOMPARE(wrongDesign.code, 64);
    QVERIFY2(wrongDesign.err.contains("--penalty_p: penalty_p is the penalty design's, and the run's design is region"),
             qPrintable(wrongDesign.err));
    const test::Result plain = test::cli({"run", "--scenario", "forward-90", "--design", "penalty"});
    QCOMPARE(plain.code, 64);
    QVERIFY2(plain.err.contains("--design must be equality, region, none or compare, got 'penalty'"), qPrintable(plain.err));
  }

  // The window runs it to the goal, on the embedded simulator, as it runs the paper's.
  void theWindowRunsIt() {
    gui::MainWindow w;
    auto* panel = w.controllerPanel();
    panel->setDesignChoice(DesignChoice::of(test::terminalPenalty()));
    test::typeInto(panel->field("penalty_p"), "200");
    w.show();
    test::runToEnd(w);
    QCOMPARE(w.session()->laneCount(), 1);
    const Scenario& s = w.session()->scenario(0);
    QVERIFY(s.design == test::terminalPenalty());
    QCOMPARE(s.extra.at("penalty_p"), 200.0);
    QVERIFY(w.session()->outcome(0).end == RunEnd::Completed);
    const StepRecord& last = w.session()->records(0).back();
    QVERIFY2(std::hypot(last.xe(0), last.xe(1)) < 0.05,
             qPrintable(QString("final error %1, %2 m").arg(last.xe(0)).arg(last.xe(1))));
  }
};

QTEST_MAIN(TestTerminalDesigns)
#include "test_terminal_designs.moc"
