// What an Ipopt options file can do to the command-line tool, run as a user runs it: it
// cannot write a file (given by --ipopt-options or by a scenario file), fake a result, name a
// linear solver that is not there, or put Ipopt's output on the stream of the results; what
// it may set is recorded in the log, content and all (docs/reliability.md).
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/cli_process.hpp"

namespace {

using wmr::test::Result;
using wmr::test::cli;

QByteArray readFile(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QString write(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
  QFile f(dir.filePath(name));
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return {};
  f.write(text);
  return dir.filePath(name);
}

const QStringList kRun{"run", "--scenario", "forward-90", "--duration", "3", "--solver", "ipopt"};

}  // namespace

class TestCliIpoptOptions : public QObject {
  Q_OBJECT
 private slots:
  // `output_file v.txt` truncated any file the user could write, and exited 0. Now the run
  // is a usage error naming the option, before anything is written, and the victim keeps
  // its bytes; the same from a scenario file's solver.ipopt_options.
  void anOptionsFileCannotWriteAFile_data() {
    QTest::addColumn<QString>("option");
    QTest::newRow("output_file") << "output_file";
    QTest::newRow("option_file_name") << "option_file_name";
  }
  void anOptionsFileCannotWriteAFile() {
    QFETCH(QString, option);
    QTemporaryDir dir;
    const QByteArray kept = "the user's own data\n";
    const QString victim = write(dir, "victim.txt", kept);
    const QString opt = write(dir, "o.opt", (option + " " + victim + "\n").toUtf8());
    const QString csv = dir.filePath("run.csv");
    Result r = cli(kRun + QStringList{"--ipopt-options", opt, "--csv", csv});
    QCOMPARE(r.code, 64);
    QVERIFY2(r.err.contains("o.opt:1") && r.err.contains("\"" + option + "\" is refused"), qPrintable(r.err));
    QCOMPARE(readFile(victim), kept);
    QVERIFY(!QFile::exists(csv));

    const QString scenario = write(dir, "mine.wmr.json", R"({"name": "mine",
 "reference": {"type": "parking", "goal": {"x": 2, "y": 2, "theta": 1.5707963267948966}},
 "start": {"x": 0, "y": 0, "theta": 0}, "duration": 3,
 "controller": {"design": "equality", "dt": 0.3, "N": 30, "Q": [1, 1, 0.2], "R": [0.125, 0.8], "alpha": 4, "beta": 1},
 "solver": {"solver": "ipopt", "ipopt_options": ")" + opt.toUtf8() + R"("}})");
    r = cli({"run", "--scenario", scenario, "--csv", csv});
    QCOMPARE(r.code, 64);
    QVERIFY2(r.err.contains("solver.ipopt_options") && r.err.contains("\"" + option + "\" is refused"),
             qPrintable(r.err));
    QCOMPARE(readFile(victim), kept);
    QVERIFY(!QFile::exists(csv));
  }

  // obj_scaling_factor -1 maximised the cost and reported 100 of 100 steps solved; tol 1e10
  // reported solved too. Both are refused with the option named.
  void anOptionsFileCannotFakeAResult_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("option");
    QTest::newRow("maximise") << "obj_scaling_factor -1" << "obj_scaling_factor";
    QTest::newRow("loose tol") << "tol 1e10" << "tol";
    QTest::newRow("relaxed bounds") << "bound_relax_factor 1" << "bound_relax_factor";
  }
  void anOptionsFileCannotFakeAResult() {
    QFETCH(QString, text);
    QFETCH(QString, option);
    QTemporaryDir dir;
    const Result r = cli(kRun + QStringList{"--json", "--ipopt-options", write(dir, "f.opt", text.toUtf8() + "\n")});
    QCOMPARE(r.code, 64);
    QVERIFY2(r.err.contains("f.opt:1") && r.err.contains("\"" + option + "\" is refused"), qPrintable(r.err));
    QVERIFY(r.out.isEmpty());
  }

  // linear_solver ma57 aborted the program on step 2 (an uncaught INVALID_WARMSTART), with the
  // robot connected and the CSV at 0 bytes. Debian's Ipopt has no HSL solver: refused before
  // the run, saying what there is.
  void anAbsentLinearSolverIsRefusedUpFront() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("run.csv");
    const Result r = cli(kRun + QStringList{"--ipopt-options", write(dir, "ma57.opt", "linear_solver ma57\n"), "--csv", csv});
    QCOMPARE(r.code, 64);
    QVERIFY2(r.err.contains("ma57.opt:1") && r.err.contains("\"ma57\"") && r.err.contains("mumps"), qPrintable(r.err));
    QVERIFY(!QFile::exists(csv));
  }

  // print_level 12 put 12.6 MB on standard output and broke --json. Ipopt's output goes to
  // standard error (--ipopt-print), and from a file it is refused.
  void ipoptOutputNeverReachesStandardOutput() {
    const Result r = cli(kRun + QStringList{"--json", "--ipopt-print", "5"});
    QCOMPARE(r.code, 0);
    QJsonParseError e;
    const QJsonDocument doc = QJsonDocument::fromJson(r.out.toUtf8(), &e);
    QVERIFY2(e.error == QJsonParseError::NoError && doc.isObject(), qPrintable(r.out.left(300)));
    QVERIFY(doc.object().contains("steps"));
    QVERIFY2(r.err.contains("This is Ipopt version") && r.err.contains("iter"), qPrintable(r.err.left(300)));

    QTemporaryDir dir;
    const Result file = cli(kRun + QStringList{"--json", "--ipopt-options", write(dir, "p.opt", "print_level 12\n")});
    QCOMPARE(file.code, 64);
    QVERIFY2(file.err.contains("\"print_level\" is refused") && file.err.contains("--ipopt-print"), qPrintable(file.err));
    QVERIFY(file.out.isEmpty());
  }

  // The log records what the file said, not only its path: the file may change or go.
  void theLogRecordsTheOptionsContent() {
    QTemporaryDir dir;
    const QString opt = write(dir, "ok.opt", "tol 1e-7   # tighter than core's\nmax_iter 50\n");
    const QString csv = dir.filePath("run.csv");
    const Result r = cli(kRun + QStringList{"--quiet", "--ipopt-options", opt, "--csv", csv});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QString log = QString::fromUtf8(readFile(csv));
    QVERIFY2(log.contains("# solver.ipopt_options: " + opt + "\n"), qPrintable(log.left(3000)));
    QVERIFY2(log.contains("# solver.ipopt_options_content: tol=1e-07; max_iter=50\n"), qPrintable(log.left(3000)));
  }
};

QTEST_GUILESS_MAIN(TestCliIpoptOptions)
#include "test_cli_ipopt_options.moc"
