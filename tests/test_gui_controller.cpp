// The controller panel drives the stability panel live, and invalid input disables Run.
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>

#include "app/gui/main_window.hpp"
#include "core/experiment/metrics.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/stability/conditions.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/stability/conditions_table.hpp"
#include "widgets/stability/interval_bar.hpp"
#include "widgets/stability/stability_panel.hpp"

#include "tests/gui_test_support.hpp"

using namespace wmr;
using widgets::ConditionsTable;

class TestGuiController : public QObject {
  Q_OBJECT
  int stamp_ = 0;

  // The numbers the panel should show for these weights, from core.
  static StabilityReport expected(const Weights& w, const TerminalGains& g) { return checkStability(w, g); }
  static void checkShown(const ConditionsTable* t, const ConditionCheck& c, ConditionsTable::Row row) {
    QCOMPARE(t->text(row, ConditionsTable::kMargin), QString::number(c.margin, 'g', 6));
    QCOMPARE(t->passed(row), c.satisfied);
    QCOMPARE(t->text(row, ConditionsTable::kStatus).startsWith("pass"), c.satisfied);
  }

 private slots:
  void initTestCase() { test::isolateSettings(); }

  void opensOnForwardParkingInCompareMode() {
    gui::MainWindow w;
    const Scenario s = w.currentScenario();
    QVERIFY(s.reference.kind == ReferenceKind::Parking);
    QCOMPARE(s.reference.goal.x, 2.0);
    QCOMPARE(s.reference.goal.y, 2.0);
    QVERIFY(std::abs(s.reference.goal.theta - M_PI / 2) < 1e-12);
    QVERIFY(w.controllerPanel()->designChoice() == widgets::DesignChoice::Compare);
    QVERIFY(w.runAction()->isEnabled());
    // The parking set meets both conditions with equality.
    const ConditionsTable* t = w.stabilityPanel()->conditions();
    QCOMPARE(t->text(ConditionsTable::k17a, ConditionsTable::kStatus), QString("pass (equality)"));
    QCOMPARE(t->text(ConditionsTable::k17b, ConditionsTable::kStatus), QString("pass (equality)"));
  }

  void editingQ11R11AlphaUpdates17a() {
    gui::MainWindow w;
    auto* cp = w.controllerPanel();
    const ConditionsTable* t = w.stabilityPanel()->conditions();
    Weights wt{1.0, 1.0, 0.2, 0.125, 0.8};
    TerminalGains g{4.0, 1.0};

    test::typeInto(cp->field("q11"), "2");  // 4 - 2 - 2 = 0 < 1: fails by 1
    wt.q11 = 2.0;
    checkShown(t, expected(wt, g).c17a, ConditionsTable::k17a);
    QVERIFY(!t->passed(ConditionsTable::k17a));
    QCOMPARE(t->text(ConditionsTable::k17a, ConditionsTable::kMargin), QString("-1"));

    test::typeInto(cp->field("q11"), "1");
    test::typeInto(cp->field("r11"), "0.1");  // 4 - 1 - 1.6 = 1.4 >= 1: passes by 0.4
    wt.q11 = 1.0;
    wt.r11 = 0.1;
    checkShown(t, expected(wt, g).c17a, ConditionsTable::k17a);
    QVERIFY(t->passed(ConditionsTable::k17a));

    test::typeInto(cp->field("r11"), "0.125");
    test::typeInto(cp->field("alpha"), "5");  // 5 - 1 - 3.125 = 0.875 < 1
    wt.r11 = 0.125;
    g.alpha = 5.0;
    checkShown(t, expected(wt, g).c17a, ConditionsTable::k17a);
    QVERIFY(!t->passed(ConditionsTable::k17a));
    QVERIFY(!w.stabilityPanel()->alphaBar()->valueInside());

    // The button puts alpha back into its (one-point) interval [4, 4].
    QPushButton* fix = w.stabilityPanel()->alphaFix();
    QVERIFY(fix->isEnabled());
    QTest::mouseClick(fix, Qt::LeftButton);
    QCOMPARE(cp->field("alpha")->value().value_or(-1), 4.0);
    QVERIFY(t->passed(ConditionsTable::k17a));
    QVERIFY(w.stabilityPanel()->alphaBar()->valueInside());
    QVERIFY(!fix->isEnabled());
  }

