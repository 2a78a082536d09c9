// The CLI interrupted as a user (Ctrl-C), a system (SIGTERM) or a crash (SIGKILL) interrupts
// it, mid-run on a robot: pioneer-emu in this process over loopback TCP, the CLI a real
// process. Checked on the wire (the emulator's journal: VEL 0, RVEL 0, ENABLE 0, then CLOSE,
// nothing after), in the log (every step up to the stop, the outcome), and in the exit code.
// And a run of 10^6 steps whose memory stays flat.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <csignal>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/experiment/csv_log.hpp"
#include "core/experiment/run_metadata.hpp"
#include "core/experiment/run_verdict.hpp"
#include "core/robot/emulator.hpp"
#include "tests/cli_process.hpp"
#include "tests/robot_test_support.hpp"

using namespace wmr;
using namespace wmr::pioneer;
using namespace wmr::pioneer::testing;

namespace {

QString readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

LoggedRun readLog(const QString& path) {
  return describeLog(readCsvLog(path.toStdString()), path.toStdString());
}

// A CLI run of the circle (25 s) on the emulator, started; returns once the robot drives.
struct RobotRun {
  PioneerEmulator emu;
  QProcess cli;
  QString csv;
  explicit RobotRun(const QString& log, bool keepOpen = false)
      : emu([keepOpen] {
          EmulatorOptions o = emulatorOptions();
          o.hangUpOnClose = !keepOpen;
          return o;
        }()),
        csv(log) {
    emu.start();
    cli.start(WMR_CLI, {"run", "--scenario", "circle", "--design", "region", "--robot",
                        QString::fromStdString(emu.address()), "--csv", csv, "--quiet"});
  }
  bool driving() {
    return QTest::qWaitFor([&] { return emu.statistics().velocityCommands >= 10; }, 20000) &&
           QTest::qWaitFor([&] { return emu.statistics().maxAbsMmPerSecond > 0; }, 5000);
  }
};

}  // namespace

class TestCliSignals : public QObject {
  Q_OBJECT
 private slots:
  // One signal: the robot stops in the documented order, the log is complete up to the
  // stop and says "interrupted", the exit code is 128 + the signal. A log that was there
  // before is replaced (at the first record, not before).
  void signalStopsTheRobotAndFinishesTheLog_data() {
    QTest::addColumn<int>("sig");
    QTest::addColumn<QString>("words");
    QTest::newRow("SIGINT") << int(SIGINT) << "interrupted: SIGINT (Ctrl-C)";
    QTest::newRow("SIGTERM") << int(SIGTERM) << "interrupted: SIGTERM";
  }
  void signalStopsTheRobotAndFinishesTheLog() {
    QFETCH(int, sig);
    QFETCH(QString, words);
    QTemporaryDir dir;
    const QString csv = dir.filePath("run.csv");
    {
      QFile old(csv);
      QVERIFY(old.open(QIODevice::WriteOnly));
      old.write("an older file\n");
    }
    RobotRun run(csv);
    QVERIFY(run.driving());
    QTest::qWait(1000);
    ::kill(pid_t(run.cli.processId()), sig);
    QVERIFY(run.cli.waitForFinished(10000));
    QCOMPARE(run.cli.exitStatus(), QProcess::NormalExit);
    QCOMPARE(run.cli.exitCode(), 128 + sig);
    const QString out = QString::fromUtf8(run.cli.readAllStandardOutput());
    QVERIFY2(out.contains("circle / region: " + words), qPrintable(out));

    QTRY_COMPARE_WITH_TIMEOUT(run.emu.statistics().closedByClient, std::uint64_t(1), 2000);
    const QString order = stopOrder(run.emu.statistics());
    QVERIFY2(order.isEmpty(), qPrintable(order));
    QVERIFY(run.emu.statistics().command.isZero());
    QVERIFY(!run.emu.statistics().motorsEnabled);

    const LoggedRun log = readLog(csv);
    QVERIFY(!readAll(csv).contains("an older file"));
    QCOMPARE(QString::fromStdString(describeOutcome(log.description.outcome)), words);
    QVERIFY(verdictOf(log.description.outcome) == RunVerdict::Interrupted);
    QVERIFY2(log.description.outcome.steps >= 5, qPrintable(QString::number(log.description.outcome.steps)));
  }

