// Editing as a user expects: a paused run takes the controller's edits from its next step
// (marked in the plots and the log), undo never greys the panels, a control that does not
// apply is not ticked, Save overwrites and Save As asks, F5 runs from a text field, and the
// status line shows long messages whole.
#include <QAction>
#include <QComboBox>
#include <QCheckBox>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>
#include <cmath>
#include <functional>
#include <map>

#include "app/gui/main_window.hpp"
#include "app/gui/settings_undo.hpp"
#include "app/gui/study_dock.hpp"
#include "core/settings/scenario_document.hpp"
#include "core/scenario/catalogue.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/editors/number_field.hpp"
#include "widgets/plots/time_plot.hpp"
#include "widgets/plots/time_plots_panel.hpp"
#include "widgets/study/study_panel.hpp"

#include "tests/gui_run_support.hpp"
#include "tests/gui_test_support.hpp"

using namespace wmr;
using gui::RunSession;
using wmr::test::finished;
using wmr::test::kFullSpeed;

namespace {

// Every combo box of the Experiment and Controller panels and whether it takes input.
std::map<QString, bool> comboStates(const gui::MainWindow& w) {
  std::map<QString, bool> out;
  for (QWidget* p : {static_cast<QWidget*>(w.experimentPanel()), static_cast<QWidget*>(w.controllerPanel())})
    for (const QComboBox* c : p->findChildren<QComboBox*>())
      out[p->objectName() + "/" + c->objectName() + QString::number(quintptr(c))] = c->isEnabled();
  return out;
}

// Watches for a modal file dialog while `action` runs, and rejects it: whether one asked.
bool asksForAFile(const std::function<void()>& action) {
  bool asked = false;
  QTimer poll;
  poll.setInterval(20);
  QObject::connect(&poll, &QTimer::timeout, [&] {
    if (auto* d = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
      asked = true;
      d->reject();
    }
  });
  poll.start();
  action();
  return asked;
}

QAction* actionNamed(const gui::MainWindow& w, const char* name) { return w.findChild<QAction*>(name); }

// Whether a label shows its whole text: the height its words need at its width is there.
bool showsWhole(const QLabel* l) {
  const QRect need = l->fontMetrics().boundingRect(QRect(0, 0, l->contentsRect().width(), 100000),
                                                   Qt::TextWordWrap, l->text());
  return need.height() <= l->contentsRect().height() && need.width() <= l->contentsRect().width();
}

// One time, t, to within the log's 1e-12 s (a log reads "0.9" back, the run had 3 x 0.3).
bool onlyAt(const QVector<double>& times, double t) { return times.size() == 1 && std::abs(times[0] - t) < 1e-9; }

QString readFile(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll());
}

}  // namespace