  void trackingSetFails17bByOneHundredth() {
    gui::MainWindow w;
    auto* task = w.experimentPanel()->findChild<QComboBox*>("task");
    QVERIFY(task);
    task->setCurrentIndex(1);
    emit task->activated(1);  // as a user's pick: loads the paper's circle experiment
    const Scenario s = w.currentScenario();
    QVERIFY(s.reference.kind == ReferenceKind::Circle);
    QCOMPARE(s.gains.beta, 8.0);
    const ConditionsTable* t = w.stabilityPanel()->conditions();
    QCOMPARE(t->text(ConditionsTable::k17b, ConditionsTable::kMargin), QString("-0.01"));
    QCOMPARE(t->text(ConditionsTable::k17b, ConditionsTable::kStatus), QString("FAIL"));
    QVERIFY(!t->passed(ConditionsTable::k17b));
    QCOMPARE(t->text(ConditionsTable::k17a, ConditionsTable::kStatus), QString("pass (equality)"));
    QVERIFY(!w.stabilityPanel()->betaBar()->valueInside());
    // beta into its interval: (17b) holds, with equality at the interval's end.
    QTest::mouseClick(w.stabilityPanel()->betaFix(), Qt::LeftButton);
    QVERIFY(t->passed(ConditionsTable::k17b));
    QVERIFY(w.currentScenario().gains.beta < 8.0);
  }

