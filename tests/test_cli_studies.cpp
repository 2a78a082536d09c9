// Long studies as a user runs them: `sweep` over three or more parameters (the full grid, a
// seeded Latin hypercube, the map's slice), `robustness` (paired starts, the summary, --list,
// the map), a study killed with SIGKILL midway and resumed to the same bytes, Ctrl-C saying
// how to resume, and the MPI path (`mpirun --oversubscribe -np 3` on loopback) writing the
// bytes of one process.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <csignal>
#include <sys/types.h>

#include "tests/cli_process.hpp"

using wmr::test::Result;
using wmr::test::cli;

namespace {

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QStringList rows(const QByteArray& csv) { return QString::fromUtf8(csv).split('\n', Qt::SkipEmptyParts); }

int lineCount(const QString& path) { return int(readAll(path).count('\n')); }

// Runs the CLI with `args`, SIGKILLs it once its journal holds `lines` points (the journal's
// first line is its header), and returns what it printed.
QByteArray killMidway(const QStringList& args, const QString& journal, int lines) {
  QProcess p;
  p.start(QStringLiteral(WMR_CLI), args);
  if (!p.waitForStarted()) return {};
  while (p.state() == QProcess::Running && lineCount(journal) < 1 + lines) p.waitForFinished(50);
  p.kill();  // SIGKILL: no handler runs, nothing is written at the end
  p.waitForFinished(60000);
  return p.readAllStandardError();
}

#if WMR_CLI_MPI
Result mpirun(int ranks, const QStringList& args) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  // The CI runs as root; Open MPI refuses it without both.
  env.insert("OMPI_ALLOW_RUN_AS_ROOT", "1");
  env.insert("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1");
  // Loopback only: shared memory and TCP on lo, no probing of other interfaces.
  env.insert("OMPI_MCA_btl", "self,vader,tcp");
  env.insert("OMPI_MCA_btl_tcp_if_include", "lo");
  env.insert("OMPI_MCA_oob_tcp_if_include", "lo");
#if defined(__SANITIZE_ADDRESS__)
  // Open MPI keeps some of MPI_Init's allocations past MPI_Finalize, and its libraries have
  // no frame pointers: the full unwinder gives LeakSanitizer the Open MPI frames that
  // scripts/sanitizer.supp names, so that only those are left out.
  env.insert("ASAN_OPTIONS", env.value("ASAN_OPTIONS") + ":fast_unwind_on_malloc=0");
#endif
  return wmr::test::runProgram(QStandardPaths::findExecutable("mpirun"),
                               QStringList{"--oversubscribe", "-np", QString::number(ranks), WMR_CLI} + args, env);
}
#endif

}  // namespace