  // A second Ctrl-C exits at once, still after the stop commands have reached the robot.
  void secondSignalExitsAtOnceAfterTheStop() {
    QTemporaryDir dir;
    RobotRun run(dir.filePath("run.csv"), true);  // a peer that keeps the socket open
    QVERIFY(run.driving());
    ::kill(pid_t(run.cli.processId()), SIGINT);
    ::kill(pid_t(run.cli.processId()), SIGINT);
    QVERIFY(run.cli.waitForFinished(10000));
    QCOMPARE(run.cli.exitCode(), 130);
    QTRY_COMPARE_WITH_TIMEOUT(run.emu.statistics().closedByClient, std::uint64_t(1), 2000);
    QTest::qWait(300);
    const QString order = stopOrder(run.emu.statistics());
    QVERIFY2(order.isEmpty(), qPrintable(order));
  }

  // A kill -9 leaves every step up to the last second in the log (rows are flushed at least
  // once a second), which reads as an unfinished run.
  void killLeavesTheLogUpToTheLastSecond() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("run.csv");
    RobotRun run(csv);
    QVERIFY(run.driving());
    const int before = int(run.emu.statistics().sipsSent);
    QTest::qWait(3000);
    ::kill(pid_t(run.cli.processId()), SIGKILL);
    QVERIFY(run.cli.waitForFinished(10000));
    QCOMPARE(run.cli.exitStatus(), QProcess::CrashExit);
    const LoggedRun log = readLog(csv);
    QVERIFY(verdictOf(log.description.outcome) == RunVerdict::Interrupted);
    QVERIFY2(QString::fromStdString(log.description.outcome.message).contains("unfinished"), log.description.outcome.message.c_str());
    // 3 s of driving at dt = 0.2 s is 15 steps; at most 1 s of them may be missing.
    QVERIFY2(log.description.outcome.steps >= 9, qPrintable(QString("%1 steps, %2 SIPs before").arg(log.description.outcome.steps).arg(before)));
  }

  // bench --json on Ctrl-C: the case that runs is cut, the finished cases are written.
  void benchWritesTheFinishedCasesOnASignal() {
    QTemporaryDir dir;
    const QString json = dir.filePath("bench.json");
    QProcess p;
    p.start(WMR_CLI, {"bench", "--scenarios", "forward-90,circle,eight", "--designs", "equality,region",
                      "--N", "30,60", "--repeat", "3", "--solver", "ipopt", "--json", json});
    QVERIFY(p.waitForStarted());
    QVERIFY(QTest::qWaitFor([&] { return p.readAllStandardOutput().contains("| equality |"); }, 60000));
    ::kill(pid_t(p.processId()), SIGINT);
    QVERIFY(p.waitForFinished(30000));
    QCOMPARE(p.exitCode(), 130);
    QVERIFY(QString::fromUtf8(p.readAllStandardError()).contains("interrupted by SIGINT (Ctrl-C)"));
    QFile f(json);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    QVERIFY2(text.startsWith('[') && text.trimmed().endsWith(']'), text.left(200).constData());
    QVERIFY(text.count("\"scenario\"") >= 1 && text.count("\"scenario\"") < 12);
  }

  // Nothing hangs before a run: a FIFO is no scenario or options file, and a FIFO as the log
  // is taken only when somebody reads it. A full stdout is a failure, not a success.
  void fifosAndFullOutputs() {
    QTemporaryDir dir;
    const QByteArray fifo = QDir(dir.path()).filePath("pipe").toUtf8();
    QCOMPARE(::mkfifo(fifo.constData(), 0600), 0);
    wmr::test::Result r = wmr::test::cli({"run", "--scenario", QString::fromUtf8(fifo), "--quiet"});
    QCOMPARE(r.code, 65);
    QVERIFY2(r.err.contains("is a FIFO (a named pipe), not a file"), qPrintable(r.err));
    r = wmr::test::cli({"run", "--scenario", "forward-90", "--solver", "ipopt", "--ipopt-options",
                        QString::fromUtf8(fifo), "--quiet"});
    QCOMPARE(r.code, 64);
    QVERIFY2(r.err.contains("FIFO"), qPrintable(r.err));
    // A FIFO that nobody reads: the run goes on (a robot must not stop for its log), the
    // log fails at its first record without blocking, and the run exits 70.
    r = wmr::test::cli({"run", "--scenario", "forward-90", "--duration", "3", "--csv",
                        QString::fromUtf8(fifo), "--quiet"});
    QCOMPARE(r.code, 70);
    QVERIFY2(r.err.contains("a FIFO that nobody reads"), qPrintable(r.err));
    // With a reader, the log goes through the pipe.
    QProcess reader;
    reader.start("cat", {QString::fromUtf8(fifo)});
    QVERIFY(reader.waitForStarted());
    QTest::qWait(200);
    r = wmr::test::cli({"run", "--scenario", "forward-90", "--duration", "3", "--csv",
                        QString::fromUtf8(fifo), "--quiet"});
    QCOMPARE(r.code, 0);
    QVERIFY(reader.waitForFinished(10000));
    QVERIFY(reader.readAllStandardOutput().contains("# outcome: completed"));
    // stdout on a full disk: every verb that prints says so.
    for (const QStringList& args : {QStringList{"scenarios"}, QStringList{"conditions", "--scenario", "circle"},
                                     QStringList{"--help"}, QStringList{"run", "--help"}}) {
      QProcess p;
      p.setStandardOutputFile("/dev/full");
      p.start(WMR_CLI, args);
      QVERIFY(p.waitForFinished(20000));
      QVERIFY2(p.exitCode() == 70, qPrintable(args.join(' ')));
    }
  }

  // 10^6 steps keep about the memory of 10^4: the records are not kept, the metrics take
  // 12 bytes a step (the records took 3.5 KB).
  void longRunMemoryStaysFlat() {
#if defined(__SANITIZE_ADDRESS__)
    QSKIP("AddressSanitizer's quarantine keeps freed memory: the bound is the release build's");
#elif defined(__SANITIZE_THREAD__)
    QSKIP("ThreadSanitizer's shadow memory and history grow with the run: the bound is the release build's");
#endif
    QTemporaryDir dir;
    const auto scenarioFile = [&](int steps) {
      const QString path = dir.filePath(QString("rest-%1.wmr.json").arg(steps));
      QFile f(path);
      f.open(QIODevice::WriteOnly);
      f.write(QString(R"({"format": "wmr-nmpc-scenario", "version": 1, "name": "at-rest",
        "description": "At the goal from the start", "duration": %1,
        "reference": {"type": "parking", "goal": {"x": 0, "y": 0, "theta": 0}},
        "start": {"x": 0, "y": 0, "theta": 0},
        "controller": {"design": "region", "dt": 0.0864, "N": 10, "Q": [1, 1, 0.2], "R": [0.125, 0.8],
                       "alpha": 4, "beta": 1},
        "bounds": {"v_min": -0.25, "v_max": 0.6, "omega_min": -0.7, "omega_max": 0.7}})")
                  .arg(steps * 0.0864, 0, 'g', 17)
                  .toUtf8());
      return path;
    };
    // The peak resident memory of one CLI process (its own wait4, not the test's children).
    const auto peakKiB = [&](int steps) -> long {
      const QByteArray file = scenarioFile(steps).toUtf8();
      const pid_t pid = fork();
      if (pid == 0) {
        const int devnull = ::open("/dev/null", O_WRONLY);
        ::dup2(devnull, 1);
        ::dup2(devnull, 2);
        ::execl(WMR_CLI, WMR_CLI, "run", "--scenario", file.constData(), "--quiet", nullptr);
        ::_exit(127);
      }
      int status = 0;
      rusage ru{};
      if (::wait4(pid, &status, 0, &ru) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
      return ru.ru_maxrss;
    };
    const long small = peakKiB(10000), large = peakKiB(1000000);
    QVERIFY(small > 0 && large > 0);
    qInfo("peak RSS: %ld KiB for 10^4 steps, %ld KiB for 10^6 steps", small, large);
    // 10^6 x 12 bytes, doubled by the vectors' growth: 24 MB; the records would take GBs.
    QVERIFY2(large - small < 48 * 1024, qPrintable(QString("%1 KiB more").arg(large - small)));
  }
};

QTEST_GUILESS_MAIN(TestCliSignals)
#include "test_cli_signals.moc"
