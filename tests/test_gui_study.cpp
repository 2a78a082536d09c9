// The Study dock: presets that load their scenario and explain themselves, a study that runs
// off the GUI thread and fills the map in live, the (17) boundary over the map, hover and
// click (the cell's settings run in the main window), cancel, exports, and bad ranges.
#include <QComboBox>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "app/gui/main_window.hpp"
#include "app/gui/study_dock.hpp"
#include "app/gui/study_session.hpp"
#include "core/experiment/study/presets.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/study/study_map.hpp"
#include "widgets/study/study_panel.hpp"

#include "tests/gui_test_support.hpp"

using namespace wmr;
using gui::StudyDock;
using widgets::StudyPanel;

namespace {

void setAxes(StudyPanel* p, const QString& design, const QString& x, const QString& xs, const QString& y,
             const QString& ys) {
  p->presetBox()->setCurrentIndex(0);
  p->designBox()->setCurrentText(design);
  p->axisParam(0)->setCurrentText(x);
  p->axisEdit(0)->setText(xs);
  if (y.isEmpty()) p->axisParam(1)->setCurrentIndex(0);
  else p->axisParam(1)->setCurrentText(y);
  p->axisEdit(1)->setText(ys);
}

int doneCells(const widgets::StudyMap* m) {
  int n = 0;
  for (const study::CellResult& r : m->cells()) n += r.done ? 1 : 0;
  return n;
}

QPoint cellCentre(const widgets::StudyMap* m, int column, int row) {
  return QPoint(int(m->xAxis->coordToPixel(column)), int(m->yAxis->coordToPixel(row)));
}

}  // namespace

class TestGuiStudy : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void presetLoadsItsScenarioAndSaysWhatItTeaches() {
    gui::MainWindow w;
    StudyPanel* p = w.studyDock()->panel();
    QCOMPARE(p->presetBox()->count(), 1 + int(study::presets().size()));
    p->presetBox()->setCurrentText("Remove the stall");
    QCOMPARE(w.currentScenario().name, std::string("parallel-0"));
    QVERIFY(p->explanationLabel()->text().contains("q22"));
    QCOMPARE(p->designBox()->currentText(), QString("region"));
    QCOMPARE(p->axisParam(0)->currentText(), QString("q22"));
    QCOMPARE(p->axisEdit(0)->text(), QString("log:1:20:8"));
    QCOMPARE(p->metricBox()->currentText(), QString("abs_ye_mm"));
    p->presetBox()->setCurrentText("Robustness");
    QCOMPARE(p->designBox()->currentText(), QString("compare"));
  }

  void badRangeSaysWhichAxis() {
    gui::MainWindow w;
    StudyPanel* p = w.studyDock()->panel();
    setAxes(p, "region", "q22", "log:0:5:4", "alpha", "1:4:4");
    QVERIFY(!w.studyDock()->runStudy());
    QVERIFY2(p->statusLabel()->text().contains("x axis") &&
                 p->statusLabel()->text().contains("a log range needs LO > 0"),
             qPrintable(p->statusLabel()->text()));
    QVERIFY(!w.studyDock()->session()->running());
    setAxes(p, "region", "q22", "1,2", "q22", "3,4");
    QVERIFY(!w.studyDock()->runStudy());
    QVERIFY(p->statusLabel()->text().contains("both axes sweep q22"));
  }

  // The map fills in as cells finish, the (17) boundary lies over it, hovering reads a cell,
  // clicking it runs its settings in the main window, and the exports write what is shown.
  void studyFillsInLiveAndACellRunsInTheWindow() {
    gui::MainWindow w;
    w.resize(1400, 900);
    w.show();
    StudyDock* d = w.studyDock();
    d->show();
    d->raise();
    StudyPanel* p = d->panel();
    setAxes(p, "region", "q22", "0.5,2,8", "alpha", "2,4,8");
    p->metricBox()->setCurrentText("abs_ye_mm");
    QSignalSpy frames(d->session(), &gui::StudySession::frame);
    QSignalSpy done(d, &StudyDock::studyFinished);
    QVERIFY(d->runStudy());
    QVERIFY(!p->runButton()->isEnabled());
    QVERIFY(p->cancelButton()->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 120000);
    QVERIFY(frames.count() >= 1);
    widgets::StudyMap* m = p->map();
    QCOMPARE(doneCells(m), 9);
    QVERIFY2(p->statusLabel()->text().contains("9 cells finished"), qPrintable(p->statusLabel()->text()));
    // (17a) holds for q22 = 0.5 at alpha = 2 and 4 and fails elsewhere: a boundary is drawn.
    QVERIFY(!m->boundaryCurves().empty());
    QVERIFY(std::isfinite(m->valueOf(4)));

    // Hover: the readout names the cell.
    m->replot();
    QTest::mouseMove(m, cellCentre(m, 1, 2));
    QTRY_VERIFY(p->hoverLabel()->text().contains("q22 = 2, alpha = 8"));
    QVERIFY(p->hoverLabel()->text().contains("|e|"));

    // Click: the main window takes the cell's settings and runs them.
    QSignalSpy runDone(w.session(), &gui::RunSession::finished);
    QTest::mouseClick(m, Qt::LeftButton, {}, cellCentre(m, 1, 2));
    QCOMPARE(w.currentScenario().weights.q22, 2.0);
    QCOMPARE(w.currentScenario().gains.alpha, 8.0);
    QCOMPARE(w.controllerPanel()->designChoice(), widgets::DesignChoice::Region);
    QVERIFY(w.session()->active() || runDone.count() == 1);

    QTemporaryDir dir;
    for (const QString kind : {"png", "pdf"}) {
      const QString path = dir.filePath("map." + kind);
      d->exportMap(path, kind);
      QVERIFY(QFile(path).size() > 1000);
    }
    QImage img(dir.filePath("map.png"));
    QCOMPARE(img.size(), QSize(900, 700));
    d->exportCsv(dir.filePath("study.csv"));
    QFile csv(dir.filePath("study.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(csv.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 1 + 9);
    QVERIFY(lines[0].startsWith("q22,alpha,design,"));
    QTRY_VERIFY_WITH_TIMEOUT(runDone.count() == 1, 120000);
  }

  void cancelKeepsFinishedCells() {
    gui::MainWindow w;
    // Ipopt's cells take long enough to cancel in their middle (the structured solver's may
    // all finish before the click).
    auto* nlp = w.findChild<QComboBox*>("solver");
    nlp->setCurrentIndex(nlp->findData(QStringLiteral("ipopt")));
    StudyDock* d = w.studyDock();
    StudyPanel* p = d->panel();
    setAxes(p, "equality", "N", "20:40:21", "", "");
    QSignalSpy frames(d->session(), &gui::StudySession::frame);
    QSignalSpy done(d, &StudyDock::studyFinished);
    QVERIFY(d->runStudy());
    QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 1, 120000);
    p->cancelButton()->click();
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 120000);
    const int kept = doneCells(p->map());
    QVERIFY(kept >= 1 && kept < 21);
    QVERIFY2(p->statusLabel()->text().contains(QString("Cancelled: %1 of 21").arg(kept)),
             qPrintable(p->statusLabel()->text()));
    QVERIFY(p->runButton()->isEnabled());
  }
};

WMR_GUI_TEST_MAIN(TestGuiStudy)
#include "test_gui_study.moc"