class TestCliStudies : public QObject {
  Q_OBJECT
 private slots:
  // Three parameters: the full grid, one row per point, the first axis varying fastest, each
  // row the one that a sweep of that point alone writes.
  void threeParameterGrid() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("grid.csv");
    const QStringList study{"sweep", "--scenario", "forward-90", "--design", "region", "--duration", "3",
                            "--no-timing"};
    const Result s = cli(study + QStringList{"--param", "alpha=2,4", "--param", "q22=0.5,1", "--param",
                                             "r11=0.1,0.2", "--csv", csv, "--threads", "2"});
    QCOMPARE(s.code, 0);
    QVERIFY2(s.err.contains("8/8 cells (100 %)"), qPrintable(s.err));
    QVERIFY2(s.err.contains("cells/s, 0 failed"), qPrintable(s.err));  // the rate and the failures
    const QStringList lines = rows(readAll(csv));
    QCOMPARE(lines.size(), 1 + 8);
    QVERIFY2(lines[0].startsWith("alpha,q22,r11,design,end,"), qPrintable(lines[0]));
    QVERIFY2(!lines[0].contains("c_median_ms"), qPrintable(lines[0]));  // --no-timing
    QVERIFY(lines[1].startsWith("2,0.5,0.1,region,"));
    QVERIFY(lines[2].startsWith("4,0.5,0.1,region,"));
    QVERIFY(lines[3].startsWith("2,1,0.1,region,"));
    QVERIFY(lines[8].startsWith("4,1,0.2,region,"));
    QVERIFY2(!QFile::exists(csv + ".journal"), "a finished study's journal is removed");
    const Result one = cli(study + QStringList{"--param", "alpha=4", "--param", "q22=1", "--param", "r11=0.1"});
    QCOMPARE(one.code, 0);
    QCOMPARE(rows(one.out.toUtf8()).value(1), lines[4]);
  }

  // --samples: a seeded Latin hypercube, one point in each of N strata of every axis's range;
  // the same seed the same points, another seed others.
  void latinHypercube() {
    const QStringList study{"sweep", "--scenario", "forward-90", "--design", "region", "--duration", "2",
                            "--no-timing", "--quiet", "--param", "alpha=2:6:3", "--param", "q22=log:0.5:2:3",
                            "--param", "N=10,20,30", "--samples", "5"};
    const Result a = cli(study + QStringList{"--seed", "7"});
    QCOMPARE(a.code, 0);
    const QStringList lines = rows(a.out.toUtf8());
    QCOMPARE(lines.size(), 1 + 5);
    QSet<int> alphaStrata, q22Strata;
    for (int i = 1; i < lines.size(); ++i) {
      const QStringList row = lines[i].split(',');
      const double alpha = row[0].toDouble(), q22 = row[1].toDouble(), N = row[2].toDouble();
      QVERIFY(alpha >= 2 && alpha < 6);
      alphaStrata << int((alpha - 2) / 4 * 5);
      q22Strata << int(std::log(q22 / 0.5) / std::log(4.0) * 5);
      QVERIFY2(N == 10 || N == 20 || N == 30, qPrintable(lines[i]));
    }
    QCOMPARE(alphaStrata.size(), 5);
    QCOMPARE(q22Strata.size(), 5);
    QCOMPARE(cli(study + QStringList{"--seed", "7"}).out, a.out);
    QVERIFY(cli(study + QStringList{"--seed", "8"}).out != a.out);
    const Result png = cli(study + QStringList{"--png", "/tmp/never.png"});
    QCOMPARE(png.code, 64);
    QVERIFY2(png.err.contains("--png: a map needs a grid"), qPrintable(png.err));
  }

  // Past two axes --png draws a slice: the pair that explains most of the metric (here the
  // horizon, which decides whether the equality design reaches its goal at all), or the
  // pair and values named.
  void sliceOfAGrid() {
#if WMR_CLI_DRAWS
    QTemporaryDir dir;
    const QString png = dir.filePath("slice.png");
    const QStringList study{"sweep", "--scenario", "forward-90", "--design", "equality", "--duration", "3",
                            "--quiet", "--param", "q33=1,2", "--param", "N=10,30", "--param", "r22=0.1,0.2",
                            "--png", png, "--csv", dir.filePath("s.csv")};
    const Result s = cli(study);
    QCOMPARE(s.code, 0);
    QVERIFY2(s.err.contains("the pair that explains most"), qPrintable(s.err));
    static const QRegularExpression pair("--slice (\\w+),(\\w+) --at");
    const QRegularExpressionMatch m = pair.match(s.err);
    QVERIFY2(m.hasMatch() && (m.captured(1) == "N" || m.captured(2) == "N"), qPrintable(s.err));
    QVERIFY(QFileInfo(png).size() > 1000);
    const Result named = cli(study + QStringList{"--slice", "q33,r22", "--at", "N=30"});
    QCOMPARE(named.code, 0);
    QVERIFY2(named.err.contains("--slice q33,r22 --at N=30\n"), qPrintable(named.err));
    const Result off = cli(study + QStringList{"--slice", "q33,r22", "--at", "N=20"});
    QCOMPARE(off.code, 64);
    QVERIFY2(off.err.contains("--at: N=20 is not a value of the grid of N"), qPrintable(off.err));
#else
    QSKIP("this build draws no maps");
#endif
  }

  // A sweep killed with SIGKILL midway, then resumed: the CSV is byte for byte that of an
  // uninterrupted run, and the resumed run ran only the cells the journal did not hold.
  void sweepResumesAfterAKill() {
    QTemporaryDir dir;
    const QString whole = dir.filePath("whole.csv"), part = dir.filePath("part.csv");
    // Ipopt's cells of 100 steps take long enough that the kill comes midway.
    const QStringList study{"sweep", "--scenario", "forward-90", "--design", "region", "--solver", "ipopt",
                            "--no-timing", "--threads", "1", "--param", "alpha=2:8:4", "--param", "q22=0.5,1,2"};
    QCOMPARE(cli(study + QStringList{"--csv", whole, "--quiet"}).code, 0);
    killMidway(study + QStringList{"--csv", part}, part + ".journal", 6);
    const int kept = lineCount(part + ".journal") - 1;
    QVERIFY2(kept >= 6 && kept < 12, qPrintable(QString::number(kept)));
    QVERIFY(!QFile::exists(part));  // the kill came before any output
    const Result resumed = cli(study + QStringList{"--csv", part, "--resume"});
    QCOMPARE(resumed.code, 0);
    QVERIFY2(resumed.err.contains(QString("resuming: %1 of 12 cells done").arg(kept)), qPrintable(resumed.err));
    QCOMPARE(readAll(part), readAll(whole));
    // A journal is never resumed into another study.
    killMidway(study + QStringList{"--csv", part}, part + ".journal", 1);
    const Result other = cli({"sweep", "--scenario", "forward-90", "--design", "region", "--solver", "ipopt",
                              "--no-timing", "--threads", "1", "--param", "alpha=2:8:5", "--param", "q22=0.5,1,2", "--csv", part, "--resume"});
    QCOMPARE(other.code, 64);
    QVERIFY2(other.err.contains("the journal of another study"), qPrintable(other.err));
  }

  // Ctrl-C: the finished cells written, and how to resume said.
  void interruptSaysHowToResume() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("i.csv");
    QProcess p;
    p.start(QStringLiteral(WMR_CLI), {"sweep", "--scenario", "forward-90", "--design", "region", "--param",
                                      "alpha=1:30:40", "--threads", "1", "--solver", "ipopt", "--csv", csv});
    QVERIFY(p.waitForStarted());
    while (p.state() == QProcess::Running && lineCount(csv + ".journal") < 2) p.waitForFinished(50);
    ::kill(pid_t(p.processId()), SIGINT);
    QVERIFY(p.waitForFinished(120000));
    QCOMPARE(p.exitCode(), 130);
    const QString err = QString::fromUtf8(p.readAllStandardError());
    QVERIFY2(err.contains("the finished points are kept in " + csv + ".journal: run the same command with --resume"),
             qPrintable(err));
    QVERIFY(QFile::exists(csv + ".journal"));
  }

  // robustness: the same starts for every combination (paired), one summary row per
  // combination, --list naming exactly the starts where one combination failed and the
  // other did not, the same bytes from the same seed.
  void robustnessIsPaired() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("r.csv");
    // N = 10 is too short for the terminal equality from most starts: failures to list.
    const QStringList study{"robustness", "--scenario", "forward-90", "--starts", "6", "--seed", "3",
                            "--designs", "equality,region", "--horizons", "10", "--duration", "3",
                            "--no-timing", "--list", "--csv", csv};
    const Result r = cli(study);
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.startsWith("| design | solver | N | loops |"), qPrintable(r.out));
    QVERIFY2(r.out.contains("\n| equality | riccati | 10 | 6 |"), qPrintable(r.out));
    QVERIFY2(r.out.contains("\n| region | riccati | 10 | 6 |"), qPrintable(r.out));
    const QStringList lines = rows(readAll(csv));
    QCOMPARE(lines.size(), 1 + 12);
    QCOMPARE(lines[0], QString("start,x,y,theta,design,solver,N,end,steps,failed_steps,e_mm,gamma"));
    QSet<QString> listed;
    for (int s = 0; s < 6; ++s) {
      const QStringList a = lines[1 + 2 * s].split(','), b = lines[2 + 2 * s].split(',');
      QCOMPARE(a.mid(0, 4), b.mid(0, 4));  // the same start for both designs
      QCOMPARE(a[4], QString("equality"));
      QCOMPARE(b[4], QString("region"));
      if ((a[9].toInt() > 0) != (b[9].toInt() > 0)) listed << a[0];
    }
    QSet<QString> said;
    static const QRegularExpression only("^start (\\d+) \\(.*\\): only ", QRegularExpression::MultilineOption);
    for (auto it = only.globalMatch(r.out); it.hasNext();) said << it.next().captured(1);
    QCOMPARE(said, listed);
    const QByteArray first = readAll(csv);
    QCOMPARE(cli(study).out, r.out);
    QCOMPARE(readAll(csv), first);
