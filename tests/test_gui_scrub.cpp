// Scrubbing a finished or paused run: the slider, the arrow keys and a click on a
// time plot move one cursor, and the map's robot and horizon, the region view and a line on
// every time plot show that step's record.
#include <QAction>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QtTest>

#include "app/gui/main_window.hpp"
#include "app/gui/scrubber.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/editors/number_field.hpp"
#include "widgets/map/map_view.hpp"
#include "widgets/model/step_cursor.hpp"
#include "widgets/plots/time_plot.hpp"
#include "widgets/plots/time_plots_panel.hpp"
#include "widgets/stability/region_view.hpp"
#include "widgets/stability/stability_panel.hpp"

#include "tests/gui_run_support.hpp"
#include "tests/gui_test_support.hpp"

using namespace wmr;
using wmr::test::finished;
using wmr::test::kFullSpeed;
using wmr::test::runToEnd;
using gui::RunSession;

namespace {


// The map shows record k's plan of lane `lane`, the region view its terminal error.
void showsRecord(gui::MainWindow& w, int lane, int k) {
  const StepRecord& r = w.session()->records(lane).at(std::size_t(k));
  const QVector<QPointF> h = w.mapView()->horizon(lane);
  QCOMPARE(h.size(), qsizetype(r.solve.predictedStates.size()));
  for (qsizetype j = 0; j < h.size(); ++j) {
    QCOMPARE(h[j].x(), r.solve.predictedStates[std::size_t(j)](0));
    QCOMPARE(h[j].y(), r.solve.predictedStates[std::size_t(j)](1));
  }
  const auto term = w.stabilityPanel()->region()->shownTerminal(lane);
  QVERIFY(term.has_value());
  QCOMPARE(term->x(), r.solve.predictedErrors.back()(0));
  QCOMPARE(term->y(), r.solve.predictedErrors.back()(1));
  for (const widgets::TimePlot* p : w.timePlots()->plots()) {
    QVERIFY(p->stepLine().has_value());
    QCOMPARE(*p->stepLine(), r.t);
  }
}

}  // namespace

class TestGuiScrub : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void seekingShowsThatStepsPlan() {
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    gui::Scrubber* s = w.scrubber();
    QVERIFY(!s->slider()->isEnabled());  // nothing to scrub before a run
    runToEnd(w);
    const int n = int(w.session()->records(0).size());
    QVERIFY(n > 20);
    QVERIFY(s->enabled());
    QVERIFY(s->slider()->isEnabled());
    QCOMPARE(s->slider()->maximum(), n - 1);
    // At the end the views show the last step, with no line marking it.
    QVERIFY(s->cursor()->live());
    QVERIFY(!w.timePlots()->plots().front()->stepLine());

    // The slider.
    const int k = 13;  // t = 3.9 s
    s->slider()->setValue(k);
    QCOMPARE(s->cursor()->step(), k);
    for (int lane = 0; lane < 2; ++lane) showsRecord(w, lane, k);
    QVERIFY2(s->label()->text().contains("t = 3.90 s"), qPrintable(s->label()->text()));

    // The arrow keys, from wherever the focus is in the window (not a text field).
    w.mapView()->setFocus();
    QTest::keyClick(w.mapView(), Qt::Key_Right);
    QCOMPARE(s->cursor()->step(), k + 1);
    QCOMPARE(s->slider()->value(), k + 1);
    showsRecord(w, 0, k + 1);
    QTest::keyClick(w.mapView(), Qt::Key_Left);
    QTest::keyClick(w.mapView(), Qt::Key_Left);
    QCOMPARE(s->cursor()->step(), k - 1);
    showsRecord(w, 1, k - 1);
    QTest::keyClick(w.mapView(), Qt::Key_Home);
    QCOMPARE(s->cursor()->step(), 0);
    showsRecord(w, 0, 0);
    QTest::keyClick(w.mapView(), Qt::Key_Left);  // stays at the first step
    QCOMPARE(s->cursor()->step(), 0);
    QTest::keyClick(w.mapView(), Qt::Key_End);
    QCOMPARE(s->cursor()->step(), n - 1);
    showsRecord(w, 0, n - 1);