  void invalidWeightDisablesRun_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("reason");
    QTest::newRow("negative") << "-1" << "must be > 0";
    QTest::newRow("zero") << "0" << "must be > 0";
    QTest::newRow("empty") << "" << "empty";
    QTest::newRow("nan") << "nan" << "not a finite number";
    QTest::newRow("letters") << "abc" << "is not a number";
    QTest::newRow("underflow") << "1e-400" << "too small for a double";
    QTest::newRow("overflow") << "1e400" << "too large for a double";
  }

  void invalidWeightDisablesRun() {
    QFETCH(QString, text);
    QFETCH(QString, reason);
    gui::MainWindow w;
    auto* cp = w.controllerPanel();
    QVERIFY(w.runAction()->isEnabled());
    test::typeInto(cp->field("q22"), text);
    QVERIFY(!w.runAction()->isEnabled());
    QVERIFY(!w.stepAction()->isEnabled());
    QVERIFY2(w.validationMessage().contains("q22"), qPrintable(w.validationMessage()));
    QVERIFY2(w.validationMessage().contains(reason), qPrintable(w.validationMessage()));
    QVERIFY(cp->errors().join(' ').contains("q22"));
    // The stability panel cannot evaluate (17) and says so.
    QCOMPARE(w.stabilityPanel()->conditions()->text(ConditionsTable::k17a, ConditionsTable::kStatus),
             QString("invalid input"));
    test::typeInto(cp->field("q22"), "1");
    QVERIFY(w.runAction()->isEnabled());
    QVERIFY(w.stepAction()->isEnabled());
    QVERIFY(!w.validationMessage().contains("q22"));
  }

  // Issue: alpha = "abc" or q33 = "0,5" blanked both gains bars with "no interval without
  // valid Q, R", although Q and R were valid and the other interval could be computed.
  void oneWrongFieldKeepsTheOtherCondition_data() {
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("text");
    QTest::newRow("alpha abc") << "alpha" << "abc";
    QTest::newRow("q33 comma") << "q33" << "0,5";
    QTest::newRow("q33 negative") << "q33" << "-1";
    QTest::newRow("r11 empty") << "r11" << "";
  }

  void oneWrongFieldKeepsTheOtherCondition() {
    QFETCH(QString, field);
    QFETCH(QString, text);
    gui::MainWindow w;
    auto* cp = w.controllerPanel();
    widgets::StabilityPanel* sp = w.stabilityPanel();
    test::typeInto(cp->field(field), text);
    if (cp->field(field)->valid()) QSKIP("this build reads the text as a number");
    const QString error = cp->field(field)->error();
    QVERIFY(error.startsWith(field + ":"));
    const bool hits17a = field == "alpha" || field == "q11" || field == "q22" || field == "r11";
    const ConditionsTable::Row bad = hits17a ? ConditionsTable::k17a : ConditionsTable::k17b;
    const ConditionsTable::Row good = hits17a ? ConditionsTable::k17b : ConditionsTable::k17a;
    const ConditionsTable* t = sp->conditions();
    // The condition that does not need the field is still evaluated, with core's numbers.
    const Scenario s = *findScenario("forward-90");
    const StabilityReport r = expected(s.weights, s.gains);
    checkShown(t, good == ConditionsTable::k17a ? r.c17a : r.c17b, good);
    QCOMPARE(t->text(bad, ConditionsTable::kStatus), QString("invalid input"));
    // The message blames the field, not "Q, R".
    QVERIFY2(sp->summary().contains(error), qPrintable(sp->summary()));
    widgets::IntervalBar* alpha = sp->alphaBar();
    widgets::IntervalBar* beta = sp->betaBar();
    if (field == "alpha") {
      // alpha's interval needs only Q and R: it stays, without a marker.
      QVERIFY(alpha->known() && beta->known());
      QVERIFY(!alpha->valueInside());
      QVERIFY2(sp->alphaText().contains("admissible [4, 4]"), qPrintable(sp->alphaText()));
    } else {
      widgets::IntervalBar* kept = hits17a ? beta : alpha;
      widgets::IntervalBar* lost = hits17a ? alpha : beta;
      QVERIFY(kept->known() && kept->valueInside());
      QVERIFY(!lost->known());
      const QString lostText = hits17a ? sp->alphaText() : sp->betaText();
      QVERIFY2(lostText.contains(error), qPrintable(lostText));
      QVERIFY2(!lostText.contains("without valid Q, R"), qPrintable(lostText));
    }
    const QString keptText = hits17a ? sp->betaText() : sp->alphaText();
    QVERIFY2(keptText.contains("admissible ["), qPrintable(keptText));
  }

  // The KKT solver choice reaches the solver options that runs are started with.
  void kktSolverChoiceReachesRuns() {
    gui::MainWindow w;
    auto* nlp = w.findChild<QComboBox*>("solver");
    nlp->setCurrentIndex(nlp->findData(QStringLiteral("ipopt")));  // the KKT solver is Ipopt's
    QCOMPARE(w.currentSolverOptions().ipopt.linearSolver, std::string("ldl"));
    auto* combo = w.findChild<QComboBox*>("linearSolver");
    QVERIFY(combo);
    combo->setCurrentIndex(combo->findData(QStringLiteral("mumps")));
    QCOMPARE(w.currentSolverOptions().ipopt.linearSolver, std::string("mumps"));
  }

  // The structured solver is the default, and a choice of the panel like the KKT solver:
  // Ipopt's own settings grey out, and a run on it parks as the Ipopt run does.
  void structuredSolverChoiceRunsTheLoop() {
    gui::MainWindow w;
    QVERIFY(w.currentSolverOptions().solver == SolverKind::Riccati);
    auto* combo = w.findChild<QComboBox*>("solver");
    QVERIFY(combo);
    QCOMPARE(combo->count(), int(kSolverNames.size()));
    combo->setCurrentIndex(combo->findData(QStringLiteral("ipopt")));
    QVERIFY(w.findChild<QComboBox*>("linearSolver")->isEnabled());
    combo->setCurrentIndex(combo->findData(QStringLiteral("riccati")));
    QVERIFY(w.currentSolverOptions().solver == SolverKind::Riccati);
    QVERIFY(!w.findChild<QComboBox*>("linearSolver")->isEnabled());
    QVERIFY(!w.findChild<QLineEdit*>("ipoptOptionsFile")->isEnabled());
    // An options file of Ipopt's is no reason to refuse a Riccati run.
    w.findChild<QLineEdit*>("ipoptOptionsFile")->setText("/nonexistent/ipopt.opt");
    QVERIFY2(w.runAction()->isEnabled(), qPrintable(w.validationMessage()));
    w.findChild<QLineEdit*>("ipoptOptionsFile")->clear();
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Equality);
    QSignalSpy done(w.session(), &gui::RunSession::finished);
    w.setSpeedIndex(4);
    w.runAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 120000);
    QVERIFY(w.session()->scenario(0).design == TerminalDesign::Equality);
    const RunMetrics m = computeMetrics(w.session()->scenario(0), w.session()->records(0), w.session()->outcome(0));
    QCOMPARE(m.failures, 0);
    QVERIFY2(m.finalPositionError < 1e-3, qPrintable(QString::number(m.finalPositionError)));
    combo->setCurrentIndex(combo->findData(QStringLiteral("ipopt")));
    QVERIFY(w.findChild<QComboBox*>("linearSolver")->isEnabled());
  }

  // The real-time iteration is the structured solver's: its box waits, greyed, under Ipopt;
  // under Riccati it reaches the run, whose steps are then one Newton step each with a
  // preparation of their own, and the loop still parks.
  void realTimeIterationReachesRuns() {
    gui::MainWindow w;
    auto* combo = w.findChild<QComboBox*>("solver");
    auto* rti = w.findChild<QCheckBox*>("rti");
    QVERIFY(combo && rti);
    combo->setCurrentIndex(combo->findData(QStringLiteral("ipopt")));
    QVERIFY(!rti->isEnabled());
    rti->setChecked(true);
    QVERIFY(!w.currentSolverOptions().riccati.realTimeIteration);  // Ipopt has none
    combo->setCurrentIndex(combo->findData(QStringLiteral("riccati")));
    QVERIFY(rti->isEnabled());
    QVERIFY(w.currentSolverOptions().riccati.realTimeIteration);
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Region);
    QSignalSpy done(w.session(), &gui::RunSession::finished);
    w.setSpeedIndex(4);
    w.runAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 120000);
    const auto& records = w.session()->records(0);
    QVERIFY(records.size() > 10);
    QCOMPARE(records[5].solve.iterations, 1);
    QVERIFY(records[5].solve.prepareMs > 0.0);
    const RunMetrics m = computeMetrics(w.session()->scenario(0), records, w.session()->outcome(0));
    QCOMPARE(m.failures, 0);
    QVERIFY2(m.finalPositionError < 0.05, qPrintable(QString::number(m.finalPositionError)));
  }

  // The time limit per solve is typed in ms; 0 leaves core's default (none on the simulator), a
  // negative one is refused like any other invalid field.
  void timeLimitReachesRunsAndValidates() {
    gui::MainWindow w;
    widgets::NumberField* f = w.controllerPanel()->field("time_limit");
    QVERIFY(f);
    QCOMPARE(w.currentSolverOptions().timeLimit, 0.0);
    test::typeInto(f, "50");
    QCOMPARE(w.currentSolverOptions().timeLimit, 0.05);
    QVERIFY(w.validationErrors().isEmpty());
    test::typeInto(f, "-5");
    QVERIFY(!w.validationErrors().isEmpty());
    QVERIFY(!w.runAction()->isEnabled());
  }

  // An Ipopt options file reaches the runs; one with an option Ipopt does not know keeps
  // Run disabled and names the option and its line, and fixing the file enables Run again.
  void ipoptOptionsFileIsCheckedBeforeARun() {
    gui::MainWindow w;
    auto* nlp = w.findChild<QComboBox*>("solver");
    nlp->setCurrentIndex(nlp->findData(QStringLiteral("ipopt")));  // the file is Ipopt's
    auto* edit = w.findChild<QLineEdit*>("ipoptOptionsFile");
    QVERIFY(edit);
    QTemporaryDir dir;
    const QString path = dir.filePath("my.opt");
    const auto write = [&](const char* text) {
      QFile f(path);
      QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
      f.write(text);
      f.close();
      // A new modification time, so that the window checks the file again.
      QVERIFY(f.open(QIODevice::ReadWrite));
      f.setFileTime(QDateTime::currentDateTime().addSecs(++stamp_), QFileDevice::FileModificationTime);
    };
    write("max_iter 50\n");
    edit->setText(path);
    QCOMPARE(w.currentSolverOptions().ipopt.optionsFile, path.toStdString());
    QVERIFY2(w.validationErrors().isEmpty(), qPrintable(w.validationErrors().join("; ")));
    QVERIFY(w.runAction()->isEnabled());
    write("max_iter 50\nbarrier_magic 3\n");
    edit->setText(path + " ");  // an edit, as a user retyping the name makes
    QVERIFY(!w.runAction()->isEnabled());
    QVERIFY2(w.validationMessage().contains("barrier_magic") && w.validationMessage().contains("my.opt:2"),
             qPrintable(w.validationMessage()));
    write("max_iter 50\n");
    edit->setText(path);
    QVERIFY(w.runAction()->isEnabled());
    edit->clear();
    QVERIFY(w.currentSolverOptions().ipopt.optionsFile.empty());
  }

  void otherFieldsValidateToo() {
    gui::MainWindow w;
    auto* cp = w.controllerPanel();
    test::typeInto(cp->field("N"), "2.5");
    QVERIFY(!w.runAction()->isEnabled());
    QVERIFY(w.validationMessage().contains("whole number"));
    // The file format's limits (core/scenario/limits.hpp): what the app accepts it can save
    // and load again.
    test::typeInto(cp->field("N"), "5000");
    QVERIFY(!w.runAction()->isEnabled());
    QVERIFY2(w.validationMessage().contains("N: must be <= 2000"), qPrintable(w.validationMessage()));
    test::typeInto(cp->field("N"), "30");
    test::typeInto(w.experimentPanel()->field("goalX"), "20000");
    QVERIFY(!w.runAction()->isEnabled());
    test::typeInto(w.experimentPanel()->field("goalX"), "2");
    test::typeInto(w.experimentPanel()->field("duration"), "100000");
    QVERIFY(!w.runAction()->isEnabled());
    test::typeInto(cp->field("dt"), "0.001");
    test::typeInto(w.experimentPanel()->field("duration"), "80000");
    QVERIFY2(w.validationMessage().contains("limit of"), qPrintable(w.validationMessage()));
    test::typeInto(cp->field("dt"), "0.3");
    test::typeInto(w.experimentPanel()->field("duration"), "30");
    QVERIFY(w.runAction()->isEnabled());
    test::typeInto(cp->field("v_max"), "-0.1");  // 0 must lie in (21)
    QVERIFY(!w.runAction()->isEnabled());
    // Messages name the field as the panel does, not by its code name.
    QVERIFY2(w.validationMessage().contains("v max (m/s)") && !w.validationMessage().contains("v_max"),
             qPrintable(w.validationMessage()));
    test::typeInto(cp->field("v_max"), "0.6");
    test::typeInto(w.experimentPanel()->field("duration"), "-3");
    QVERIFY(!w.runAction()->isEnabled());
    QVERIFY(w.validationMessage().contains("duration"));
    test::typeInto(w.experimentPanel()->field("duration"), "30");
    QVERIFY(w.runAction()->isEnabled());
    QVERIFY(w.controllerPanel()->findChild<QLabel*>("horizonLabel")->text().startsWith("T = 9.00"));
  }
};

WMR_GUI_TEST_MAIN(TestGuiController)
#include "test_gui_controller.moc"
