// The app on a robot: the in-process emulator (the same server as pioneer-emu) reached
// through the Connect dialog's path, the status line, a parking run on the robot, Stop
// and closing the window stopping the robot at once, a bad address, compare mode refused.
#include <QAction>
#include <QElapsedTimer>
#include <QLabel>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QtTest>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <memory>

#include "app/gui/main_window.hpp"
#include "core/experiment/run_verdict.hpp"
#include "app/gui/robot_dialog.hpp"
#include "app/gui/robot_link.hpp"
#include "app/gui/robot_status_line.hpp"
#include "core/robot/emulator.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/editors/number_field.hpp"
#include "widgets/map/map_view.hpp"
#include "widgets/metrics/metrics_table.hpp"
#include "tests/gui_test_support.hpp"

using namespace wmr;
using gui::RunSession;
using widgets::DesignChoice;

namespace {

using wmr::test::isolateSettings;
using wmr::test::typeInto;

// The rate the status line shows, e.g. "10.0 packets/s"; -1 when it shows none.
double shownRate(const gui::MainWindow& w) {
  const auto m = QRegularExpression("([0-9.]+) packets/s").match(w.robotStatusLine()->fullText());
  return m.hasMatch() ? m.captured(1).toDouble() : -1.0;
}

bool commanding(const pioneer::PioneerEmulator& emu) { return !emu.statistics().command.isZero(); }

}  // namespace

class TestGuiRobot : public QObject {
  Q_OBJECT

  std::unique_ptr<pioneer::PioneerEmulator> emu_;

  // Connects as the dialog's Connect button does: fields in, address out, through the
  // dialog's own validation, then the window's connectToRobot().
  void connectWindow(gui::MainWindow& w) { connectWindow(w, *emu_); }
  void connectWindow(gui::MainWindow& w, pioneer::PioneerEmulator& emu) {
    gui::RobotConnectDialog d({}, &w);
    QCOMPARE(d.address(), QString("tcp:127.0.0.1:8101"));  // pioneer-emu's, MobileSim's port
    d.setTcp("127.0.0.1", emu.port());
    d.accept();
    QCOMPARE(d.result(), int(QDialog::Accepted));
    QCOMPARE(d.address(), QString::fromStdString(emu.address()));
    QCOMPARE(w.connectToRobot(d.address()), QString());
    QTRY_VERIFY_WITH_TIMEOUT(w.robotLink()->connected(), 5000);
  }

  // Forward parking with one design on the robot.
  void prepareRun(gui::MainWindow& w, const QString& duration) {
    w.controllerPanel()->setDesignChoice(DesignChoice::Equality);
    typeInto(w.experimentPanel()->field("duration"), duration);
    QVERIFY2(w.runAction()->isEnabled(), qPrintable(w.validationMessage()));
  }

 private slots:
  void initTestCase() {
    isolateSettings();
    pioneer::EmulatorOptions o;
    o.port = 0;
    emu_ = std::make_unique<pioneer::PioneerEmulator>(o);
    emu_->start();
  }
  void cleanupTestCase() { emu_.reset(); }