    // A text field keeps its arrows.
    auto* q11 = w.controllerPanel()->field("q11");
    q11->setFocus();
    q11->setCursorPosition(0);
    QTest::keyClick(q11, Qt::Key_Right);
    QCOMPARE(q11->cursorPosition(), 1);
    QCOMPARE(s->cursor()->step(), n - 1);

    // A click on a time plot seeks to the step nearest the time clicked; a drag follows.
    widgets::TimePlot* plot = w.timePlots()->plots()[2];
    plot->replot();
    const double t = w.session()->records(0)[20].t;
    const QPoint at(qRound(plot->xAxis->coordToPixel(t)), plot->axisRect()->rect().center().y());
    QTest::mouseClick(plot, Qt::LeftButton, {}, at);
    QCOMPARE(s->cursor()->step(), 20);
    showsRecord(w, 0, 20);
    const double t2 = w.session()->records(0)[8].t;
    const QPoint to(qRound(plot->xAxis->coordToPixel(t2)), at.y());
    QTest::mousePress(plot, Qt::LeftButton, {}, at);
    QMouseEvent move(QEvent::MouseMove, QPointF(to), plot->mapToGlobal(QPointF(to)), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(plot, &move);
    QCOMPARE(s->cursor()->step(), 8);
    QTest::mouseRelease(plot, Qt::LeftButton, {}, to);
    showsRecord(w, 1, 8);
    // Seeking does not pan the plot.
    QCOMPARE(plot->xAxis->range().lower, 0.0);
  }

  // Paused: the steps so far can be scrubbed; Step shows the new latest step again.
  void pausedRunScrubsAndStepFollows() {
    gui::MainWindow w;
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Region);
    w.show();
    gui::Scrubber* s = w.scrubber();
    for (int i = 0; i < 5; ++i) {
      const int before = int(w.session()->traces().traces[0].size());
      w.stepAction()->trigger();
      QTRY_VERIFY_WITH_TIMEOUT(w.session()->traces().traces[0].size() == before + 1, 60000);
    }
    QVERIFY(w.session()->state() == RunSession::State::Paused);
    QVERIFY(s->enabled());
    QCOMPARE(s->cursor()->steps(), 5);
    s->cursor()->seek(1);
    QCOMPARE(w.mapView()->horizon(0).size(), qsizetype(w.session()->scenario(0).N + 1));
    const auto& tr = w.session()->traces().traces[0];
    QCOMPARE(w.mapView()->horizon(0).front().x(), tr.planX[1].front());
    QCOMPARE(*w.timePlots()->plots()[0]->stepLine(), tr.t[1]);
    w.stepAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w.session()->traces().traces[0].size() == 6, 60000);
    QVERIFY(s->cursor()->live());
    QCOMPARE(s->cursor()->step(), 5);
    QVERIFY(!w.timePlots()->plots()[0]->stepLine());
    QCOMPARE(w.mapView()->horizon(0).back().x(), tr.planX[5].back());
    // Running: nothing to scrub, arrows do nothing.
    w.runAction()->trigger();
    QVERIFY(!s->enabled());
    QVERIFY(!s->slider()->isEnabled());
    w.stop();
    QTRY_VERIFY_WITH_TIMEOUT(w.session()->state() == RunSession::State::Finished, 60000);
    QVERIFY(s->enabled());
  }

  void stepCursorRules() {
    widgets::StepCursor c;
    QSignalSpy moved(&c, &widgets::StepCursor::stepChanged);
    QCOMPARE(c.step(), -1);
    c.setSteps(3);
    QCOMPARE(c.step(), 2);  // live: the latest
    c.seek(-5);
    QCOMPARE(c.step(), 0);
    QVERIFY(!c.live());
    c.setSteps(10);
    QCOMPARE(c.step(), 0);  // resting stays
    c.seek(99);
    QCOMPARE(c.step(), 9);
    c.setSteps(4);
    QCOMPARE(c.step(), 3);  // clamped to a shorter run
    c.follow();
    QVERIFY(c.live());
    QCOMPARE(c.step(), 3);
    QCOMPARE(moved.count(), 4);  // setSteps(3), seek(-5), seek(99), setSteps(4)
  }
};

WMR_GUI_TEST_MAIN(TestGuiScrub)
#include "test_gui_scrub.moc"