#if WMR_CLI_DRAWS
    const QString png = dir.filePath("r.png");
    QCOMPARE(cli(study + QStringList{"--png", png, "--quiet"}).code, 0);
    QVERIFY(QFileInfo(png).size() > 1000);
#endif
  }

  void robustnessResumesAfterAKill() {
    QTemporaryDir dir;
    const QString whole = dir.filePath("whole.csv"), part = dir.filePath("part.csv");
    const QStringList study{"robustness", "--starts", "12", "--duration", "4", "--no-timing", "--threads", "1",
                            "--solvers", "ipopt"};
    const Result full = cli(study + QStringList{"--csv", whole, "--quiet"});
    QCOMPARE(full.code, 0);
    killMidway(study + QStringList{"--csv", part}, part + ".journal", 6);
    const Result resumed = cli(study + QStringList{"--csv", part, "--resume"});
    QCOMPARE(resumed.code, 0);
    QVERIFY2(resumed.err.contains("resuming: "), qPrintable(resumed.err));
    QCOMPARE(readAll(part), readAll(whole));
    QCOMPARE(resumed.out, full.out);  // the summary table
  }

  void robustnessUsageErrors() {
    QCOMPARE(cli({"robustness", "--scenario", "circle"}).code, 64);
    QVERIFY(cli({"robustness", "--scenario", "circle"}).err.contains("not a parking scenario"));
    QVERIFY(cli({"robustness", "--solvers", "nope"}).err.contains("unknown solver 'nope'"));
    QVERIFY(cli({"robustness", "--ring", "3:1"}).err.contains("0 <= inner < outer"));
    QVERIFY(cli({"robustness", "--ring", "1:3", "--box", "2"}).err.contains("--box and --ring"));
    QVERIFY(cli({"robustness", "--resume"}).err.contains("--resume: give the study's --journal"));
  }

  // mpirun --oversubscribe -np 3 on loopback: rank 0 writes the bytes of one process, for
  // both verbs.
  void mpiWritesTheBytesOfOneProcess() {
#if WMR_CLI_MPI
    QTemporaryDir dir;
    const QStringList sweep{"sweep", "--scenario", "forward-90", "--design", "region", "--duration", "3",
                            "--no-timing", "--quiet", "--param", "alpha=2,4,6", "--param", "q22=0.5,2",
                            "--param", "N=10,30"};
    const Result one = cli(sweep + QStringList{"--csv", dir.filePath("one.csv"), "--threads", "1"});
    QCOMPARE(one.code, 0);
    const Result three = mpirun(3, sweep + QStringList{"--csv", dir.filePath("mpi.csv")});
    QVERIFY2(three.code == 0, qPrintable(three.err));
    QVERIFY2(three.err.contains("cells on 3 MPI ranks"), qPrintable(three.err));
    QCOMPARE(readAll(dir.filePath("mpi.csv")), readAll(dir.filePath("one.csv")));
    QCOMPARE(rows(readAll(dir.filePath("mpi.csv"))).size(), 1 + 12);
    const QStringList robust{"robustness", "--starts", "8", "--designs", "equality,region", "--horizons", "10,30",
                             "--duration", "3", "--no-timing", "--quiet", "--list"};
    const Result r1 = cli(robust + QStringList{"--csv", dir.filePath("r1.csv")});
    QCOMPARE(r1.code, 0);
    const Result r3 = mpirun(3, robust + QStringList{"--csv", dir.filePath("r3.csv")});
    QVERIFY2(r3.code == 0, qPrintable(r3.err));
    QVERIFY2(r3.err.contains("on 3 MPI ranks"), qPrintable(r3.err));
    QCOMPARE(r3.out, r1.out);
    QCOMPARE(readAll(dir.filePath("r3.csv")), readAll(dir.filePath("r1.csv")));
#else
    QSKIP("this build has no MPI (Open MPI's libopenmpi-dev was not found)");
#endif
  }
};

QTEST_GUILESS_MAIN(TestCliStudies)
#include "test_cli_studies.moc"
