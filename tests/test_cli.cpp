// The command-line tool as a user runs it: bench's table and JSON records with both KKT
// solvers, usage errors (exit 64, the flag named) for bad solver options, and run's compare
// mode (two designs in lock step, each one's metrics and log as if it had run alone); the
// exit-code table, --version, and each verb's --help against its generated man page.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QRegularExpression>
#include <QDir>
#include <QtTest>

#include "app/common/exit_codes.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

#include <stdexcept>

#include "app/cli/out_dir.hpp"
#include "tests/cli_process.hpp"

namespace {

using wmr::test::Result;
using wmr::test::cli;
using wmr::test::runProgram;

#ifdef WMR_GUI
// A user's environment without a display: PATH, and a home (Debian 13's MUMPS initialises
// Open MPI when the program loads, and Open MPI refuses to start without HOME). The
// sanitizers' options pass through, as they are the test run's and not the user's: without
// LeakSanitizer's suppressions, Open MPI 5's leak at load time failed every run.
QProcessEnvironment environmentWithoutADisplay() {
  QProcessEnvironment bare;  // no DISPLAY, no WAYLAND_DISPLAY, no QT_QPA_PLATFORM
  bare.insert("PATH", qEnvironmentVariable("PATH"));
  bare.insert("HOME", QDir::homePath());
  for (const char* name : {"ASAN_OPTIONS", "LSAN_OPTIONS", "UBSAN_OPTIONS", "TSAN_OPTIONS"})
    if (qEnvironmentVariableIsSet(name)) bare.insert(name, qEnvironmentVariable(name));
  return bare;
}
#endif

QString readFile(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

// A man page's text as words: roff's macro lines dropped, its escapes undone.
QStringList roffWords(const QStringList& lines) {
  QStringList words;
  for (QString line : lines) {
    if (line.startsWith('.')) continue;
    line.replace("\\fB", "").replace("\\fR", "").replace("\\fI", "").replace("\\-", "-");
    line.replace("\\&", "").replace("\\e", "\\");
    words += line.split(QRegularExpression("\\s+"), Qt::SkipEmptyParts);
  }
  return words;
}

// The man page's section of one verb: from its marker to the next verb's or section's.
QStringList manSection(const QString& page, const QString& verb) {
  const QStringList lines = page.split('\n');
  const qsizetype from = lines.indexOf(".\\\" verb: " + verb);
  if (from < 0) return {};
  QStringList out;
  for (qsizetype i = from + 1; i < lines.size(); ++i) {
    if (lines[i].startsWith(".\\\" verb: ") || lines[i].startsWith(".SH")) break;
    out << lines[i];
  }
  return out;
}

QStringList optionNames(const QString& text) {
  QStringList names;
  static const QRegularExpression option("(?<![\\w-])--[a-z][a-z0-9-]*");
  for (auto it = option.globalMatch(text); it.hasNext();) names << it.next().captured(0);
  names.removeDuplicates();
  names.sort();
  return names;
}

}  // namespace

class TestCli : public QObject {
  Q_OBJECT
 private slots:
  // The structured solver is a choice on the command line: the same closed loop as Ipopt's
  // (Table I's numbers to 0.1 mm and 1e-4 rad), and bench says which solver it timed.
  void riccatiSolverMatchesIpopt_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<QString>("design");
    QTest::newRow("forward-90/equality") << "forward-90" << "equality";
    QTest::newRow("forward-90/region") << "forward-90" << "region";
    QTest::newRow("parallel-0/region") << "parallel-0" << "region";
    QTest::newRow("eight/equality") << "eight" << "equality";
  }
  void riccatiSolverMatchesIpopt() {
    QFETCH(QString, scenario);
    QFETCH(QString, design);
    QJsonObject m[2];
    for (int i = 0; i < 2; ++i) {
      const Result r = cli({"run", "--scenario", scenario, "--design", design, "--json", "--quiet", "--tol", "1e-8", "--solver", i ? "riccati" : "ipopt"});
      QCOMPARE(r.code, 0);
      m[i] = QJsonDocument::fromJson(r.out.toUtf8()).object();
      QCOMPARE(m[i]["failures"].toInt(), 0);
    }
    for (const char* k : {"xe_mm", "ye_mm"})
      QVERIFY2(std::abs(m[0][k].toDouble() - m[1][k].toDouble()) < 0.1, k);
    QVERIFY(std::abs(m[0]["thetae_rad"].toDouble() - m[1]["thetae_rad"].toDouble()) < 1e-4);
    QVERIFY(std::abs(m[0]["gamma"].toDouble() - m[1]["gamma"].toDouble()) < 1e-3);

    QTemporaryDir dir;
    const QString path = dir.filePath("bench.json");
    const Result b = cli({"bench", "--scenarios", scenario, "--designs", design, "--N", "30",
                          "--solver", "riccati", "--json", path});
    QCOMPARE(b.code, 0);
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(QJsonDocument::fromJson(f.readAll()).array().first().toObject()["solver"].toString(),
             QString("riccati"));
  }

  void unknownSolverIsAUsageError() {
    const Result r = cli({"run", "--scenario", "forward-90", "--solver", "acados"});
    QCOMPARE(r.code, 64);
    QVERIFY(r.err.contains("--solver"));
  }

