// Closed-loop runs from the window: completion at full speed, what the map and the metrics
// show, compare mode, Step/Stop/Reset, and the exports.
#include <QAction>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QComboBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStatusBar>
#include <QtTest>

#include <chrono>
#include <thread>

#include "app/gui/main_window.hpp"
#include "core/experiment/csv_log.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/run_verdict.hpp"
#include "widgets/common/number_format.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "core/scenario/catalogue.hpp"
#include "widgets/common/number_format.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/map/map_view.hpp"
#include "widgets/metrics/metrics_table.hpp"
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
using widgets::MetricsTable;

namespace {



// Runs at full speed to the end; the window must keep processing events meanwhile.
}  // namespace

class TestGuiRun : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void forwardParkingAtFullSpeed() {
    gui::MainWindow w;
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Equality);
    w.show();
    runToEnd(w);
    QCOMPARE(w.session()->laneCount(), 1);
    const Scenario& s = w.session()->scenario(0);
    QCOMPARE(s.name, std::string("forward-90"));
    const auto& records = w.session()->records(0);
    QCOMPARE(int(records.size()), s.steps());
    QVERIFY(w.session()->outcome(0).end == RunEnd::Completed);

    // The map: every step's pose in the path, the latest plan with N + 1 states.
    QCOMPARE(w.mapView()->travelledPoints(0), int(records.size()));
    QCOMPARE(w.mapView()->horizonPoints(0), s.N + 1);
    QVERIFY(w.mapView()->terminalMarked(0));

    // The metrics shown are those of core's computeMetrics on the runner's records.
    const RunMetrics m = computeMetrics(s, records, w.session()->outcome(0));
    const MetricsTable* t = w.metricsTable();
    QCOMPARE(t->columnCount(), 1);
    QCOMPARE(t->text(MetricsTable::kFinalX, 0), widgets::fixedText(m.finalError(0) * 1000.0, 1));
    QCOMPARE(t->text(MetricsTable::kFinalY, 0), widgets::fixedText(m.finalError(1) * 1000.0, 1));
    QCOMPARE(t->text(MetricsTable::kFinalTheta, 0), widgets::fixedText(m.finalError(2), 4));
    QCOMPARE(t->text(MetricsTable::kGamma, 0), widgets::fixedText(m.gamma, 3));
    QVERIFY(!t->text(MetricsTable::kOutcome, 0).contains("warning"));
    QCOMPARE(t->text(MetricsTable::kSolveMedian, 0), widgets::millisecondsText(m.solveMs.median));
    // Forward parking reaches the goal (Table I: a few mm).
    QVERIFY(std::abs(t->text(MetricsTable::kFinalX, 0).toDouble()) < 20.0);
    QCOMPARE(t->text(MetricsTable::kSettling, 0), QString("—"));

    // Every step reached the plots, and hovering reads the samples back.
    const auto* plots = w.timePlots();
    QCOMPARE(plots->seriesPoints(0, 0), int(records.size()));
    const widgets::TimePlot* heading = plots->plots()[1];
    QVERIFY(heading->hoverEnabled());
    QVERIFY(heading->readoutAt(records[5].t).contains(QString::number(records[5].xe(2), 'g', 4)));
  }

  // The settings are validated when they change and when the run changes state, never per
  // frame: validating stats the Ipopt options file and summarises the scenario, which a
  // 30 Hz redraw must not pay for.
  void validationFollowsEditsNotFrames() {
    gui::MainWindow w;
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Equality);
    w.show();
    QSignalSpy frames(w.session(), &RunSession::frame);
    const int before = w.validationCount();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setSpeedIndex(3);  // ten times real time: forward-90's 30 s in about 3 s of frames
    QSignalSpy done(w.session(), &RunSession::finished);
    w.runAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 60000);
    const int validations = w.validationCount() - before;
    QVERIFY2(frames.count() >= 30, qPrintable(QString::number(frames.count())));
    // Starting, running and finishing: a handful, whatever the number of frames.
    QVERIFY2(validations <= 8, qPrintable(QStringLiteral("%1 validations over %2 frames")
                                              .arg(validations).arg(frames.count())));
  }

  // A design that fails every solve (a terminal equality two steps ahead of a goal 2.8 m
  // away) does not read as a normal finish: the outcome, the status bar and the exported
  // figures' caption say "failed", in the CLI's words.
  void everySolveFailedIsAFailure() {
    gui::MainWindow w;
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Equality);
    w.controllerPanel()->field("N")->setValue(2);
    w.experimentPanel()->field("duration")->setValue(3.0);
    w.show();
    runToEnd(w);
    const RunOutcome& out = w.session()->outcome(0);
    const RunMetrics m = computeMetrics(w.session()->scenario(0), w.session()->records(0), out);
    QCOMPARE(m.failures, m.steps);
    QCOMPARE(out.failedSolves, m.steps);
    QVERIFY(verdictOf(out) == RunVerdict::EverySolveFailed);
    const QString outcome = w.metricsTable()->text(MetricsTable::kOutcome, 0);
    QVERIFY2(outcome.startsWith("failed: every solve failed (10 of 10)"), qPrintable(outcome));
    QVERIFY2(!outcome.contains("completed"), qPrintable(outcome));
    const QString bar = w.statusBar()->currentMessage();
    QVERIFY2(bar.contains("failed: every solve failed") && !bar.contains("finished") &&
                 !bar.contains("completed"),
             qPrintable(bar));
  }

  // Esc (the Stop action) ends a run as stopped: the outcome and the status bar say so,
  // never "Run finished" or "completed".
  void escapeStopsAndSaysStopped() {
    gui::MainWindow w;
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Region);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setSpeedIndex(0);  // slow enough to stop in its middle
    QSignalSpy done(w.session(), &RunSession::finished);
    w.runAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w.session()->traces().traces[0].size() >= 2, 30000);
    QTest::keyClick(&w, Qt::Key_Escape);
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 30000);
    QVERIFY(w.session()->outcome(0).end == RunEnd::Stopped);
    const QString bar = w.statusBar()->currentMessage();
    QVERIFY2(bar.contains("stopped") && !bar.contains("finished") && !bar.contains("completed"),
             qPrintable(bar));
    QVERIFY(w.metricsTable()->text(MetricsTable::kOutcome, 0).startsWith("stopped by the user"));
  }

  // The app on the simulator and `wmr-nmpc-cli run` give the same numbers for the same
  // settings: neither lets the clock cut a solve short, so they agree bit for bit.
  void guiAndCliGiveTheSameNumbers_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<double>("duration");
    QTest::newRow("forward-90") << "forward-90" << 0.0;
    QTest::newRow("parallel-270") << "parallel-270" << 0.0;
    QTest::newRow("circle") << "circle" << 20.0;
    QTest::newRow("eight") << "eight" << 20.0;
  }
  void guiAndCliGiveTheSameNumbers() {
    QFETCH(QString, name);
    QFETCH(double, duration);
    gui::MainWindow w;
    Scenario s = *findScenario(name.toStdString());
    if (duration > 0.0) s.duration = duration;
    w.applyScenario(s);
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Compare);
    runToEnd(w);
    QCOMPARE(w.session()->laneCount(), 2);

    QProcess cli;
    cli.start(WMR_CLI, {"run", "--scenario", name, "--design", "compare", "--duration",
                        QString::number(s.duration, 'g', 17), "--json", "--quiet"});
    QVERIFY(cli.waitForFinished(120000));
    QCOMPARE(cli.exitCode(), 0);
    const QJsonObject byDesign = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
    for (int i = 0; i < 2; ++i) {
      const Scenario& lane = w.session()->scenario(i);
      const RunMetrics m = computeMetrics(lane, w.session()->records(i), w.session()->outcome(i));
      const QJsonObject j = byDesign[QString::fromUtf8(toString(lane.design).data())].toObject();
      QVERIFY2(!j.isEmpty(), toString(lane.design).data());
      const auto same = [&](const char* key, double gui) {
        const double c = j[key].toDouble();
        QVERIFY2(c == gui, qPrintable(QString("%1 %2: CLI %3, app %4")
                                          .arg(toString(lane.design).data(), key)
                                          .arg(c, 0, 'g', 17).arg(gui, 0, 'g', 17)));
      };
      same("steps", m.steps);
      same("xe_mm", m.finalError(0) * 1000.0);
      same("ye_mm", m.finalError(1) * 1000.0);
      same("thetae_rad", m.finalError(2));
      same("gamma", m.gamma);
      same("failures", m.failures);
      same("final_v", m.finalVelocity(0));
      QCOMPARE(j["iterations"].toObject()["median"].toDouble(), m.iterations.median);
      QCOMPARE(j["outcome"].toString(), QString::fromStdString(describeOutcome(w.session()->outcome(i))));
      QCOMPARE(j["depends_on_machine"].toBool(), false);
    }
  }

  void compareModeOneTracePerDesign() {
    gui::MainWindow w;
    QVERIFY(w.controllerPanel()->designChoice() == widgets::DesignChoice::Compare);
    runToEnd(w);
    QCOMPARE(w.session()->laneCount(), 2);
    const auto& traces = w.session()->traces().traces;
    QCOMPARE(int(traces.size()), 2);
    QVERIFY(traces[0].design == TerminalDesign::Equality);
    QVERIFY(traces[1].design == TerminalDesign::Region);
    QVERIFY(traces[0].color != traces[1].color);
    for (int i = 0; i < 2; ++i) {
      QVERIFY(w.session()->scenario(i).design == traces[i].design);
      QCOMPARE(traces[i].size(), int(w.session()->records(i).size()));
      QCOMPARE(w.mapView()->travelledPoints(i), traces[i].size());
      QCOMPARE(w.mapView()->horizonPoints(i), w.session()->scenario(i).N + 1);
    }
    // Identical plants, different controllers: the two runs differ.
    QVERIFY(traces[0].cost != traces[1].cost);
    QCOMPARE(w.metricsTable()->columnCount(), 2);
    QVERIFY(w.metricsTable()->horizontalHeaderItem(1)->text().startsWith("region"));
    // The region view followed the region design's predicted terminal states.
    QVERIFY(w.stabilityPanel()->region()->banner().contains("region"));

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QStringList csv = w.exportCsv(dir.filePath("run.csv"));
    QCOMPARE(csv.size(), 2);
    for (int i = 0; i < 2; ++i) {
      QVERIFY(csv[i].endsWith(i == 0 ? "run-equality.csv" : "run-region.csv"));
      QFile f(csv[i]);
      QVERIFY(f.open(QIODevice::ReadOnly));
      QList<QByteArray> lines = f.readAll().trimmed().split('\n');
      // The metadata first (docs/log-format.md): comment lines, one of them the design.
      QVERIFY(lines.first().startsWith("# format: wmr-nmpc-log"));
      QVERIFY(lines.contains(QByteArray("# design: ") + (i == 0 ? "equality" : "region")));
      while (lines.first().startsWith('#')) lines.removeFirst();
      const QList<QByteArray> header = lines.first().trimmed().split(',');
      QCOMPARE(header.size(), int(csvColumns().size()));
      QCOMPARE(header.first().toStdString(), csvColumns().front());
      // One row per step after the header (and the comment lines writeCsvLog may add).
      int rows = 0;
      for (const QByteArray& l : lines.mid(1))
        if (!l.startsWith('#')) {
          ++rows;
          QCOMPARE(l.split(',').size(), header.size());
        }
      QCOMPARE(rows, int(w.session()->records(i).size()));
    }
    const QStringList files = w.exportPlots(dir.filePath("plots"), "forward-90");
    QCOMPARE(files.size(), 2 * 8);  // map, region and six time plots, PNG and PDF each
    for (const QString& file : files) {
      QVERIFY2(QFileInfo(file).size() > 1000, qPrintable(file));
      if (file.endsWith(".png")) {
        const QImage img(file);
        QVERIFY(!img.isNull());
        QVERIFY(img.width() >= 900);
      } else {
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY(f.read(4) == "%PDF");
      }
    }
  }

  void stepStopAndReset() {
    gui::MainWindow w;
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Region);
    QVERIFY(w.stepAction()->isEnabled());
    w.stepAction()->trigger();
    QVERIFY(w.session()->state() == RunSession::State::Paused);
    QTRY_COMPARE_WITH_TIMEOUT(w.session()->traces().traces[0].size(), 1, 30000);
    w.stepAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(w.session()->traces().traces[0].size(), 2, 30000);
    QTest::qWait(200);  // paused: no third step arrives
    QCOMPARE(w.session()->traces().traces[0].size(), 2);
    QCOMPARE(w.runAction()->text(), QString("Resume"));
    QSignalSpy done(w.session(), &RunSession::finished);
    w.stopAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 30000);
    QVERIFY(w.session()->outcome(0).end == RunEnd::Stopped);
    QVERIFY(w.resetAction()->isEnabled());
    w.resetAction()->trigger();
    QVERIFY(w.session()->state() == RunSession::State::Idle);
    QCOMPARE(w.session()->traces().traces[0].size(), 0);
    QCOMPARE(w.mapView()->travelledPoints(0), 0);
    QCOMPARE(w.metricsTable()->columnCount(), 0);
  }

  // A fast run while the GUI thread takes no events: the records in flight to the GUI
  // reach the bound and stay there (the run waits for the GUI instead), and every one of the
  // 10^5 steps still reaches the traces, in order. (6000 under ThreadSanitizer and
  // AddressSanitizer, which step 10-100 times slower: still past the bound, and inside
  // Qt Test's 300 s per test function.)
  void slowGuiHoldsTheRunBackWithinTheBound() {
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
    constexpr int kSteps = 6000;
#else
    constexpr int kSteps = 100000;
#endif
    Scenario s = *findScenario("forward-0");
    s.dt = 0.001;
    s.duration = kSteps * s.dt;
    s.N = 10;
    RunSettings settings{.scenario = s};
    settings.solver.solver = SolverKind::Riccati;
    settings.solver.riccati.realTimeIteration = true;
    RunSession session;
    QSignalSpy done(&session, &RunSession::finished);
    session.start({settings}, RunOptions{}, gui::PlantSpec{});
    QTRY_VERIFY_WITH_TIMEOUT(session.traces().traces[0].size() > 0, 30000);
    // The GUI thread is busy elsewhere (no events) until the runner has filled the queue,
    // however long that takes on this machine, and for a second more: the runner must wait.
    QElapsedTimer busy;
    busy.start();
    while (session.queuedPeak() < RunSession::kRecordQueue && busy.elapsed() < 300000)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    QCOMPARE(session.queuedPeak(), RunSession::kRecordQueue);
    std::this_thread::sleep_for(std::chrono::seconds(1));
    QCOMPARE(session.queuedPeak(), RunSession::kRecordQueue);
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 240000);
    QCOMPARE(int(session.outcome(0).end), int(RunEnd::Completed));
    const widgets::RunTrace& trace = session.traces().traces[0];
    QCOMPARE(s.steps(), kSteps);
    QCOMPARE(trace.size(), s.steps());
    QCOMPARE(int(session.records(0).size()), s.steps());
    QCOMPARE(session.queuedPeak(), RunSession::kRecordQueue);
  }

  // With MUMPS the two lanes share one solver turnstile, with ldl they solve in parallel:
  // either way single steps advance both, and a resumed run finishes both.
  void compareStepsBothLanes_data() {
    QTest::addColumn<QString>("linearSolver");
    QTest::newRow("ldl, parallel") << "ldl";
    QTest::newRow("mumps, turnstile") << "mumps";
  }
  void compareStepsBothLanes() {
    QFETCH(QString, linearSolver);
    gui::MainWindow w;
    auto* nlp = w.findChild<QComboBox*>("solver");
    QVERIFY(nlp);
    nlp->setCurrentIndex(nlp->findData(QStringLiteral("ipopt")));  // the KKT solver is Ipopt's
    auto* solver = w.findChild<QComboBox*>("linearSolver");
    QVERIFY(solver);
    solver->setCurrentIndex(solver->findData(linearSolver));
    QCOMPARE(QString::fromStdString(w.currentSolverOptions().ipopt.linearSolver), linearSolver);
    for (int k = 1; k <= 3; ++k) {
      w.stepAction()->trigger();
      QTRY_VERIFY_WITH_TIMEOUT(w.session()->traces().traces[0].size() == k &&
                                   w.session()->traces().traces[1].size() == k,
                               30000);
    }
    w.runAction()->trigger();  // resume: both lanes run to the end
    w.setSpeedIndex(kFullSpeed);
    QTRY_VERIFY_WITH_TIMEOUT(finished(w), 120000);
    QCOMPARE(int(w.session()->records(0).size()), w.session()->scenario(0).steps());
    QCOMPARE(int(w.session()->records(1).size()), w.session()->scenario(1).steps());
  }

  void trackingRunReportsBands() {
    gui::MainWindow w;
    Scenario s = *findScenario("eight");
    s.duration = 12.0;  // enough to settle partly, short enough for CI
    w.applyScenario(s);
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Region);
    runToEnd(w);
    const RunMetrics m = computeMetrics(w.session()->scenario(0), w.session()->records(0),
                                        w.session()->outcome(0));
    QVERIFY(m.tracking);
    QCOMPARE(w.metricsTable()->text(MetricsTable::kPositionBand, 0),
             QString::number(m.positionBand * 100.0, 'f', 2));
    QCOMPARE(w.metricsTable()->text(MetricsTable::kSettling, 0), QString::number(m.settlingTime, 'f', 1));
    // The tracking plots carry the reference controls u_r: one more series on v.
    QVERIFY(w.timePlots()->seriesPoints(2, 1) == int(w.session()->records(0).size()));
  }
};

WMR_GUI_TEST_MAIN(TestGuiRun)
#include "test_gui_run.moc"
