// Guided lessons in the app and driving by hand: a lesson written only as files in a
// temporary folder is opened, stepped through (its setups reach the panels, its highlights
// are drawn), its check fails with hints and then passes, its question is answered wrong and
// right and judged by the run after it, the progress is saved and resumed in a new window,
// the report is exported, and a malformed lesson is refused with its file, field and reason,
// the app unchanged. Driving by hand: the arrow keys and the pad's buttons move the robot
// on the simulator, the error state follows it, letting go slows it to a stop.
#include <QButtonGroup>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QRadioButton>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QToolButton>
#include <cmath>

#include "app/gui/hand_drive.hpp"
#include "app/gui/lesson_dock.hpp"
#include "app/gui/lesson_library.hpp"
#include "app/gui/main_window.hpp"
#include "tests/gui_test_support.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/number_field.hpp"
#include "widgets/lesson/highlight_frame.hpp"
#include "widgets/lesson/lesson_panel.hpp"
#include "widgets/map/map_view.hpp"

using namespace wmr;
using namespace wmr::gui;
using widgets::DesignChoice;

namespace {

// Two steps: a check on the horizon with two hints, then a prediction that a short run judges.
const char* kManifest = R"({
  "format": "wmr-nmpc-lesson/1",
  "id": "gui-test",
  "title": "A lesson of the GUI suite",
  "summary": "Two steps",
  "steps": [
    { "id": "horizon", "title": "A short horizon", "text": "01-horizon.md",
      "setup": { "scenario": "forward-90", "design": "equality", "params": {"dt": 0.1},
                 "highlight": ["map", "errors"] },
      "check": { "task": "Make the horizon N at most 20 steps.",
                 "pass_when": {"all": [{"param": "N", "at_most": 20}, {"unchanged": ["r11", "r22"]}]},
                 "hints": ["Open the Controller panel.", "Type 15 into N."],
                 "success": "A short horizon it is." } },
    { "id": "predict", "title": "Three seconds", "text": "02-predict.md",
      "setup": { "scenario": "forward-90", "design": "region", "params": {"N": 10}, "duration": 3,
                 "solver": "riccati", "highlight": ["metrics"] },
      "question": { "prompt": "Where is the robot after 3 s?",
                    "choices": [ {"text": "far from the goal: at 0.6 m/s at most, and with a turn to make on the way, three seconds are not enough to cover the 2.8 m to it", "correct_if": {"metric": "e_mm", "above": 100}},
                                 {"text": "at the goal", "correct_if": {"metric": "e_mm", "at_most": 100}} ],
                    "explanation": "At 0.6 m/s it cannot cover 2.8 m in 3 s." } }
  ]
})";

bool writeText(const QString& path, const QByteArray& text) {
  QDir().mkpath(QFileInfo(path).absolutePath());
  QFile f(path);
  return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(text) == text.size();
}

bool writeLesson(const QString& dir, const QByteArray& manifest = kManifest) {
  QImage goal(8, 8, QImage::Format_RGB32);
  goal.fill(Qt::red);
  QDir().mkpath(dir + "/img");
  return writeText(dir + "/lesson.json", manifest) &&
         writeText(dir + "/01-horizon.md", "# Horizon\n\nThe horizon is T = N dt, x_{k+1}. ![goal](img/goal.png)\n") &&
         writeText(dir + "/02-predict.md", "# Predict\n\nRun for three seconds.\n") && goal.save(dir + "/img/goal.png");
}

QString labelText(const QWidget* w, const char* name) {
  const auto* l = w->findChild<QLabel*>(name);
  return l ? l->text() : QStringLiteral("<no %1>").arg(name);
}
bool labelShown(const QWidget* w, const char* name) {
  const auto* l = w->findChild<QLabel*>(name);
  return l && !l->isHidden();
}

}  // namespace

