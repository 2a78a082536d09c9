// `reproduce` end to end: all runs, Table I as CSV with the paper's values beside ours,
// per-run logs readable as CSV, and the figures.
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include "core/experiment/csv_log.hpp"
#include "core/experiment/reproduction.hpp"
#include "core/experiment/run_metadata.hpp"
#include "tests/untimed.hpp"
#include "widgets/report/paper_figures.hpp"

using namespace wmr;
using wmr::testing::untimedRun;

class TestReproduce : public QObject {
  Q_OBJECT
 private slots:
  void reproducesSectionV() {
    int calls = 0;
    const Reproduction rep = reproducePaper(untimedRun(Scenario{}), RunOptions{}, [&](int done, int total, const ReproducedRun&) {
      ++calls;
      QCOMPARE(total, 30);
      QCOMPARE(done, calls);
    });
    QCOMPARE(int(rep.runs.size()), 30);
    QTemporaryDir dir;
    RunDescription how;
    how.app = "test";
    how.version = "1.2.3";
    how.settings.solver.tolerance = 1e-8;
    writeReproduction(rep, dir.path().toStdString(), how);

    QFile table(dir.filePath("table1.csv"));
    QVERIFY(table.open(QIODevice::ReadOnly));
    const QStringList lines = QString(table.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 1 + 24);  // 8 parking cases x 3 designs
    const QStringList header = lines[0].split(',');
    for (const char* col : {"design", "case", "theta_r", "xe_mm", "ye_mm", "thetae_rad", "C_ms", "gamma",
                            "paper_xe_mm", "paper_gamma"})
      QVERIFY2(header.contains(col), col);
    for (const QString& line : lines.mid(1)) {
      const QStringList f = line.split(',');
      QCOMPARE(f.size(), header.size());
      if (f[0] == "equality") {
        QVERIFY2(std::abs(f[header.indexOf("xe_mm")].toDouble()) < 1.0, qPrintable(line));
        QVERIFY(!f[header.indexOf("paper_C_ms")].isEmpty());
      }
      if (f[0] == "none") QVERIFY(f[header.indexOf("paper_C_ms")].isEmpty());
    }

    QFile log(dir.filePath("logs/circle-region.csv"));
    QVERIFY(log.open(QIODevice::ReadOnly));
    QStringList rows = QString(log.readAll()).split('\n', Qt::SkipEmptyParts);
    rows.removeIf([](const QString& r) { return r.startsWith('#'); });  // the metadata
    QCOMPARE(rows[0].split(',').size(), int(csvColumns().size()));
    QCOMPARE(rows.size(), 1 + 125);  // 25 s at 0.2 s
    // Each log says which run it is, for File > Open run.
    const CsvLog read = readCsvLog(dir.filePath("logs/circle-region.csv").toStdString());
    const LoggedRun info = describeLog(read);
    QVERIFY(info.hasScenario && info.settings().scenario.name == "circle");
    QVERIFY(info.settings().scenario.design == TerminalDesign::Region);
    QCOMPARE(info.settings().solver.tolerance, 1e-8);
    QCOMPARE(info.description.app, std::string("test"));
    QVERIFY(info.description.simulated);
    QCOMPARE(info.description.outcome.steps, 125);
    QVERIFY(QFile::exists(dir.filePath("tracking.md")));

    const QStringList figures = widgets::renderPaperFigures(rep, dir.path());
    QCOMPARE(figures.size(), 5);
    for (const QString& f : figures) {
      const QImage img(f);
      QVERIFY2(!img.isNull() && img.width() >= 1000, qPrintable(f));
    }
  }
};

QTEST_MAIN(TestReproduce)
#include "test_reproduce.moc"