  void badAddressIsRefused() {
    gui::MainWindow w;
    // The dialog stays open with parseRobotEndpoint()'s message.
    gui::RobotConnectDialog d({}, &w);
    d.setTcp("", 8101);
    d.accept();
    QVERIFY(d.result() != QDialog::Accepted);
    QVERIFY2(d.error().contains("no host"), qPrintable(d.error()));
    QCOMPARE(d.findChild<QLabel*>("robotAddressError")->text(), d.error());
    d.setSerial("", 38400);
    QVERIFY2(d.error().contains("no serial device"), qPrintable(d.error()));

    // The window refuses a malformed address at once and shows why.
    const QString e = w.connectToRobot("tcp:127.0.0.1:0");
    QVERIFY2(e.contains("1..65535"), qPrintable(e));
    QVERIFY(w.statusBar()->currentMessage().contains(e));
    QVERIFY(!w.robotLink()->active());
    QVERIFY(w.runAction()->isEnabled());

    // A well-formed address where nothing listens fails off the GUI thread, with the reason.
    std::uint16_t port = 0;
    {
      pioneer::EmulatorOptions o;
      o.port = 0;
      pioneer::PioneerEmulator gone(o);
      gone.start();
      port = gone.port();
    }
    QSignalSpy failed(w.robotLink(), &gui::RobotLink::connectFailed);
    QCOMPARE(w.connectToRobot(QString("tcp:127.0.0.1:%1").arg(port)), QString());
    QVERIFY(w.robotLink()->connecting());
    QVERIFY(!w.runAction()->isEnabled());  // a run waits for the robot
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 8000);
    QVERIFY(!w.robotLink()->active());
    QVERIFY2(w.robotStatusLine()->fullText().contains("refused"),
             qPrintable(w.robotStatusLine()->fullText()));
    QVERIFY(w.runAction()->isEnabled());  // back on the simulator
  }

  void statusLineAndRunOnTheRobot() {
    gui::MainWindow w;
    w.show();
    connectWindow(w);
    const QString addr = QString::fromStdString(emu_->address());
    QTRY_VERIFY_WITH_TIMEOUT(shownRate(w) > 0.0, 3000);
    const QString line = w.robotStatusLine()->fullText();
    QVERIFY2(line.contains("connected to " + addr), qPrintable(line));
    QVERIFY2(line.contains("pioneer-emu (p3at)"), qPrintable(line));
    QVERIFY2(line.contains(" V"), qPrintable(line));

    // Compare mode cannot run two designs on one robot: Run is refused, with the reason.
    w.controllerPanel()->setDesignChoice(DesignChoice::Compare);
    QVERIFY(!w.runAction()->isEnabled());
    QVERIFY2(w.validationMessage().contains("compare mode"), qPrintable(w.validationMessage()));
    w.run();
    QVERIFY(!w.session()->active());

    prepareRun(w, "4");
    const auto before = emu_->statistics();
    QSignalSpy done(w.session(), &RunSession::finished);
    w.runAction()->trigger();
    QVERIFY(w.session()->active());
    QVERIFY(w.validationMessage().contains("on the robot"));
    QTRY_VERIFY_WITH_TIMEOUT(w.mapView()->travelledPoints(0) >= 3, 5000);
    const int early = w.mapView()->travelledPoints(0);
    QTRY_VERIFY_WITH_TIMEOUT(w.mapView()->travelledPoints(0) > early, 3000);
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 10000);
    QCOMPARE(w.session()->laneCount(), 1);
    QVERIFY(w.session()->outcome(0).end == RunEnd::Completed);
    QCOMPARE(w.mapView()->travelledPoints(0), int(w.session()->records(0).size()));
    const auto after = emu_->statistics();
    QVERIFY(after.velocityCommands > before.velocityCommands);
    QVERIFY(after.maxAbsMmPerSecond > 0);
    // The robot drove: the emulator's true pose moved, and the run's pose followed it.
    QVERIFY((after.truePose - before.truePose).head<2>().norm() > 0.05);
    // The robot stands after the run, and the link stays for the next one (also on Reset).
    QTRY_VERIFY_WITH_TIMEOUT(!commanding(*emu_), 1000);
    w.resetAction()->trigger();
    QTest::qWait(300);
    QVERIFY(w.robotLink()->status().link == gui::RobotStatus::Link::Connected);
    QVERIFY(emu_->statistics().clientConnected);

    // Disconnect: runs go to the simulator again.
    w.disconnectRobotAction()->trigger();
    QVERIFY(!w.robotLink()->active());
    QVERIFY(w.robotStatusLine()->fullText().contains("not connected"));
    QTRY_VERIFY_WITH_TIMEOUT(!emu_->statistics().clientConnected, 3000);
  }

  // The dialog's timing of the link: the grid and the delay come out as set; with "Measure at
  // connect" the link measures the delay of a 2-cycle latency when it comes up, the status
  // line shows the SIP period, the pose's age, the grid and the delay, and a run on the
  // robot logs its pose ages and the period.
  void linkTimingFromTheDialog() {
    pioneer::EmulatorOptions o;
    o.port = 0;
    o.robot.cycle = std::chrono::microseconds(100720);
    o.robot.commandLatencyCycles = 2;
    pioneer::PioneerEmulator lagging(o);
    lagging.start();
    gui::MainWindow w;
    w.show();
    gui::RobotConnectDialog d({}, &w);
    QCOMPARE(d.timing().packetGrid, true);  // the default, chosen by measurement (docs/robot.md)
    QVERIFY(d.timing().delay == gui::RobotTiming::Delay::Peer);
    QVERIFY(!d.findChild<QDoubleSpinBox*>("robotDelay")->isEnabled());
    auto* mode = d.findChild<QComboBox*>("robotDelayMode");
    mode->setCurrentIndex(mode->findData(int(gui::RobotTiming::Delay::Fixed)));
    QVERIFY(d.findChild<QDoubleSpinBox*>("robotDelay")->isEnabled());
    d.findChild<QDoubleSpinBox*>("robotDelay")->setValue(250.0);
    QCOMPARE(d.timing().fixedDelay, 0.25);
    mode->setCurrentIndex(mode->findData(int(gui::RobotTiming::Delay::Measured)));
    d.setMeasuredDelay("183 ms at tcp:127.0.0.1:8101");
    QVERIFY(d.findChild<QLabel*>("robotMeasuredDelay")->text().contains("183 ms"));
    // WMR_DIALOG_SHOT=FILE: the dialog as it stands now, for looking at it (docs/user-guide.md).
    if (const QString shot = qEnvironmentVariable("WMR_DIALOG_SHOT"); !shot.isEmpty()) {
      d.show();
      QVERIFY(d.grab().save(shot));
    }
    d.setTcp("127.0.0.1", lagging.port());
    d.accept();
    QCOMPARE(d.result(), int(QDialog::Accepted));
    QCOMPARE(w.connectToRobot(d.address(), d.timing()), QString());
    QTRY_VERIFY_WITH_TIMEOUT(w.robotLink()->connected(), 10000);
    const auto measured = w.robotLink()->connection()->measuredDelay();
    QVERIFY(measured);
    QVERIFY2(*measured > 0.07 && *measured < 0.26, qPrintable(QString::number(*measured)));
    QTRY_VERIFY_WITH_TIMEOUT(w.robotStatusLine()->fullText().contains("SIP every 100.7"), 5000);
    const QString line = w.robotStatusLine()->fullText();
    QVERIFY2(line.contains("ms old") && line.contains("grid: packets") && line.contains("(measured)"),
             qPrintable(line));
    QCOMPARE(w.robotLink()->connection()->delayForRuns(), *measured);

    prepareRun(w, "2");
    QSignalSpy done(w.session(), &RunSession::finished);
    w.runAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 10000);
    const auto& records = w.session()->records(0);
    QVERIFY(records.size() >= 5);
    for (const StepRecord& r : records) {
      QVERIFY2(std::abs(r.period - 0.10072) < 0.002, qPrintable(QString::number(r.period)));
      QVERIFY(r.poseAge >= 0.0 && r.poseAge < 0.1);
      // Rounded as the robot rounds (whole mm/s), inside (21).
      QVERIFY(std::abs(r.u(0) * 1000.0 - std::round(r.u(0) * 1000.0)) < 1e-9);
    }
    w.disconnectRobotAction()->trigger();
  }

  // Issue: a robot that fell silent mid-run read like a normal finish ("Run finished"), the
  // outcome was cut off without a tooltip, and the status line said "no reason given".
  void lostRobotReadsAsAFault() {
    pioneer::EmulatorOptions o;
    o.port = 0;
    o.muteAfter = std::chrono::milliseconds(1500);
    pioneer::PioneerEmulator muted(o);
    muted.start();
    gui::MainWindow w;
    w.show();
    connectWindow(w, muted);
    prepareRun(w, "30");
    QSignalSpy done(w.session(), &RunSession::finished);
    w.runAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 10000);
    const RunOutcome& out = w.session()->outcome(0);
    QVERIFY(out.end == RunEnd::Faulted);
    const QString reason = QString::fromStdString(out.message);
    QVERIFY2(reason.contains("no SIP"), qPrintable(reason));
    const QString bar = w.statusBar()->currentMessage();
    QVERIFY2(bar.contains("fault") && bar.contains(reason) && !bar.contains("Run completed"), qPrintable(bar));
    const QString cell = w.metricsTable()->toolTipOf(widgets::MetricsTable::kOutcome, 0);
    QVERIFY2(cell.contains(reason), qPrintable(cell));
    QTRY_VERIFY_WITH_TIMEOUT(w.robotStatusLine()->fullText().contains("lost"), 3000);
    const QString line = w.robotStatusLine()->fullText();
    QVERIFY2(line.contains("no SIP") && !line.contains("no reason given"), qPrintable(line));
    QVERIFY(verdictOf(out) == RunVerdict::LostRobot);
    QVERIFY2(cell.startsWith("lost the robot"), qPrintable(cell));

    // The next run finds no robot at all: it could not connect, and shows no metrics (no
    // |e| of the start pose, no C of solves that never ran), in the table and the bar.
    muted.stop();
    QSignalSpy again(w.session(), &RunSession::finished);
    QTRY_VERIFY_WITH_TIMEOUT(w.runAction()->isEnabled(), 5000);
    w.runAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(again.count() == 1, 20000);
    const RunOutcome& none = w.session()->outcome(0);
    QCOMPARE(none.steps, 0);
    QVERIFY(verdictOf(none) == RunVerdict::CouldNotConnect);
    const widgets::MetricsTable* t = w.metricsTable();
    QVERIFY2(t->text(widgets::MetricsTable::kOutcome, 0).startsWith("could not connect"),
             qPrintable(t->text(widgets::MetricsTable::kOutcome, 0)));
    for (int r = widgets::MetricsTable::kFinalX; r < widgets::MetricsTable::kRowCount; ++r)
      QCOMPARE(t->text(widgets::MetricsTable::Row(r), 0), QString("—"));
    const QString noRobot = w.statusBar()->currentMessage();
    QVERIFY2(noRobot.contains("could not connect") && !noRobot.contains("|e|"), qPrintable(noRobot));
  }

  void stopAndCloseStopTheRobotAtOnce() {
    auto w = std::make_unique<gui::MainWindow>();
    w->show();
    connectWindow(*w);
    prepareRun(*w, "30");
    QSignalSpy done(w->session(), &RunSession::finished);
    w->runAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(commanding(*emu_), 5000);
    QTest::qWait(300);  // mid-run, inside a step
    QVERIFY(commanding(*emu_));
    QElapsedTimer t;
    t.start();
    w->stopAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(!commanding(*emu_), 1000);
    qInfo("Stop -> robot commanded zero after %lld ms", t.elapsed());
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 3000);
    QVERIFY2(w->session()->outcome(0).end == RunEnd::Stopped,
             w->session()->outcome(0).message.c_str());
    QVERIFY(w->robotLink()->connected());

    // Closing the window during a run stops the robot too.
    w->runAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(commanding(*emu_), 5000);
    t.restart();
    w->close();
    QTRY_VERIFY_WITH_TIMEOUT(!commanding(*emu_), 1000);
    qInfo("close -> robot commanded zero after %lld ms", t.elapsed());
    w.reset();
    QTRY_VERIFY_WITH_TIMEOUT(!emu_->statistics().clientConnected, 3000);
  }
};

WMR_GUI_TEST_MAIN(TestGuiRobot)
#include "test_gui_robot.moc"