class TestGuiEditing : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  // Three steps on Ipopt with N = 30, then N = 20 on the structured solver typed while
  // paused: the next step is the new controller's, its horizon 21 states, a dashed line in
  // every time plot at its time, and the log names it.
  void pausedEditsApplyFromTheNextStep() {
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* c = w.controllerPanel();
    c->setDesignChoice(widgets::DesignChoice::Equality);
    auto* solver = w.findChild<QComboBox*>("solver");
    solver->setCurrentIndex(solver->findData(QStringLiteral("ipopt")));
    test::typeInto(w.experimentPanel()->field("duration"), "3");
    for (int k = 1; k <= 3; ++k) {
      w.stepAction()->trigger();
      QTRY_COMPARE_WITH_TIMEOUT(w.session()->traces().traces[0].size(), k, 30000);
    }
    QVERIFY(w.session()->state() == RunSession::State::Paused);
    // Paused: the controller takes edits, except what the run is made of, which says why.
    QVERIFY(c->isEnabled());
    QVERIFY(c->field("N")->isEnabled() && c->field("q11")->isEnabled() && solver->isEnabled());
    QVERIFY(!c->field("dt")->isEnabled());
    QVERIFY(c->field("dt")->toolTip().contains("Fixed until the run ends"));
    QVERIFY(!c->field("v_max")->isEnabled());
    QVERIFY(!w.experimentPanel()->isEnabled());
    QVERIFY(w.experimentPanel()->toolTip().contains("stop the run"));
    QVERIFY(w.findChild<QLabel*>("pausedNote")->isVisible());
    QVERIFY(w.validationMessage().contains("apply from the next step"));

    test::typeInto(c->field("N"), "20");
    solver->setCurrentIndex(solver->findData(QStringLiteral("riccati")));
    QVERIFY(w.stepAction()->isEnabled());
    w.stepAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(w.session()->traces().traces[0].size(), 4, 30000);
    const widgets::RunTrace& tr = w.session()->traces().traces[0];
    QVERIFY(onlyAt(tr.controllerChanges, 0.9));
    QCOMPARE(int(tr.planX[2].size()), 31);
    QCOMPARE(int(tr.planX[3].size()), 21);
    QTRY_VERIFY_WITH_TIMEOUT(!w.timePlots()->plots().front()->eventLines().isEmpty(), 5000);
    for (const widgets::TimePlot* p : w.timePlots()->plots()) QVERIFY(onlyAt(p->eventLines(), 0.9));

    // Running: everything locked again.
    QSignalSpy done(w.session(), &RunSession::finished);
    w.setSpeedIndex(kFullSpeed);
    w.runAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 120000);
    QCOMPARE(int(w.session()->records(0).size()), 10);
    QVERIFY(w.session()->records(0)[3].controllerChanged);
    QVERIFY(c->field("dt")->isEnabled());
    QVERIFY(!c->field("dt")->toolTip().contains("Fixed until the run ends"));

    QTemporaryDir dir;
    const QString path = dir.filePath("edited.csv");
    w.exportCsv(path);
    const QString log = readFile(path);
    QVERIFY2(log.contains("# controller.change.1: k=3; t=0.9; design=equality; N=20;"), qPrintable(log.left(3000)));
    QVERIFY(log.contains("solver=riccati"));
    QVERIFY(log.contains("# controller.N: 30"));  // the run's start
    // Opened again, the run shows where its controller changed.
    QCOMPARE(w.openRun({path}), QString());
    QVERIFY(onlyAt(w.session()->traces().traces[0].controllerChanges, 0.9));
    QTRY_VERIFY_WITH_TIMEOUT(onlyAt(w.timePlots()->plots().front()->eventLines(), 0.9), 5000);
  }

  // A compare run keeps its two designs, and a run of one design cannot become a compare run.
  void designsThatCannotApplySayWhy() {
    gui::MainWindow w;
    auto* design = w.findChild<QComboBox*>("design");
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Compare);
    w.stepAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(w.session()->traces().traces[1].size(), 1, 30000);
    QVERIFY(!design->isEnabled());
    QVERIFY(design->toolTip().contains("compare run keeps its two designs"));
    w.stopAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(finished(w), 30000);
    QVERIFY(design->isEnabled());

    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Region);
    w.stepAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(w.session()->traces().traces[0].size(), 1, 30000);
    QVERIFY(design->isEnabled());
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Compare);
    QVERIFY(!w.runAction()->isEnabled());
    QVERIFY(!w.stepAction()->isEnabled());
    QVERIFY2(w.validationMessage().contains("cannot become a compare run"), qPrintable(w.validationMessage()));
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Equality);
    QVERIFY(w.runAction()->isEnabled());
    w.stepAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(w.session()->traces().traces[0].size(), 2, 30000);
    QVERIFY(onlyAt(w.session()->traces().traces[0].controllerChanges, 0.3));
    w.stopAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(finished(w), 30000);
  }

  // Start a run, pick a Study preset, Esc, Ctrl+Z, Ctrl+Shift+Z: the panels' combo boxes
  // take input as before the run (undo restores values, never the enabled state).
  void undoAfterARunAndAStudyPresetKeepsThePanelsAlive() {
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const auto before = comboStates(w);
    w.setSpeedIndex(0);  // real time: the run is still going when the preset is picked
    w.runAction()->trigger();
    QVERIFY(w.session()->active());
    QVERIFY(!w.controllerPanel()->isEnabled());
    // One whose scenario differs from forward-90's, so that it is an edit to undo.
    w.studyDock()->panel()->presetBox()->setCurrentIndex(3);
    QVERIFY(w.currentScenario().name != "forward-90");
    QSignalSpy done(w.session(), &RunSession::finished);
    QTest::keyClick(&w, Qt::Key_Escape);
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 30000);
    const auto preset = comboStates(w);  // the preset's goal may leave a choice greyed
    QVERIFY(w.undoAction()->isEnabled());
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(comboStates(w), before);
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(comboStates(w), preset);
    QVERIFY(w.controllerPanel()->isEnabled() && w.experimentPanel()->isEnabled());
  }

  // Ipopt has no real-time iteration: switching to it unticks the box.
  void rtiIsUntickedWhereItDoesNotApply() {
    gui::MainWindow w;
    auto* solver = w.findChild<QComboBox*>("solver");
    auto* rti = w.findChild<QCheckBox*>("rti");
    solver->setCurrentIndex(solver->findData(QStringLiteral("riccati")));
    rti->setChecked(true);
    QVERIFY(w.currentSolverOptions().riccati.realTimeIteration);
    solver->setCurrentIndex(solver->findData(QStringLiteral("ipopt")));
    QVERIFY(!rti->isEnabled());
    QVERIFY(!rti->isChecked());
    QVERIFY(!w.currentSolverOptions().riccati.realTimeIteration);
    // Undo brings the structured solver back with its tick.
    w.undoAction()->trigger();
    QCOMPARE(solver->currentData().toString(), QString("riccati"));
    QVERIFY(rti->isChecked() && rti->isEnabled());
  }

  // Save overwrites the file opened or saved last; Save As, and Save with no file yet, ask.
  void saveOverwritesSaveAsAsks() {
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QAction* save = actionNamed(w, "saveAction");
    QAction* saveAs = actionNamed(w, "saveAsAction");
    QVERIFY(save && saveAs);
    QCOMPARE(save->shortcut(), QKeySequence(QKeySequence::Save));
    QCOMPARE(saveAs->shortcut(), QKeySequence(QKeySequence::SaveAs));
    QVERIFY(asksForAFile([&] { save->trigger(); }));  // a preset has no file yet
    QTemporaryDir dir;
    const QString path = dir.filePath("mine.wmr.json");
    QVERIFY(w.saveScenarioFile(path));
    test::typeInto(w.controllerPanel()->field("q22"), "3.5");
    QVERIFY(w.isWindowModified());
    w.activateWindow();  // the dialog took the activation with it
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QVERIFY(!asksForAFile([&] { QTest::keyClick(&w, Qt::Key_S, Qt::ControlModifier); }));
    QCOMPARE(loadScenarioDocument(path.toStdString()).scenario.weights.q22, 3.5);
    QVERIFY(!w.isWindowModified());
    test::typeInto(w.controllerPanel()->field("q22"), "4.5");
    QVERIFY(asksForAFile([&] { saveAs->trigger(); }));
    QCOMPARE(loadScenarioDocument(path.toStdString()).scenario.weights.q22, 3.5);  // rejected: unchanged
    // An opened file is the current one too; a preset afterwards is not.
    QVERIFY(w.openScenarioFile(path));
    test::typeInto(w.controllerPanel()->field("q22"), "2.5");
    QVERIFY(!asksForAFile([&] { save->trigger(); }));
    QCOMPARE(loadScenarioDocument(path.toStdString()).scenario.weights.q22, 2.5);
    w.applyScenario(*findScenario("forward-90"));
    QVERIFY(asksForAFile([&] { save->trigger(); }));
  }

  // F5 and Ctrl+Return run wherever the focus is; Space in a field is a space, and the
  // status line names the keys that work.
  void f5RunsWithTheFocusInAField() {
    gui::MainWindow w;
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Equality);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.runAction()->shortcuts().contains(QKeySequence(Qt::Key_F5)));
    QVERIFY(w.runAction()->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_Return)));
    QVERIFY(!w.validationMessage().contains("Space runs"));
    QVERIFY(w.validationMessage().contains("F5 runs"));
    QMenu* run = nullptr;
    for (QAction* a : w.menuBar()->actions())
      if (a->text().remove('&') == "Run") run = a->menu();
    QVERIFY(run && run->actions().contains(w.runAction()));
    QCOMPARE(w.runAction()->shortcut(), QKeySequence(Qt::Key_F5));  // the one the menu shows

    widgets::NumberField* q22 = w.controllerPanel()->field("q22");
    q22->setFocus();
    q22->setCursorPosition(q22->text().size());
    QTest::keyClick(q22, Qt::Key_Space);
    QVERIFY(q22->text().endsWith(' '));
    QVERIFY(!w.session()->active());
    QTest::keyClick(q22, Qt::Key_Backspace);
    QVERIFY(w.runAction()->isEnabled());
    w.setSpeedIndex(0);
    QTest::keyClick(q22, Qt::Key_F5);
    QVERIFY(w.session()->state() == RunSession::State::Running);
    w.stop();
    QTRY_VERIFY_WITH_TIMEOUT(finished(w), 30000);
    auto* goal = w.experimentPanel()->field("duration");
    goal->setFocus();
    QTest::keyClick(goal, Qt::Key_Return, Qt::ControlModifier);
    QVERIFY(w.session()->state() == RunSession::State::Running);
    w.stop();
    QTRY_VERIFY_WITH_TIMEOUT(finished(w), 30000);
  }

  // A message longer than the status bar is wide wraps, whole, left of the run state.
  void longStatusMessagesShowWhole() {
    gui::MainWindow w;
    w.resize(1100, 760);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const QString text =
        QStringLiteral("Run with failed solves. equality: completed with 12 failed solves (of 100) — "
                       "the controls of those steps came from the previous plan or a stop; "
                       "region: completed with 7 failed solves (of 100) — see the solver's "
                       "status column of the log and docs/user-guide.md for what to change");
    w.statusBar()->showMessage(text);
    auto* message = w.findChild<QLabel*>("statusMessage");
    auto* state = w.findChild<QLabel*>("runState");
    QVERIFY(message && state);
    QTRY_VERIFY_WITH_TIMEOUT(message->isVisible() && showsWhole(message), 5000);
    QCOMPARE(message->text(), text);
    QCOMPARE(message->toolTip(), text);
    QVERIFY(message->geometry().right() < state->geometry().left());
    w.statusBar()->clearMessage();
    QTRY_VERIFY(!message->isVisible());
    // The validation text too: many invalid fields make it long.
    for (const char* f : {"q11", "q22", "q33", "r11", "r22", "alpha", "beta"})
      test::typeInto(w.controllerPanel()->field(f), "abc");
    auto* validation = w.findChild<QLabel*>("validationMessage");
    QVERIFY(validation->text().size() > 200);
    QTRY_VERIFY_WITH_TIMEOUT(validation->isVisible() && showsWhole(validation), 5000);
    QVERIFY(validation->geometry().right() < state->geometry().left());
    QCOMPARE(validation->toolTip(), validation->text());
  }
};

WMR_GUI_TEST_MAIN(TestGuiEditing)
#include "test_gui_editing.moc"