  // A run whose every solve failed is a failure: its summary, its JSON and its log say so in
  // the same words, and it exits 1 (the log and the metrics are still written).
  void everySolveFailedIsAFailure() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("failed.csv");
    const Result r = cli({"run", "--scenario", "forward-90", "--design", "equality", "--N", "2",
                          "--duration", "3", "--quiet", "--csv", csv});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.out.contains("forward-90 / equality: failed: every solve failed (10 of 10), 10 steps"),
             qPrintable(r.out));
    QVERIFY2(!r.out.contains("completed"), qPrintable(r.out));
    QVERIFY2(r.out.contains("WARNING: every solve failed (10 of 10)"), qPrintable(r.out));
    QVERIFY2(readFile(csv).contains("# outcome: failed: every solve failed (10 of 10)\n"),
             qPrintable(readFile(csv).left(2000)));
    const Result j = cli({"run", "--scenario", "forward-90", "--design", "equality", "--N", "2",
                          "--duration", "3", "--quiet", "--json"});
    QCOMPARE(j.code, 1);
    const QJsonObject o = QJsonDocument::fromJson(j.out.toUtf8()).object();
    QCOMPARE(o["end"].toString(), QString("every_solve_failed"));
    QCOMPARE(o["outcome"].toString(), QString("failed: every solve failed (10 of 10)"));
    QCOMPARE(o["failed_solves"].toInt(), 10);

    const Result ok = cli({"run", "--scenario", "forward-90", "--design", "equality",
                           "--duration", "3", "--quiet", "--json"});
    QCOMPARE(ok.code, 0);
    const QJsonObject k = QJsonDocument::fromJson(ok.out.toUtf8()).object();
    QCOMPARE(k["end"].toString(), QString("completed"));
    QCOMPARE(k["outcome"].toString(), QString("completed"));
    QCOMPARE(k["depends_on_machine"].toBool(), false);
  }

  // By default no solve is cut short by the clock; --paced, --robot and --time-limit make the
  // results depend on the machine, and the summary, the JSON and the log say so.
  void theSummarySaysWhetherTheClockLimitedTheSolves() {
    const Result plain = cli({"run", "--scenario", "forward-90", "--design", "region", "--duration", "3",
                              "--quiet"});
    QCOMPARE(plain.code, 0);
    QVERIFY2(plain.out.contains("not the clock: the same control on every machine"), qPrintable(plain.out));
    QTemporaryDir dir;
    const QString csv = dir.filePath("timed.csv");
    const Result timed = cli({"run", "--scenario", "forward-90", "--design", "region", "--duration", "3",
                              "--quiet", "--time-limit", "0.5", "--csv", csv});
    QCOMPARE(timed.code, 0);
    QVERIFY2(timed.out.contains("solves limited to 500.0 ms of wall clock: the control depends on the machine"),
             qPrintable(timed.out));
    QVERIFY2(readFile(csv).contains("# solver.deterministic: no:"), qPrintable(readFile(csv).left(3000)));
    const Result paced = cli({"run", "--scenario", "forward-90", "--design", "region", "--duration", "0.9",
                              "--quiet", "--paced", "--speed", "10", "--json"});
    QCOMPARE(paced.code, 0);
    const QJsonObject p = QJsonDocument::fromJson(paced.out.toUtf8()).object();
    QCOMPARE(p["depends_on_machine"].toBool(), true);
    QCOMPARE(p["time_limit_s"].toDouble(), 0.8 * 0.3);
  }

  // An unknown verb is an error whatever follows it: `VERB --help` of a verb that does not
  // exist printed the main usage and exited 0.
  void unknownVerbIsAnErrorEvenWithHelp_data() {
    QTest::addColumn<QStringList>("args");
    QTest::newRow("tutor --help") << QStringList{"tutor", "--help"};
    QTest::newRow("tutor") << QStringList{"tutor"};
    QTest::newRow("--help tutor") << QStringList{"--help", "tutor"};
    QTest::newRow("tutor --version") << QStringList{"tutor", "--version"};
  }
  void unknownVerbIsAnErrorEvenWithHelp() {
    QFETCH(QStringList, args);
    const Result r = cli(args);
    QCOMPARE(r.code, 64);
    QVERIFY2(r.err.contains("unknown verb 'tutor'"), qPrintable(r.err));
    QVERIFY(r.out.isEmpty());
    QCOMPARE(cli({"run", "--help"}).code, 0);  // a verb's help is still help
  }

  // Ipopt's own settings on the structured solver (the default) would do nothing.
  void ipoptSettingsNeedIpopt() {
    const Result r = cli({"run", "--scenario", "forward-90", "--linear-solver", "mumps", "--quiet"});
    QCOMPARE(r.code, 64);
    QVERIFY2(r.err.contains("--linear-solver is Ipopt's: add --solver ipopt"), qPrintable(r.err));
    QCOMPARE(cli({"run", "--scenario", "forward-90", "--solver", "ipopt", "--linear-solver", "mumps",
                  "--duration", "0.9", "--quiet"}).code, 0);
  }

  // The summary printed what rounding left of zero ("-0.000"), and C with three
  // decimals, 0.001 ms for a real-time iteration of 1.4 microseconds.
  void summaryShowsNoNegativeZeroAndTheDigitsOfC() {
    const Result r = cli({"run", "--scenario", "forward-90", "--design", "region", "--quiet",
                          "--solver", "riccati", "--rti"});
    QCOMPARE(r.code, 0);
    QVERIFY2(!QRegularExpression("-0\\.0*(?![0-9])").match(r.out).hasMatch(), qPrintable(r.out));
    const QRegularExpressionMatch m = QRegularExpression("median ([0-9.]+) ms").match(r.out);
    QVERIFY2(m.hasMatch(), qPrintable(r.out));
    const QString median = m.captured(1);
    QVERIFY2(median.toDouble() > 0.0, qPrintable(r.out));
    // Three significant digits below 1 ms ("0.00136", "0.0213", never "0.001"), two decimals
    // from 1 ms up, however fast the machine.
    // How long a step takes is not this test's business (benchmarks measure it).
    QVERIFY2(QRegularExpression("^(0\\.0*[1-9][0-9]{2}|[1-9][0-9]*\\.[0-9]{2})$").match(median).hasMatch(),
             qPrintable(median));
  }

  void benchWritesOneRecordPerCase_data() {
    QTest::addColumn<QString>("linearSolver");
    QTest::newRow("ldl") << "ldl";
    QTest::newRow("mumps") << "mumps";
  }
  void benchWritesOneRecordPerCase() {
    QFETCH(QString, linearSolver);
    QTemporaryDir dir;
    const QString path = dir.filePath("bench.json");
    const Result r = cli({"bench", "--scenarios", "forward-90,circle", "--designs", "equality,region",
                          "--N", "30", "--solver", "ipopt", "--linear-solver", linearSolver, "--json", path});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.out.startsWith("| design | scenario | N | steps | median (ms)"));
    QCOMPARE(r.out.count("\n| equality |") + r.out.count("\n| region |"), 4);

    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonArray records = QJsonDocument::fromJson(f.readAll()).array();
    QCOMPARE(records.size(), 4);
    for (const QJsonValue& v : records) {
      const QJsonObject o = v.toObject();
      for (const char* key : {"design", "scenario", "N", "steps", "median_ms", "p95_ms", "p99_ms",
                              "max_ms", "mean_iterations", "failures", "linear_solver"})
        QVERIFY2(o.contains(key), key);
      QCOMPARE(o["linear_solver"].toString(), linearSolver);
      QCOMPARE(o["N"].toInt(), 30);
      QCOMPARE(o["steps"].toInt(), o["scenario"].toString() == "circle" ? 125 : 100);
      QCOMPARE(o["failures"].toInt(), 0);
      const double median = o["median_ms"].toDouble(), p95 = o["p95_ms"].toDouble(),
                   p99 = o["p99_ms"].toDouble(), max = o["max_ms"].toDouble();
      QVERIFY(median > 0.0 && median <= p95 && p95 <= p99 && p99 <= max);
      QVERIFY(o["mean_iterations"].toDouble() >= 0.0);
      QVERIFY(o["most_iterations"].toDouble() >= o["mean_iterations"].toDouble());
      QCOMPARE(o["p99_step_median_ms"].toDouble(), p99);  // one loop: its own medians
    }
  }

  // With repetitions, each step's median over them: a p99 that no single slow sample of
  // one repetition can raise, at most the pooled maximum.
  void benchReportsTheTailOfStepMedians() {
    QTemporaryDir dir;
    const QString path = dir.filePath("bench.json");
    const Result r = cli({"bench", "--scenarios", "forward-90", "--designs", "region", "--N", "10",
                          "--solver", "riccati", "--repeat", "3", "--json", path, "--quiet"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonArray records = QJsonDocument::fromJson(f.readAll()).array();
    QCOMPARE(records.size(), 1);
    const QJsonObject o = records[0].toObject();
    QCOMPARE(o["repeat"].toInt(), 3);
    const double tail = o["p99_step_median_ms"].toDouble();
    QVERIFY2(tail > 0.0 && tail <= o["max_ms"].toDouble(), qPrintable(QString::number(tail)));
    QVERIFY(o["most_iterations"].toInt() >= 1);
  }

  void badSolverOptionsAreUsageErrors_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("named");
    QTest::newRow("unknown KKT solver") << QStringList{"--linear-solver", "ma57"} << "--linear-solver";
    QTest::newRow("negative time limit") << QStringList{"--time-limit", "-1"} << "--time-limit";
    QTest::newRow("NaN time limit") << QStringList{"--time-limit", "nan"} << "--time-limit";
    QTest::newRow("zero tolerance") << QStringList{"--tol", "0"} << "--tol";
    QTest::newRow("rti on ipopt") << QStringList{"--rti", "--solver", "ipopt"} << "--rti needs --solver riccati";
    // Bounded work: each of these once overflowed a conversion or ran for hours.
    QTest::newRow("dt 1e-300") << QStringList{"--dt", "1e-300"} << "--dt";
    QTest::newRow("dt 1e-6") << QStringList{"--dt", "1e-6"} << "--dt";
    QTest::newRow("duration 1e9") << QStringList{"--duration", "1e9"} << "--duration";
    QTest::newRow("too many steps") << QStringList{"--dt", "0.001", "--duration", "80000"} << "limit of";
    QTest::newRow("speed 1e-300") << QStringList{"--paced", "--speed", "1e-300"} << "--speed";
    QTest::newRow("time limit 1e10") << QStringList{"--time-limit", "1e10"} << "--time-limit";
    QTest::newRow("N 100000") << QStringList{"--N", "100000"} << "--N";
    // Messages that say what is wrong.
    QTest::newRow("value on a flag") << QStringList{"--json=1"} << "--json takes no value";
    QTest::newRow("bare --") << QStringList{"--"} << "'--' ends no option list";
  }
  void badSolverOptionsAreUsageErrors() {
    QFETCH(QStringList, args);
    QFETCH(QString, named);
    const Result r = cli(QStringList{"run", "--scenario", "forward-90", "--quiet"} + args);
    QCOMPARE(r.code, 64);
    QVERIFY2(r.err.contains(named), qPrintable(r.err));
  }

  // A scenario file saved by the app holds its solver and simulator settings: run starts
  // from them, and the flags given override them (the log's metadata records what ran).
  void scenarioFileSettingsAreTheDefaults() {
    QTemporaryDir dir;
    const QString file = dir.filePath("mine.wmr.json");
    {
      QFile f(file);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(R"({"name": "mine", "reference": {"type": "parking", "goal": {"x": 2, "y": 2, "theta": 1.5707963267948966}},
 "start": {"x": 0, "y": 0, "theta": 0}, "duration": 3,
 "controller": {"design": "equality", "dt": 0.3, "N": 30, "Q": [1, 1, 0.2], "R": [0.125, 0.8], "alpha": 4, "beta": 1},
 "solver": {"solver": "riccati", "tolerance": 1e-07, "max_iterations": 77, "time_limit": 3600},
 "simulator": {"noise": true, "noise_position": 0.002, "seed": 7}})");
    }
    const auto metadata = [&](const QStringList& extra) {
      const QString csv = dir.filePath("run.csv");
      const Result r = cli(QStringList{"run", "--scenario", file, "--quiet", "--csv", csv} + extra);
      return r.code == 0 ? readFile(csv) : "exit " + QString::number(r.code) + ": " + r.err;
    };
    const QString asSaved = metadata({});
    QVERIFY2(asSaved.contains("# solver.solver: riccati"), qPrintable(asSaved.left(2000)));
    QVERIFY(asSaved.contains("# solver.tolerance: 1e-07"));
    QVERIFY(asSaved.contains("# solver.max_iterations: 77"));
    QVERIFY(asSaved.contains("# simulator.noise: on"));
    QVERIFY(asSaved.contains("# simulator.noise_position: 0.002"));
    QVERIFY(asSaved.contains("# simulator.seed: 7"));
    const QString overridden = metadata({"--solver", "ipopt", "--max-iter", "50", "--sim-seed", "3", "--sim-delay"});
    QVERIFY2(overridden.contains("# solver.solver: ipopt"), qPrintable(overridden.left(2000)));
    QVERIFY(overridden.contains("# solver.tolerance: 1e-07"));  // not given: the file's
    QVERIFY(overridden.contains("# solver.max_iterations: 50"));
    QVERIFY(overridden.contains("# simulator.noise: on"));
    QVERIFY(overridden.contains("# simulator.actuation_delay: on"));
    QVERIFY(overridden.contains("# simulator.seed: 3"));
    // A bad value in the file is a data error naming the member.
    QString text = readFile(file);
    text.replace("\"max_iterations\": 77", "\"max_iterations\": 0");
    {
      QFile f(file);
      QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
      f.write(text.toUtf8());
    }
    const Result bad = cli({"run", "--scenario", file, "--quiet"});
    QCOMPARE(bad.code, 65);
    QVERIFY2(bad.err.contains("solver.max_iterations: out of range"), qPrintable(bad.err));
  }

  // --design compare: equality and region in lock step, a summary per lane, a JSON object
  // per design and a log per design; each lane's numbers are those of its design run alone.
  // An override or a hand-edited file makes a catalogue scenario custom, and the
  // summary, the JSON and the log say so.
  void overriddenScenarioIsNamedCustom() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("n10.csv");
    Result r = cli({"run", "--scenario", "forward-90", "--N", "25", "--duration", "0.9", "--quiet", "--json",
                    "--csv", csv, "--time-limit", "3600"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object()["scenario"].toString(), QString("custom-forward-90"));
    const QString log = readFile(csv);
    QVERIFY(log.contains("# scenario: custom-forward-90\n"));
    QVERIFY2(log.contains("# description: Custom parking to (2 m, 2 m, 90 deg), from forward-90 (changed: N)\n"),
             qPrintable(log.left(600)));
    // Only a shorter run: still the catalogue's.
    r = cli({"run", "--scenario", "forward-90", "--duration", "0.9", "--quiet", "--time-limit", "3600"});
    QVERIFY2(r.code == 0 && r.out.contains("forward-90 / equality:") && !r.out.contains("custom"), qPrintable(r.out));
    // A file that claims the name but holds another goal.
    const QString file = dir.filePath("claims.json");
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "wmr-nmpc-scenario", "version": 1, "name": "forward-90",
      "description": "Forward parking to (2 m, 2 m, 90 deg), paper Table I",
      "reference": {"type": "parking", "goal": {"x": 1, "y": 2, "theta": 1.5707963267948966}},
      "start": {"x": 0, "y": 0, "theta": 0}, "duration": 0.9,
      "controller": {"design": "equality", "dt": 0.3, "N": 30, "Q": [1, 1, 0.2], "R": [0.125, 0.8],
                     "alpha": 4, "beta": 1}})");
    f.close();
    r = cli({"run", "--scenario", file, "--quiet", "--time-limit", "3600"});
    QVERIFY2(r.code == 0 && r.out.contains("custom-forward-90 / equality:"), qPrintable(r.out + r.err));
  }

  void runCompareMode() {
    QTemporaryDir dir;
    const QStringList base{"run", "--scenario", "forward-90", "--duration", "3", "--quiet"};
    const QString csv = dir.filePath("run.csv");
    Result r = cli(base + QStringList{"--design", "compare", "--json", "--csv", csv});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QJsonObject both = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QCOMPARE(both.keys(), QStringList({"equality", "region"}));
    QVERIFY(!QFile::exists(csv));  // one file per design instead
    for (const QString design : {"equality", "region"}) {
      const QJsonObject lane = both[design].toObject();
      QCOMPARE(lane["design"].toString(), design);
      QCOMPARE(lane["scenario"].toString(), QString("forward-90"));
      QCOMPARE(lane["end"].toString(), QString("completed"));
      QCOMPARE(lane["steps"].toInt(), 10);  // 3 s at dt = 0.3 s

      QFile log(dir.filePath("run-" + design + ".csv"));
      QVERIFY2(log.open(QIODevice::ReadOnly), qPrintable(log.fileName()));
      // The metadata lines (docs/log-format.md), the header, one row per step.
      const QStringList lines = QString(log.readAll()).split('\n', Qt::SkipEmptyParts);
      QCOMPARE(lines.filter(QRegularExpression("^[^#]")).size(), 1 + 10);
      QVERIFY(lines.contains("# design: " + design));
      QVERIFY(lines.contains("# app: wmr-nmpc-cli"));

      const QString alone = dir.filePath("alone-" + design + ".csv");
      const Result one = cli(base + QStringList{"--design", design, "--json", "--csv", alone});
      QVERIFY2(one.code == 0, qPrintable(one.err));
      const QJsonObject single = QJsonDocument::fromJson(one.out.toUtf8()).object();
      for (const char* key : {"xe_mm", "ye_mm", "thetae_rad", "final_v", "final_omega", "gamma",
                              "failures", "steps", "controls_inside_bounds"})
        QVERIFY2(lane[key] == single[key], qPrintable(design + ": " + key));
      QCOMPARE(lane["iterations"].toObject()["mean"], single["iterations"].toObject()["mean"]);
      // The logs agree in every column but the solve time, which is each lane's own.
      QFile aloneLog(alone);
      QVERIFY(aloneLog.open(QIODevice::ReadOnly) && log.seek(0));
      QStringList a = QString(log.readAll()).split('\n'), b = QString(aloneLog.readAll()).split('\n');
      // The same metadata but for the time of writing; then the rows.
      const QRegularExpression comment("^#"), date("^# date: ");
      QStringList ma = a.filter(comment), mb = b.filter(comment);
      ma.removeIf([&](const QString& l) { return date.match(l).hasMatch(); });
      mb.removeIf([&](const QString& l) { return date.match(l).hasMatch(); });
      QCOMPARE(ma, mb);
      a.removeIf([&](const QString& l) { return comment.match(l).hasMatch(); });
      b.removeIf([&](const QString& l) { return comment.match(l).hasMatch(); });
      QCOMPARE(a.size(), b.size());
      const int ms = a[0].split(',').indexOf("solve_ms");
      for (int i = 0; i < a.size(); ++i) {
        QStringList fa = a[i].split(','), fb = b[i].split(',');
        if (ms >= 0 && i > 0 && fa.size() > ms && fb.size() > ms) fa.removeAt(ms), fb.removeAt(ms);
        QCOMPARE(fa, fb);
      }
    }

    // The human summary has both lanes.
    r = cli(base + QStringList{"--design", "compare"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("forward-90 / equality: completed") && r.out.contains("forward-90 / region: completed"),
             qPrintable(r.out));
    QVERIFY(r.out.indexOf("/ equality:") < r.out.indexOf("/ region:"));

    // One robot cannot run two designs; a design that is none of them is named.
    r = cli(base + QStringList{"--design", "compare", "--robot", "tcp:127.0.0.1:8101"});
    QCOMPARE(r.code, 64);
    QVERIFY2(r.err.contains("--design compare"), qPrintable(r.err));
    r = cli(base + QStringList{"--design", "both"});
    QCOMPARE(r.code, 64);
    QVERIFY2(r.err.contains("compare") && r.err.contains("'both'"), qPrintable(r.err));
    // The help says how compare mode names its logs.
    r = cli({"run", "--help"});
    QVERIFY2(r.out.contains("compare") && r.out.contains("run-equality.csv"), qPrintable(r.out));
  }

  // bench checks every name, horizon and output before its first loop.
  void benchRefusesBeforeRunning_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("named");
    QTest::newRow("N 100000") << QStringList{"--N", "100000"} << "--N";
    QTest::newRow("unknown scenario last") << QStringList{"--scenarios", "forward-90,nosuch"} << "nosuch";
    QTest::newRow("no designs") << QStringList{"--designs", ""} << "--designs";
    QTest::newRow("only commas") << QStringList{"--scenarios", ","} << "--scenarios";
    QTest::newRow("json into a missing folder") << QStringList{"--json", "/nonexistent/dir/b.json"} << "--json";
  }
  void benchRefusesBeforeRunning() {
    QFETCH(QStringList, args);
    QFETCH(QString, named);
    const Result r = cli(QStringList{"bench", "--N", "30"} + args);
    QVERIFY2(r.code == 64 || r.code == 65, qPrintable(QString::number(r.code) + r.err));
    QVERIFY2(r.err.contains(named), qPrintable(r.err));
    QVERIFY2(!r.out.contains("| equality |"), qPrintable(r.out));  // nothing ran
  }

  // Outputs are checked before the first step, writes are checked to the last byte, and a
  // robot that cannot be reached is reported on stderr with no metrics of a run that never
  // started.
  void outputsAndFaults() {
    Result r = cli({"run", "--scenario", "forward-90", "--quiet", "--csv", "/nonexistent/dir/run.csv"});
    QCOMPARE(r.code, 64);
    QVERIFY2(r.err.contains("--csv") && !r.err.contains("running"), qPrintable(r.err));
    r = cli({"run", "--scenario", "forward-90", "--duration", "3", "--quiet", "--csv", "/dev/full"});
    QCOMPARE(r.code, 70);
    QVERIFY2(r.err.contains("/dev/full"), qPrintable(r.err));
    QProcess full;
    full.setStandardOutputFile("/dev/full");
    full.start(QStringLiteral(WMR_CLI), {"run", "--scenario", "forward-90", "--duration", "3", "--quiet"});
    QVERIFY(full.waitForFinished(300000));
    QCOMPARE(full.exitCode(), 70);
    // A port where nothing listens (bound, then released).
    unsigned port = 0;
    {
      boost::asio::io_context io;
      boost::asio::ip::tcp::acceptor probe(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
      port = probe.local_endpoint().port();
    }
    QTemporaryDir dir;
    const QString csv = dir.filePath("never.csv");
    r = cli({"run", "--scenario", "forward-90", "--robot", QString("tcp:127.0.0.1:%1").arg(port), "--csv", csv, "--json"});
    QCOMPARE(r.code, wmr::exitcode::kRobotFault);
    QVERIFY2(r.err.contains("could not connect: "), qPrintable(r.err));
    QVERIFY2(r.out.isEmpty(), qPrintable(r.out));
    QVERIFY(!QFile::exists(csv));

    // reproduce onto a file: refused before its 30 runs.
    QFile blocker(dir.filePath("afile"));
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    r = cli({"reproduce", "--out", dir.filePath("afile"), "--no-figures"});
    QCOMPARE(r.code, 64);
    QVERIFY2(r.err.contains("--out") && !r.err.contains("[1/30]"), qPrintable(r.err));
  }

  // reproduce without --out: the current directory when it is writable, else $HOME, else a
  // usage error naming both (an installed tool started from `/` as a user).
  void reproduceDefaultsToAWritableFolder() {
    QTemporaryDir cwd, home;
    const std::string c = cwd.path().toStdString(), h = home.path().toStdString();
    const std::string missing = c + "/no-such-dir";
    const auto dir = [](const std::string& cwd, const std::string& home) {
      return QString::fromStdString(wmr::cli::defaultReproductionDir(cwd, home));
    };
    QCOMPARE(dir(c, h), cwd.filePath("wmr-nmpc-reproduction"));
    QCOMPARE(dir(missing, h), home.filePath("wmr-nmpc-reproduction"));
    QCOMPARE(dir("", h), home.filePath("wmr-nmpc-reproduction"));
    try {
      wmr::cli::defaultReproductionDir(missing, "");
      QFAIL("no writable folder, and no error");
    } catch (const std::runtime_error& e) {
      const QString what = e.what();
      QVERIFY2(what.contains("--out") && what.contains(QString::fromStdString(missing)) && what.contains("unset"),
               e.what());
    }

    // The whole tool, from a directory that is no source tree.
    const Result r = runProgram(QStringLiteral(WMR_CLI), {"reproduce", "--no-figures", "--quiet"},
                                QProcessEnvironment::systemEnvironment(), cwd.path());
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains(cwd.filePath("wmr-nmpc-reproduction") + "/table1.md"), qPrintable(r.out));
    for (const char* f : {"table1.md", "table1.csv", "tracking.md"})
      QVERIFY2(QFile::exists(cwd.filePath(QString("wmr-nmpc-reproduction/") + f)), f);
  }

  // --ipopt-options: a bad file is refused before the first step, with the file, the line and
  // the option named; a good one reaches every solve; ./ipopt.opt is never read.
  void ipoptOptionsFile() {
    QTemporaryDir dir;
    const auto write = [&](const char* name, const char* text) {
      QFile f(dir.filePath(name));
      f.open(QIODevice::WriteOnly);
      f.write(text);
      return dir.filePath(name);
    };
    const QStringList run{"run", "--scenario", "forward-90", "--design", "equality", "--duration", "3", "--json",
                          "--solver", "ipopt"};
    Result r = cli(run + QStringList{"--ipopt-options", write("bad.opt", "tol 1e-7\nmax_iters 4\n")});
    QCOMPARE(r.code, 64);
    QVERIFY2(r.err.contains("--ipopt-options") && r.err.contains("bad.opt:2") && r.err.contains("max_iters"),
             qPrintable(r.err));
    QVERIFY(r.out.isEmpty());

    const Result plain = cli(run);
    QVERIFY2(plain.code == 0, qPrintable(plain.err));
    r = cli(run + QStringList{"--ipopt-options", write("one.opt", "max_iter 1\n")});
    QVERIFY2(r.code == 1, qPrintable(r.err));  // every solve failed: a failure, said so
    const QJsonObject capped = QJsonDocument::fromJson(r.out.toUtf8()).object();
    const QJsonObject free = QJsonDocument::fromJson(plain.out.toUtf8()).object();
    QCOMPARE(free["failures"].toInt(), 0);
    QVERIFY2(capped["failures"].toInt() > 0, qPrintable(r.out));

    // The same run from a directory holding an ipopt.opt that would break every solve.
    write("ipopt.opt", "max_iter 0\nlinear_solver mumps\n");
    QProcess p;
    p.setWorkingDirectory(dir.path());
    p.start(QStringLiteral(WMR_CLI), run);
    QVERIFY(p.waitForFinished(300000));
    QCOMPARE(p.exitCode(), 0);
    const QJsonObject there = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
    for (const char* key : {"xe_mm", "ye_mm", "thetae_rad", "gamma", "failures", "steps"})
      QVERIFY2(there[key] == free[key], key);
    QCOMPARE(there["iterations"].toObject()["mean"], free["iterations"].toObject()["mean"]);
  }

  // Each verb's --help and its part of the man page the build generated (build/man) say
  // the same, word for word, and list the same verbs: both come from one CLI11 definition.
  void helpMatchesTheManPage() {
    const QString page = readFile(QStringLiteral(WMR_MAN_DIR "/wmr-nmpc-cli.1"));
    QVERIFY2(!page.isEmpty(), WMR_MAN_DIR "/wmr-nmpc-cli.1");
    const Result top = cli({"--help"});
    QCOMPARE(top.code, 0);
    QStringList verbs;
    static const QRegularExpression verbLine("^  ([a-z]+)\\b", QRegularExpression::MultilineOption);
    for (auto it = verbLine.globalMatch(top.out.mid(top.out.indexOf("Verbs:"))); it.hasNext();)
      verbs << it.next().captured(1);
    QStringList inPage;
    static const QRegularExpression marker("^\\.\\\\\" verb: (\\S+)$", QRegularExpression::MultilineOption);
    for (auto it = marker.globalMatch(page); it.hasNext();) inPage << it.next().captured(1);
    QCOMPARE(inPage, verbs);
    QVERIFY(verbs.contains("run") && verbs.contains("bench") && verbs.size() >= 5);
    for (const QString& verb : verbs) {
      const Result help = cli({verb, "--help"});
      QCOMPARE(help.code, 0);
      QStringList lines = help.out.split('\n');
      QVERIFY2(lines.first().startsWith("usage: wmr-nmpc-cli " + verb), qPrintable(lines.first()));
      lines.removeFirst();
      const QStringList helpWords = lines.join(' ').split(QRegularExpression("\\s+"), Qt::SkipEmptyParts);
      const QStringList manWords = roffWords(manSection(page, verb));
      QVERIFY2(helpWords.size() > 10, qPrintable(verb));
      QCOMPARE(manWords.join(' '), helpWords.join(' '));
    }
    // The synopsis line of each verb is its usage line.
    QVERIFY(page.contains(".SS \"wmr\\-nmpc\\-cli reproduce [options]\""));  // --out is optional
  }

  // The other two programs' man pages list exactly the options their help does.
  void otherProgramsMatchTheirManPages() {
    const QStringList programs{QStringLiteral(WMR_EMU)
#ifdef WMR_GUI
                               , QStringLiteral(WMR_GUI)
#endif
    };
    for (const QString& program : programs) {
      const QString name = QFileInfo(program).fileName();
      const QString page = readFile(QStringLiteral(WMR_MAN_DIR "/") + name + ".1");
      QVERIFY2(!page.isEmpty(), qPrintable(name));
      const Result help = runProgram(program, {"--help"});
      QCOMPARE(help.code, 0);
      QVERIFY2(help.out.startsWith("usage: " + name), qPrintable(help.out));
      const QString man = roffWords(page.split('\n')).join(' ');
      QCOMPARE(optionNames(man), optionNames(help.out));
      QVERIFY2(optionNames(help.out).size() >= 6, qPrintable(help.out));
    }
  }

  // The man pages point to what the package installs: the docs in share/doc/wmr-nmpc-lab
  // (never the source tree's docs/), a FILES section with the example scenarios' folder;
  // wmr-nmpc(1) has the FILE a desktop passes, and each page lists the exit codes its
  // program has, no other.
  // docs/parameters.md holds the table of parameters as the CLI prints it, and the man page
  // lists a flag for each row that a file holds (both made from the one table).
  void parametersDocIsTheTable() {
    const Result r = cli({"parameters", "--markdown"});
    QCOMPARE(r.code, 0);
    const QString doc = readFile(QStringLiteral(WMR_DOCS_DIR "/parameters.md"));
    const QString begin = "<!-- parameters: begin (wmr-nmpc-cli parameters --markdown) -->\n";
    const qsizetype from = doc.indexOf(begin), to = doc.indexOf("<!-- parameters: end -->");
    QVERIFY2(from >= 0 && to > from, "docs/parameters.md has lost its markers");
    QCOMPARE(doc.mid(from + begin.size(), to - from - begin.size()), r.out);
    const QString page = readFile(QStringLiteral(WMR_MAN_DIR "/wmr-nmpc-cli.1"));
    for (const char* flag : {"q11", "r22", "alpha", "v_min", "omega_max", "start_theta", "x_r"})
      QVERIFY2(page.contains(QString("\\-\\-") + flag) || page.contains(QString("--") + flag), flag);
    QVERIFY(cli({"parameters"}).out.contains("bounds.omega_min"));
  }

  void manPagesNameTheInstalledFiles() {
    const QRegularExpression codes("^\\.B (\\d+)$", QRegularExpression::MultilineOption);
    const auto exitCodes = [&](const QString& page) {
      QList<int> listed;
      for (auto it = codes.globalMatch(page.mid(page.indexOf(".SH \"EXIT STATUS\""))); it.hasNext();)
        listed << it.next().captured(1).toInt();
      return listed;
    };
    QStringList names{"wmr-nmpc-cli", "pioneer-emu"};
#ifdef WMR_GUI
    names << "wmr-nmpc";
#endif
    for (const QString& name : names) {
      const QString page = readFile(QStringLiteral(WMR_MAN_DIR "/") + name + ".1");
      QVERIFY2(!page.isEmpty(), qPrintable(name));
      QVERIFY2(!page.contains("docs/"), qPrintable(name + ": names the source tree's docs/"));
      QVERIFY2(page.contains("/share/doc/wmr\\-nmpc\\-lab"), qPrintable(name));
      const QString files = page.mid(page.indexOf(".SH FILES"));
      QVERIFY2(page.contains(".SH FILES") && files.contains("/share/doc/wmr\\-nmpc\\-lab"), qPrintable(name));
      if (name != "pioneer-emu")
        QVERIFY2(files.contains("/share/wmr\\-nmpc/scenarios"), qPrintable(name));
    }
    const QString cliPage = readFile(QStringLiteral(WMR_MAN_DIR "/wmr-nmpc-cli.1"));
    QVERIFY(cliPage.contains("/share/doc/wmr\\-nmpc\\-lab/theory.md"));  // --rti's help
    QCOMPARE(exitCodes(readFile(QStringLiteral(WMR_MAN_DIR "/pioneer-emu.1"))), (QList<int>{0, 64, 70}));
#ifdef WMR_GUI
    const QString app = readFile(QStringLiteral(WMR_MAN_DIR "/wmr-nmpc.1"));
    QCOMPARE(exitCodes(app), (QList<int>{0, 64, 65, wmr::exitcode::kNoDisplay}));
    QVERIFY2(app.contains(".SH ARGUMENTS\n.TP\n\\fIFILE\\fR\n"), qPrintable(app));
    QVERIFY2(app.contains(".B wmr\\-nmpc\n[options] [FILE]\n"), qPrintable(app));  // SYNOPSIS
    const Result help = runProgram(QStringLiteral(WMR_GUI), {"--help"});
    QVERIFY2(help.out.startsWith("usage: wmr-nmpc [options] [FILE]\n"), qPrintable(help.out));
    QVERIFY2(help.out.contains("\nArguments:\n  FILE "), qPrintable(help.out));
#endif
  }

  // One exit-code table: every code it lists is what its case exits with, and the man
  // page's EXIT STATUS lists exactly the table.
  void exitCodesAreTheTable() {
    namespace X = wmr::exitcode;
    QCOMPARE(cli({"scenarios"}).code, X::kOk);
    QCOMPARE(cli({"conditions", "--scenario", "circle"}).code, X::kOk);  // FAILs are a report
    QCOMPARE(cli({"run", "--scenario", "forward-90", "--no-such-option"}).code, X::kUsage);
    QCOMPARE(cli({"no-such-verb"}).code, X::kUsage);
    QCOMPARE(cli({}).code, X::kUsage);
    QCOMPARE(cli({"run"}).code, X::kUsage);  // --scenario is required
    QCOMPARE(cli({"bench", "--quiet", "--N", "abc"}).code, X::kUsage);
    const Result data = cli({"conditions", "--scenario", "no-such-scenario"});
    QCOMPARE(data.code, X::kDataError);
    QVERIFY2(data.err.contains("scenario error") && data.err.contains("no-such-scenario"), qPrintable(data.err));
    // kRobotFault and kFailure: outputsAndFaults.
    const QString page = readFile(QStringLiteral(WMR_MAN_DIR "/wmr-nmpc-cli.1"));
    const QString status = page.mid(page.indexOf(".SH \"EXIT STATUS\""));
    QList<int> listed, table;
    static const QRegularExpression code("^\\.B (\\d+)$", QRegularExpression::MultilineOption);
    for (auto it = code.globalMatch(status); it.hasNext();) listed << it.next().captured(1).toInt();
    for (const auto& e : X::kTable) table << e.code;
    QCOMPARE(listed, table);
    QCOMPARE(table, (QList<int>{0, 1, 64, 65, 69, 70, 130, 143}));
  }

  // bench --quiet keeps stderr quiet (it was accepted and never read); the table stays.
  void benchQuiet() {
    const QStringList args{"bench", "--scenarios", "forward-90", "--designs", "equality", "--N", "10"};
    const Result loud = cli(args);
    const Result quiet = cli(args + QStringList{"--quiet"});
    QCOMPARE(loud.code, 0);
    QCOMPARE(quiet.code, 0);
    QVERIFY2(loud.err.contains("solver riccati"), qPrintable(loud.err));  // the default
    QVERIFY2(quiet.err.isEmpty(), qPrintable(quiet.err));
    QVERIFY(quiet.out.contains("| equality | forward-90 | 10 |"));
  }

  // --version of every program is project()'s VERSION, and the desktop app answers --help,
  // --version and a bad --scenario without a display (its command line is read before Qt).
  void versions() {
    QCOMPARE(cli({"--version"}).out.trimmed(), QString("wmr-nmpc-cli " WMR_PROJECT_VERSION));
    QCOMPARE(runProgram(QStringLiteral(WMR_EMU), {"--version"}).out.trimmed(),
             QString("pioneer-emu " WMR_PROJECT_VERSION));
#ifdef WMR_GUI
    const QProcessEnvironment bare = environmentWithoutADisplay();
    const Result version = runProgram(QStringLiteral(WMR_GUI), {"--version"}, bare);
    QCOMPARE(version.code, 0);
    QCOMPARE(version.out.trimmed(), QString("wmr-nmpc " WMR_PROJECT_VERSION));
    const Result help = runProgram(QStringLiteral(WMR_GUI), {"--help"}, bare);
    QCOMPARE(help.code, 0);
    QVERIFY2(help.out.contains("--scenario NAME") && help.out.contains("--robot ADDRESS"), qPrintable(help.out));
    const Result bogus = runProgram(QStringLiteral(WMR_GUI), {"--scenario", "bogus"}, bare);
    QCOMPARE(bogus.code, wmr::exitcode::kDataError);
    QVERIFY2(bogus.err.contains("bogus") && !bogus.err.contains("platform"), qPrintable(bogus.err));
    const Result design = runProgram(QStringLiteral(WMR_GUI), {"--design", "both"}, bare);
    QCOMPARE(design.code, wmr::exitcode::kUsage);
    QVERIFY2(design.err.contains("--design"), qPrintable(design.err));
#endif
  }