class TestGuiLessons : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString lesson_;

 private slots:
  void initTestCase() {
    test::isolateSettings();
    QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).removeRecursively();
    QVERIFY(dir_.isValid());
    lesson_ = dir_.filePath("gui-test");
    QVERIFY(writeLesson(lesson_));
  }

  void handDrivingFollowsTheKeys() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    HandDrive* drive = w.handDrive();
    QVERIFY(drive->setActive(true));
    QVERIFY(drive->dock()->isVisible());
    QVERIFY(w.session()->active());
    const auto& traces = w.session()->traces().traces;
    QCOMPARE(int(traces.size()), 1);
    QTRY_VERIFY_WITH_TIMEOUT(!w.session()->traces().traces[0].x.isEmpty(), 10000);
    const auto& t = w.session()->traces().traces[0];
    const double x0 = t.x.front(), y0 = t.y.front();
    const double e0 = std::hypot(t.xe.front(), t.ye.front());
    QVERIFY(drive->target() == Control(0.0, 0.0));

    // Up held: the target rises, the robot drives off and its error (3) changes.
    QTest::keyPress(w.mapView(), Qt::Key_Up);
    QVERIFY(drive->target()(0) > 0.0);
    QTRY_VERIFY_WITH_TIMEOUT(std::hypot(t.x.back() - x0, t.y.back() - y0) > 0.05, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(std::hypot(t.xe.back(), t.ye.back()) - e0) > 0.05, 20000);
    QVERIFY(t.v.back() > 0.0);
    // Let go: the target is zero at once, the robot slows to a stop.
    QTest::keyRelease(w.mapView(), Qt::Key_Up);
    QCOMPARE(drive->target()(0), 0.0);
    QTRY_VERIFY_WITH_TIMEOUT(w.session()->traces().traces[0].v.back() == 0.0, 20000);
    for (double v : w.session()->traces().traces[0].v) QVERIFY(v >= -0.25 && v <= 0.6);

    // The pad's buttons, for a projector: left turns while held.
    QTest::mousePress(drive->pad()->button(widgets::DrivePad::Direction::Left), Qt::LeftButton);
    QVERIFY(drive->target()(1) > 0.0);
    QTRY_VERIFY_WITH_TIMEOUT(w.session()->traces().traces[0].omega.back() > 0.0, 20000);
    QTest::mouseRelease(drive->pad()->button(widgets::DrivePad::Direction::Left), Qt::LeftButton);
    QCOMPARE(drive->target()(1), 0.0);

    // Leaving the mode stops the robot's run.
    drive->action()->trigger();
    QVERIFY(!drive->active());
    QTRY_VERIFY_WITH_TIMEOUT(!w.session()->active(), 10000);
  }

  // A student who opens the app sees the lessons beside Run: the button's menu lists the
  // shipped lessons by title, and one of them opens the lesson panel at its first step.
  void lessonsButtonOpensAShippedLesson() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* button = w.findChild<QToolButton*>("lessonsButton");
    QVERIFY(button);
    QVERIFY(button->isVisible());
    QVERIFY(QRect(QPoint(0, 0), w.size()).contains(QRect(button->mapTo(&w, QPoint(0, 0)), button->size())));
    QMenu* menu = button->menu();
    QVERIFY(menu);
    emit menu->aboutToShow();
    QStringList titles;
    for (QAction* a : menu->actions()) titles << a->text();
    QVERIFY2(titles.contains("The robot and its error"), qPrintable(titles.join(" | ")));
    QVERIFY2(titles.contains("Real time"), qPrintable(titles.join(" | ")));
    menu->actions().front()->trigger();
    QVERIFY(w.lessonDock()->isVisible());
    QCOMPARE(w.lessonDock()->progress().step, 0);
    w.lessonDock()->closeLesson();
  }

  void stepsThroughALesson() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    LessonDock* d = w.lessonDock();
    widgets::LessonPanel* panel = d->panel();
    QVERIFY(!d->isVisible());
    QCOMPARE(d->openLesson(lesson_), QString());
    QVERIFY(d->isVisible());
    QCOMPARE(d->progress().step, 0);
    QVERIFY(labelText(panel, "lessonStepLabel").startsWith("Step 1 of 2"));
    QVERIFY(panel->text()->toPlainText().contains("The horizon is"));
    // The help's equations: x_{k+1} set with a subscript, no braces left.
    QVERIFY(panel->text()->toPlainText().contains("xk+1"));
    QVERIFY(!panel->text()->toPlainText().contains("_{"));
    // The setup reached the panels; the highlights are drawn over the map and the error plots.
    QCOMPARE(*w.controllerPanel()->field("dt")->value(), 0.1);
    QCOMPARE(w.controllerPanel()->designChoice(), DesignChoice::Equality);
    QCOMPARE(d->highlighted(), QStringList({"map", "errors"}));
    QCOMPARE(d->highlightFrames().size(), 3);
    QCOMPARE(d->highlightFrames().front()->target(), static_cast<QWidget*>(w.mapView()));
    QVERIFY(d->highlightFrames().front()->isVisible());
    QVERIFY(!panel->nextButton()->isHidden() && panel->nextButton()->isEnabled());
    QVERIFY(!panel->backButton()->isEnabled());

    // The check fails (forward-90's N is 30): a hint per failed try.
    QVERIFY(!labelShown(panel, "lessonHints"));
    panel->checkButton()->click();
    QTRY_VERIFY_WITH_TIMEOUT(!d->checking(), 10000);
    QVERIFY(!d->progress().steps[0].checkPassed);
    QCOMPARE(d->progress().steps[0].tries, 1);
    QVERIFY(labelText(panel, "lessonCheckWhy").contains("N"));
    QVERIFY(labelText(panel, "lessonHints").contains("Open the Controller panel."));
    QVERIFY(!labelText(panel, "lessonHints").contains("Type 15"));
    panel->checkButton()->click();
    QTRY_VERIFY_WITH_TIMEOUT(!d->checking(), 10000);
    QVERIFY(labelText(panel, "lessonHints").contains("Type 15 into N."));
    QVERIFY(!labelShown(panel, "lessonSuccess"));
    // Then it passes.
    test::typeInto(w.controllerPanel()->field("N"), "15");
    panel->checkButton()->click();
    QTRY_VERIFY_WITH_TIMEOUT(!d->checking(), 10000);
    QVERIFY(d->progress().steps[0].checkPassed);
    QCOMPARE(d->progress().steps[0].tries, 3);
    QVERIFY(labelShown(panel, "lessonSuccess"));
    QVERIFY(labelText(panel, "lessonSuccess").contains("A short horizon it is."));

    // Next: the second step's setup, and a question answered wrong before the run.
    panel->nextButton()->click();
    QCOMPARE(d->progress().step, 1);
    QCOMPARE(w.controllerPanel()->designChoice(), DesignChoice::Region);
    QCOMPARE(*w.controllerPanel()->field("N")->value(), 10.0);
    QCOMPARE(w.currentScenario().duration, 3.0);
    QVERIFY(w.currentSolverOptions().solver == SolverKind::Riccati);
    QCOMPARE(d->highlighted(), QStringList({"metrics"}));
    auto* wrong = panel->findChild<QRadioButton*>("lessonChoice1");
    QVERIFY(wrong && labelText(panel, "lessonChoiceText1") == "at the goal");
    // A long choice wraps: it asks the panel for less width than its text's one line (a radio
    // button's own text never wraps, and widened the panel past its dock).
    auto* longChoice = panel->findChild<QLabel*>("lessonChoiceText0");
    QVERIFY(longChoice && longChoice->wordWrap());
    QVERIFY(longChoice->parentWidget()->minimumSizeHint().width() <
            QFontMetrics(longChoice->font()).horizontalAdvance(longChoice->text()) / 3);
    // Its text selects it, as a radio button's own text would.
    QTest::mouseClick(panel->findChild<QLabel*>("lessonChoiceText0"), Qt::LeftButton);
    QVERIFY(panel->findChild<QRadioButton*>("lessonChoice0")->isChecked());
    wrong->click();
    panel->answerButton()->click();
    QCOMPARE(d->progress().steps[1].choice, std::optional<int>(1));
    QVERIFY(!d->progress().steps[1].answered);
    QVERIFY(labelText(panel, "lessonVerdict").contains("Now run it"));
    runToEnd(w);
    QTRY_VERIFY_WITH_TIMEOUT(d->progress().steps[1].answered, 10000);
    QVERIFY(!d->progress().steps[1].correct);
    QVERIFY(labelText(panel, "lessonVerdict").startsWith("Not quite"));
    QVERIFY(labelText(panel, "lessonVerdict").contains("final |e| = "));
    QVERIFY(labelShown(panel, "lessonExplanation"));
    QVERIFY(!panel->answerButton()->isEnabled());  // judged: locked

    // Restart: the first step again, nothing answered; then the right answer.
    d->restart();
    QCOMPARE(d->progress().step, 0);
    QVERIFY(!d->progress().steps[0].checkPassed && !d->progress().steps[1].choice);
    d->next();
    auto* right = panel->findChild<QRadioButton*>("lessonChoice0");
    QVERIFY(right && !right->isChecked() && right->isEnabled());
    right->click();
    panel->answerButton()->click();
    runToEnd(w);
    QTRY_VERIFY_WITH_TIMEOUT(d->progress().steps[1].answered, 10000);
    QVERIFY(d->progress().steps[1].correct);
    QVERIFY(labelText(panel, "lessonVerdict").startsWith("Right"));
    QVERIFY(QFile::exists(progressPath("gui-test")));
  }

  // The previous test left the lesson at its second step, answered right: a new window
  // resumes there.
  void progressResumesInANewWindow() {
    MainWindow w;
    w.show();
    LessonDock* d = w.lessonDock();
    QCOMPARE(d->openLesson(lesson_), QString());
    QCOMPARE(d->progress().step, 1);
    QCOMPARE(d->progress().steps[1].choice, std::optional<int>(0));
    QVERIFY(d->progress().steps[1].answered && d->progress().steps[1].correct);
    QVERIFY(labelText(d->panel(), "lessonVerdict").startsWith("Right"));
    QVERIFY(d->panel()->findChild<QRadioButton*>("lessonChoice0")->isChecked());
    QCOMPARE(w.controllerPanel()->designChoice(), DesignChoice::Region);  // the step's setup again
  }

  void reportExported() {
    MainWindow w;
    LessonDock* d = w.lessonDock();
    QCOMPARE(d->openLesson(lesson_), QString());
    const QString md = dir_.filePath("report.md"), pdf = dir_.filePath("report.pdf");
    d->exportReport(md, "Ada Lovelace");
    QFile f(md);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(f.readAll());
    QVERIFY(text.contains("Ada Lovelace"));
    QVERIFY(text.contains("A lesson of the GUI suite"));
    QVERIFY(text.contains("far from the goal:"));  // the answer given
    d->exportReport(pdf, "Ada Lovelace");
    QFile p(pdf);
    QVERIFY(p.open(QIODevice::ReadOnly));
    QVERIFY(p.read(5) == "%PDF-");
    QVERIFY(p.size() > 500);
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, d->exportReport(dir_.filePath("no/such/dir/report.md"), "Ada"));
  }

  void malformedLessonIsRefused() {
    MainWindow w;
    LessonDock* d = w.lessonDock();
    QCOMPARE(d->openLesson(lesson_), QString());
    const int step = d->progress().step;
    const double n = *w.controllerPanel()->field("N")->value();
    const QString bad = dir_.filePath("bad");
    QByteArray manifest(kManifest);
    manifest.replace("\"id\": \"gui-test\"", "\"id\": \"bad\"");
    manifest.replace("\"metric\": \"e_mm\", \"above\"", "\"metric\": \"e_m\", \"above\"");
    QVERIFY(writeLesson(bad, manifest));
    const QString e = d->openLesson(bad);
    QVERIFY2(e.contains(bad + "/lesson.json"), qPrintable(e));
    QVERIFY2(e.contains("steps[1].question.choices[0].correct_if.metric"), qPrintable(e));
    QVERIFY2(e.contains("unknown metric 'e_m'"), qPrintable(e));
    // Nothing changed: the open lesson, its step, the panels.
    QCOMPARE(QString::fromStdString(d->lesson().id), QString("gui-test"));
    QCOMPARE(d->progress().step, step);
    QCOMPARE(*w.controllerPanel()->field("N")->value(), n);
    QVERIFY(!QFile::exists(progressPath("bad")));
  }

 private:
  static void runToEnd(MainWindow& w) {
    w.setSpeedIndex(4);
    w.run();
    QVERIFY(w.session()->active());
    QTRY_VERIFY_WITH_TIMEOUT(w.session()->state() == RunSession::State::Finished, 60000);
  }
};

WMR_GUI_TEST_MAIN(TestGuiLessons)
#include "test_gui_lessons.moc"
