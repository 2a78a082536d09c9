// What the window shows is what it holds: a scenario change clears the previous run, Step
// moves the time plots as Run does, a dragged goal stays under the cursor, fields stay put,
// the status bar describes the scenario on the panels, a task switch keeps its preset.
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QScrollArea>
#include <QScrollBar>
#include <QScreen>
#include <QSettings>
#include <QLabel>
#include <QStatusBar>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QtTest>

#include "app/gui/main_window.hpp"
#include "core/scenario/catalogue.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/map/map_view.hpp"
#include "widgets/metrics/metrics_table.hpp"
#include "widgets/plots/time_plot.hpp"
#include "widgets/plots/time_plots_panel.hpp"

#include "tests/gui_run_support.hpp"
#include "tests/gui_test_support.hpp"

using namespace wmr;
using wmr::test::finished;
using wmr::test::kFullSpeed;
using wmr::test::runToEnd;
using gui::RunSession;

namespace {


// Shown, and the layout settled (the window fits its panels once after the first show).
bool showSettled(QWidget& w) {
  w.show();
  if (!QTest::qWaitForWindowExposed(&w)) return false;
  QTest::qWait(100);
  return true;
}

QPointF goalPixel(const widgets::MapView* m) {
  const Pose g = *m->goal();
  return {m->xAxis->coordToPixel(g.x), m->yAxis->coordToPixel(g.y)};
}

void sendMouse(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButtons buttons) {
  QMouseEvent e(type, at, w->mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
  QCoreApplication::sendEvent(w, &e);
}
}  // namespace

class TestGuiConsistency : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  // Issue: the finished forward-90 run stayed on screen after a preset change, and Export
  // then wrote it under the new scenario's name.
  void scenarioChangeClearsTheRun() {
    gui::MainWindow w;
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Equality);
    w.show();
    runToEnd(w);
    QVERIFY(w.mapView()->travelledPoints(0) > 0);
    QCOMPARE(w.metricsTable()->columnCount(), 1);
    w.applyScenario(*findScenario("parallel-0"));
    QVERIFY(w.session()->state() == RunSession::State::Idle);
    QCOMPARE(w.session()->traces().traces[0].size(), 0);
    QCOMPARE(w.mapView()->travelledPoints(0), 0);
    QCOMPARE(w.metricsTable()->columnCount(), 0);
    QCOMPARE(w.timePlots()->seriesPoints(0, 0), 0);
    auto* exportCsv = w.findChild<QAction*>("exportCsvAction");
    QVERIFY(exportCsv);
    QVERIFY(!exportCsv->isEnabled());
  }

  // Issue: Step moved the map and the horizon, but the time plots only caught up on Resume.
  void stepUpdatesThePlots() {
    gui::MainWindow w;
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Region);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    widgets::TimePlot* position = w.timePlots()->plots()[0];
    for (int k = 1; k <= 3; ++k) {
      QSignalSpy replotted(position, &QCustomPlot::afterReplot);
      w.stepAction()->trigger();
      QTRY_COMPARE_WITH_TIMEOUT(w.session()->traces().traces[0].size(), k, 30000);
      QTRY_VERIFY_WITH_TIMEOUT(replotted.count() > 0, 5000);
      QCOMPARE(w.timePlots()->seriesPoints(0, 0), k);
      // The window follows the run: the latest step is in view.
      const double t = w.session()->traces().traces[0].t.back();
      QVERIFY2(position->xAxis->range().contains(t), qPrintable(QString::number(t)));
    }
    w.stopAction()->trigger();
  }

  // Issue: the map refitted during the drag, so a 1 m drag moved the goal 2.1 m and in y.
  void draggedGoalFollowsTheCursor() {
    gui::MainWindow w;
    w.resize(1280, 800);
    QVERIFY(showSettled(w));
    widgets::MapView* map = w.mapView();
    map->replot();
    QPointF at = goalPixel(map);
    sendMouse(map, QEvent::MouseButtonPress, at, Qt::LeftButton);
    for (int k = 1; k <= 12; ++k) {
      at += QPointF(12.0, 7.0);
      sendMouse(map, QEvent::MouseMove, at, Qt::LeftButton);
      QCoreApplication::processEvents();  // the panels' echo and any refit happen here
      const QPointF g = goalPixel(map);
      QVERIFY2(QLineF(g, at).length() <= 1.0,
               qPrintable(QString("goal at (%1, %2) px, cursor at (%3, %4)")
                              .arg(g.x()).arg(g.y()).arg(at.x()).arg(at.y())));
    }
    sendMouse(map, QEvent::MouseButtonRelease, at, Qt::NoButton);
    // The panels took the goal the map shows.
    const Pose g = *map->goal();
    const Scenario s = w.currentScenario();
    QVERIFY(std::abs(s.reference.goal.x - g.x) < 1e-3 && std::abs(s.reference.goal.y - g.y) < 1e-3);
  }

  // Issue: the dt and N fields shifted when the horizon's hint "(needs valid dt and N)"
  // appeared, so that clicks missed them.
  void horizonTextDoesNotMoveTheFields() {
    gui::MainWindow w;
    QVERIFY(showSettled(w));
    auto* cp = w.controllerPanel();
    const auto where = [&](const char* name) {
      QWidget* f = cp->field(name);
      return QRect(f->mapTo(&w, QPoint(0, 0)), f->size());
    };
    const QRect dt = where("dt"), n = where("N");
    test::typeInto(cp->field("dt"), "");
    QCoreApplication::processEvents();
    QVERIFY(cp->findChild<QLabel*>("horizonLabel")->text().contains("?"));
    QCOMPARE(where("dt"), dt);
    QCOMPARE(where("N"), n);
    test::typeInto(cp->field("dt"), "0.3");
    test::typeInto(cp->field("N"), "2000");  // the longest horizon text
    QCoreApplication::processEvents();
    QCOMPARE(where("N"), n);
  }

  // Issue: after a drag, a file load or a preset change the status bar still described the
  // previous scenario, and the last run's verdict stayed.
  void statusTextFollowsTheScenario() {
    gui::MainWindow w;
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Equality);
    w.show();
    QVERIFY(w.validationMessage().contains("Forward parking to (2 m, 2 m, 90 deg)"));
    w.experimentPanel()->setGoal(Pose{1.5, 2.5, 0.0});
    QVERIFY2(w.validationMessage().contains("parking to (1.5 m, 2.5 m, 0 deg)") &&
                 !w.validationMessage().contains("Forward parking"),
             qPrintable(w.validationMessage()));
    runToEnd(w);
    QVERIFY(w.statusBar()->currentMessage().contains("Run completed"));
    w.applyScenario(*findScenario("parallel-180"));
    QCOMPARE(w.statusBar()->currentMessage(), QString());
    // Headings are typed in degrees, checked against the file's limit in radians: the
    // paper's 180 and 270 deg goals are valid (they were refused as > 100).
    QVERIFY2(w.runAction()->isEnabled(), qPrintable(w.validationMessage()));
    QVERIFY2(w.validationMessage().contains("Parallel parking to (0 m, 2 m, 180 deg)"),
             qPrintable(w.validationMessage()));
    // A file's "Loaded" message is about the file, not a later preset.
    w.experimentPanel()->setFileMessage("Loaded mine.json", false);
    test::typeInto(w.controllerPanel()->field("q11"), "2");
    QVERIFY(w.experimentPanel()->fileMessage().contains("edited since"));
    w.applyScenario(*findScenario("forward-0"));
    QCOMPARE(w.experimentPanel()->fileMessage(), QString());
  }

  // Issue: switching the task to tracking and back forgot the parking preset.
  void taskSwitchKeepsTheParkingPreset() {
    gui::MainWindow w;
    auto* task = w.experimentPanel()->findChild<QComboBox*>("task");
    QVERIFY(task);
    w.applyScenario(*findScenario("parallel-270"));
    task->setCurrentIndex(1);
    emit task->activated(1);
    QVERIFY(w.currentScenario().reference.kind == ReferenceKind::Circle);
    task->setCurrentIndex(0);
    emit task->activated(0);
    const Scenario s = w.currentScenario();
    QVERIFY(s.reference.kind == ReferenceKind::Parking);
    QCOMPARE(s.name, std::string("parallel-270"));
    QCOMPARE(s.reference.goal.x, 0.0);
    QVERIFY(std::abs(s.reference.goal.theta - 1.5 * 3.14159265358979) < 1e-9);
  }

  // Issue: at 1280 x 800 the plot titles were clipped, and growing the window back from a
  // small size left the panels clipped until View > Reset layout. (The offscreen screen of
  // the tests is 800 x 800, so the window starts small here; the real 1280 x 800 layout is in
  // docs/screenshots, looked at.)
  void growingTheWindowUnclipsThePanels() {
    QSettings().clear();  // the default layout, not one an earlier test saved
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const auto clipped = [&w] {
      QStringList out;
      for (QDockWidget* d : w.findChildren<QDockWidget*>()) {
        auto* area = qobject_cast<QScrollArea*>(d->widget());
        // A dock behind another's tab is not on screen.
        if (!area || !d->isVisible() || d->visibleRegion().isEmpty()) continue;
        if (area->verticalScrollBar()->maximum() > 0 || area->horizontalScrollBar()->maximum() > 0)
          out << QString("%1 short by %2 x %3 px")
                     .arg(d->objectName())
                     .arg(area->horizontalScrollBar()->maximum())
                     .arg(area->verticalScrollBar()->maximum());
      }
      for (widgets::TimePlot* p : w.timePlots()->plots())
        if (QFontMetrics(p->font()).horizontalAdvance(p->shownTitle()) > p->width())
          out << p->objectName() + " title";
      return out;
    };
    w.resize(1024, 700);
    QCoreApplication::processEvents();
    w.resize(1600, 1000);
    QTRY_VERIFY2(clipped().isEmpty(), qPrintable(clipped().join(", ")));
  }
};

WMR_GUI_TEST_MAIN(TestGuiConsistency)
#include "test_gui_consistency.moc"