#ifdef WMR_GUI
  // --help-page opens the help at a page and heading (the screenshot script's help shot);
  // a page or heading that is not in the help is a usage error that names it.
  void appOpensTheHelpAtAPage() {
    QTemporaryDir dir;
    QProcessEnvironment off = QProcessEnvironment::systemEnvironment();
    off.insert("QT_QPA_PLATFORM", "offscreen");
    off.insert("XDG_CONFIG_HOME", dir.filePath("config"));
    const QString shot = dir.filePath("help.png");
    const Result ok = runProgram(QStringLiteral(WMR_GUI),
                                 {"--help-page", "user-guide.md#presentation-mode", "--screenshot", shot, "--screenshot-delay", "0.5"}, off);
    QVERIFY2(ok.code == 0, qPrintable(ok.err));
    QVERIFY(QFileInfo(shot).size() > 0);
    for (const QString& wrong : {QString("nope.md"), QString("theory.md#no-such-heading")}) {
      const Result bad = runProgram(QStringLiteral(WMR_GUI), {"--help-page", wrong}, off);
      QCOMPARE(bad.code, wmr::exitcode::kUsage);
      QVERIFY2(bad.err.contains("--help-page") && bad.err.contains(wrong.section('#', 0, 0)), qPrintable(bad.err));
    }
  }

  // The app without a display says that it needs one and how to go headless, and exits 69:
  // no abort (134) and no crash dump of a library after Qt's message. Both ways: nothing
  // set at all, and a display named that nobody serves (Qt's own failure, caught).
  void appWithoutADisplaySaysSo() {
    const QProcessEnvironment bare = environmentWithoutADisplay();
    const auto checkRefusal = [](const Result& r) {
      QCOMPARE(r.code, wmr::exitcode::kNoDisplay);
      QVERIFY2(r.err.contains("needs a display") && r.err.contains("wmr-nmpc-cli --help") &&
                   r.err.contains("QT_QPA_PLATFORM=offscreen"),
               qPrintable(r.err));
      QVERIFY2(!r.err.contains("MPI") && !r.err.contains("Abort") && !r.err.contains("Signal"),
               qPrintable(r.err));
    };
    const Result none = runProgram(QStringLiteral(WMR_GUI), {}, bare);
    checkRefusal(none);
    QCOMPARE(none.err.count('\n'), 3);  // the advice alone: nothing of Qt's was tried
    // A scenario on the command line is still checked first (65 for a bad one, versions()).
    checkRefusal(runProgram(QStringLiteral(WMR_GUI), {"--scenario", "circle"}, bare));
    QProcessEnvironment gone = bare;
    gone.insert("DISPLAY", ":97531");
    gone.insert("QT_QPA_PLATFORM", "xcb");
    const Result unreachable = runProgram(QStringLiteral(WMR_GUI), {}, gone);
    checkRefusal(unreachable);
    QVERIFY2(unreachable.err.contains("xcb"), qPrintable(unreachable.err));  // Qt's reason first
  }
#endif
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
