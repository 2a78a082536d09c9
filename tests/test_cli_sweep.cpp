// `wmr-nmpc-cli sweep` as a user runs it: one CSV row per grid point, each the numbers of a
// single `run` of the same settings; JSON; the heat map; progress on stderr; and usage errors
// (exit 64) that name the flag for bad parameter names, ranges and metrics; Ctrl-C.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QRegularExpression>
#include <QtTest>
#include <cmath>
#include <csignal>
#include <sys/types.h>

#include "tests/cli_process.hpp"

using wmr::test::Result;
using wmr::test::cli;

class TestCliSweep : public QObject {
  Q_OBJECT
 private slots:
  // Every row is the closed loop that `run` gives for the same settings, to the last bit
  // (both print numbers that read back exactly).
  void rowsAreSingleRuns() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("sweep.csv");
    const Result s = cli({"sweep", "--scenario", "forward-90", "--design", "region", "--param", "N=20,30",
                          "--param", "q22=0.5,1", "--csv", csv, "--threads", "2"});
    QCOMPARE(s.code, 0);
    QVERIFY2(s.err.contains("4/4 cells (100 %)"), qPrintable(s.err));  // progress on stderr
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 1 + 4);
    const QStringList head = lines[0].split(',');
    QCOMPARE(head.mid(0, 3), (QStringList{"N", "q22", "design"}));
    for (int i = 1; i < lines.size(); ++i) {
      const QStringList row = lines[i].split(',');
      const auto col = [&](const char* name) { return row[head.indexOf(name)].toDouble(); };
      // Every cell is the run with the same two flags (both are rows of the one table).
      const Result one = cli({"run", "--scenario", "forward-90", "--design", "region", "--N", row[0], "--q22", row[1],
                              "--json", "--quiet"});
      QCOMPARE(one.code, 0);
      const QJsonObject m = QJsonDocument::fromJson(one.out.toUtf8()).object();
      QCOMPARE(col("xe_mm"), m["xe_mm"].toDouble());
      QCOMPARE(col("ye_mm"), m["ye_mm"].toDouble());
      QCOMPARE(col("theta_e"), m["thetae_rad"].toDouble());
      QCOMPARE(col("gamma"), m["gamma"].toDouble());
      QCOMPARE(int(col("failures")), m["failures"].toInt());
    }
  }

  void jsonAndMap() {
    QTemporaryDir dir;
    const QString png = dir.filePath("map.png");
    const Result s = cli({"sweep", "--scenario", "parallel-0", "--design", "compare", "--param", "alpha=2,4,8",
                          "--param", "q22=0.5,2", "--metric", "abs_ye_mm", "--show", "region", "--json",
                          "--png", png, "--quiet"});
#if WMR_CLI_DRAWS
    QCOMPARE(s.code, 0);
    // A PNG of 900 x 700 pixels (its IHDR chunk; QtGui is not linked here).
    QFile f(png);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray b = f.readAll();
    QVERIFY(b.startsWith("\x89PNG"));
    const auto be32 = [&](int at) {
      return (quint32(quint8(b[at])) << 24) | (quint32(quint8(b[at + 1])) << 16) |
             (quint32(quint8(b[at + 2])) << 8) | quint32(quint8(b[at + 3]));
    };
    QCOMPARE(be32(16), 900u);
    QCOMPARE(be32(20), 700u);
#else
    QCOMPARE(s.code, 64);
    QVERIFY(s.err.contains("--png: cannot draw the map"));
    return;
#endif
    const QJsonObject j = QJsonDocument::fromJson(s.out.toUtf8()).object();
    QCOMPARE(j["metric"].toString(), QString("abs_ye_mm"));
    QCOMPARE(j["cells_done"].toInt(), 6);
    QCOMPARE(j["axes"].toArray()[0].toObject()["spec"].toString(), QString("alpha=2,4,8"));
    const QJsonObject cell = j["cells"].toArray()[0].toObject();
    QCOMPARE(cell["alpha"].toDouble(), 2.0);
    QVERIFY(cell["designs"].toObject().contains("equality"));
    QVERIFY(cell["designs"].toObject()["region"].toObject().contains("c17a_margin"));
  }

  // An equality study parks every cell to within rounding: stderr and the JSON say that the
  // map's metric is constant within the solver's tolerance (and the map, drawn by the app's
  // widget, says it too: tests/test_gui_study.cpp). The progress starts at once, with no
  // estimate before a cell has finished.
  void constantMapSaysSo() {
    QTemporaryDir dir;
    const QString png = dir.filePath("map.png");
    QStringList args{"sweep", "--scenario", "forward-90", "--design", "equality", "--param", "q22=log:0.5:20:3",
                     "--param", "alpha=1:30:3", "--metric", "ye_mm", "--json"};
#if WMR_CLI_DRAWS
    args << "--png" << png;
#endif
    const Result s = cli(args);
    QCOMPARE(s.code, 0);
    QVERIFY2(s.err.contains("  0/9 cells (  0 %)  0.0 s elapsed, estimating...\n"), qPrintable(s.err));
    QVERIFY2(!s.err.contains("0/9 cells (  0 %)  0.0 s elapsed, about"), qPrintable(s.err));
    static const QRegularExpression said(
        "\nye_mm: constant within 0.001 mm, the solver's tolerance \\(all 9 cells [-0-9.e]+ to [-0-9.e]+ mm\\)\n");
    QVERIFY2(said.match(s.err).hasMatch(), qPrintable(s.err));
    const QJsonObject j = QJsonDocument::fromJson(s.out.toUtf8()).object();
    const QJsonObject spread = j["metric_spread"].toObject();
    QCOMPARE(spread["constant"].toBool(), true);
    QCOMPARE(spread["cells"].toInt(), 9);
    QCOMPARE(spread["noise_floor"].toDouble(), 1e-3);
    QVERIFY(std::abs(spread["hi"].toDouble()) < 1e-3 && std::abs(spread["lo"].toDouble()) < 1e-3);
#if WMR_CLI_DRAWS
    QVERIFY(QFile(png).size() > 1000);
#endif
    // The region design's offset is no rounding: its range, not "constant".
    const Result r = cli({"sweep", "--scenario", "forward-90", "--design", "region", "--param", "q22=0.5,20",
                          "--metric", "ye_mm", "--json", "--quiet"});
    QCOMPARE(r.code, 0);
    QVERIFY2(QRegularExpression("\nye_mm from [-0-9.e]+ to [-0-9.e]+ mm over 2 cells\n").match(r.err).hasMatch(),
             qPrintable(r.err));
    QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object()["metric_spread"].toObject()["constant"].toBool(),
             false);
  }

  // Presets are studies of their own; --param replaces their axes.
  void presetWithOwnAxis() {
    const Result s = cli({"sweep", "--preset", "feasible-horizon", "--param", "N=10,30", "--quiet"});
    QCOMPARE(s.code, 0);
    const QStringList lines = s.out.split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 3);
    // N = 10 puts the terminal equality out of reach: every solve fails, and the row says so.
    QVERIFY2(lines[1].startsWith("10,equality,every_solve_failed,,100,"), qPrintable(lines[1]));
    QVERIFY2(lines[2].startsWith("30,equality,completed,,100,"), qPrintable(lines[2]));
    QVERIFY2(s.err.contains("equality: 1 of 2 points failed every solve"), qPrintable(s.err));
  }

  // Ctrl-C stops the study: the cells finished so far are written, exit 130 (the table of
  // app/common/exit_codes.hpp), and stderr says how many.
  void interruptWritesTheFinishedCells() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("sweep.csv");
    QProcess p;
    // Ipopt's cells take long enough that the signal comes while they run.
    p.start(QStringLiteral(WMR_CLI), {"sweep", "--scenario", "forward-90", "--design", "region", "--param",
                                      "alpha=1:30:40", "--threads", "1", "--solver", "ipopt", "--csv", csv});
    QVERIFY(p.waitForStarted());
    p.setReadChannel(QProcess::StandardError);
    // Wait for the first cell.
    QByteArray err;
    while (!err.contains("1/40 cells (") && p.state() == QProcess::Running)
      if (p.waitForReadyRead(60000)) err += p.readAllStandardError();
    QVERIFY2(err.contains("1/40 cells"), err.constData());
    ::kill(pid_t(p.processId()), SIGINT);
    QVERIFY(p.waitForFinished(120000));
    err += p.readAllStandardError();
    QCOMPARE(p.exitStatus(), QProcess::NormalExit);
    QCOMPARE(p.exitCode(), 130);
    static const QRegularExpression said("interrupted by SIGINT \\(Ctrl-C\\): (\\d+) of 40 cells finished; writing those");
    const QRegularExpressionMatch m = said.match(QString::fromUtf8(err));
    QVERIFY2(m.hasMatch(), err.constData());
    const int done = m.captured(1).toInt();
    QVERIFY2(done >= 1 && done < 40, err.constData());
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 1 + done);  // the header and one row per finished cell
    QVERIFY(lines[1].startsWith("1,region,"));
  }

  void usageErrorsNameTheFlag_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("says");
    const QStringList base{"sweep", "--scenario", "forward-90"};
    QTest::newRow("unknown parameter") << base + QStringList{"--param", "q23=1:2:3"}
                                       << "--param: unknown parameter 'q23'; the parameters are dt, N, q11";
    QTest::newRow("bad range") << base + QStringList{"--param", "alpha=1:x:3"} << "--param: 'alpha=1:x:3': HI must be a number";
    QTest::newRow("log of zero") << base + QStringList{"--param", "q22=log:0:20:16"} << "--param: 'q22=log:0:20:16': a log range";
    QTest::newRow("out of range") << base + QStringList{"--param", "N=0:20:3"} << "--param: 'N=0:20:3': N = 0 is outside";
    QTest::newRow("same twice") << base + QStringList{"--param", "alpha=1,2", "--param", "alpha=3,4"}
                                << "--param: both axes sweep alpha";
    QStringList nine = base;
    for (const char* p : {"q11", "q22", "q33", "r11", "r22", "alpha", "beta", "N", "dt"})
      nine << "--param" << QString(p) + "=" + (QString(p) == "N" ? "10,20" : QString(p) == "dt" ? "0.1,0.2" : "1,2");
    QTest::newRow("nine") << nine << "--param: at most 8 axes";
    QTest::newRow("none") << base << "--param is required";
    QTest::newRow("two values to one --param") << base + QStringList{"--param", "alpha=1,2", "beta=1,2"}
                                               << "unexpected argument 'beta=1,2'";
    QTest::newRow("no scenario") << QStringList{"sweep", "--param", "alpha=1,2"} << "--scenario or --preset is required";
    QTest::newRow("scenario and preset") << base + QStringList{"--preset", "stall-map"}
                                         << "--preset and --scenario: give one of them";
    QTest::newRow("goal of a tracking") << QStringList{"sweep", "--scenario", "circle", "--param", "theta_r=0,1"}
                                        << "--param: theta_r is a parking goal's";
    QTest::newRow("metric") << base + QStringList{"--param", "alpha=1,2", "--metric", "nope"}
                            << "--metric: unknown metric 'nope'; the metrics are e_mm";
    QTest::newRow("preset") << QStringList{"sweep", "--preset", "nope"} << "--preset: unknown preset 'nope'";
    QTest::newRow("show") << base + QStringList{"--param", "alpha=1,2", "--show", "equality", "--design", "region"}
                          << "--show: 'equality' is not a design this study runs";
    QTest::newRow("threads") << base + QStringList{"--param", "alpha=1,2", "--threads", "-1"} << "--threads must be";
  }
  void usageErrorsNameTheFlag() {
    QFETCH(QStringList, args);
    QFETCH(QString, says);
    const Result r = cli(args);
    QCOMPARE(r.code, 64);
    QVERIFY2(r.err.contains(says), qPrintable(r.err));
    QVERIFY(r.out.isEmpty());  // refused before any cell ran
  }
};

QTEST_GUILESS_MAIN(TestCliSweep)
#include "test_cli_sweep.moc"
