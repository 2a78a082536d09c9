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
#include "core/scenario/catalogue.hpp"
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

// The colour a cell is painted in, as drawn: the most frequent colour of a 5 x 5 sample of
// its inner half (labels and dashes over the map take a few of the samples at most).
QRgb cellColour(widgets::StudyMap* m, const QImage& img, int column, int row) {
  QMap<QRgb, int> count;
  const double dx = std::abs(m->xAxis->coordToPixel(1) - m->xAxis->coordToPixel(0));
  const double dy = m->config().axes.size() > 1 ? std::abs(m->yAxis->coordToPixel(1) - m->yAxis->coordToPixel(0)) : dx;
  const QPoint c = cellCentre(m, column, row);
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j) ++count[img.pixel(c.x() + int(i * dx / 10), c.y() + int(j * dy / 10))];
  QRgb best = 0;
  for (auto it = count.cbegin(); it != count.cend(); ++it)
    if (it.value() > count.value(best)) best = it.key();
  return best;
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
    // The move is repeated until it lands: on a loaded machine a queued replot can lay the
    // map out anew between the computed position and the event.
    m->replot();
    QTRY_VERIFY((QTest::mouseMove(m, cellCentre(m, 1, 2)), p->hoverLabel()->text().contains("q22 = 2, alpha = 8")));
    QVERIFY(p->hoverLabel()->text().contains("|e|"));

    // Click: the main window takes the cell's settings and runs them.
    QSignalSpy runDone(w.session(), &gui::RunSession::finished);
    QTest::mouseClick(m, Qt::LeftButton, {}, cellCentre(m, 1, 2));
    QCOMPARE(w.currentScenario().weights.q22, 2.0);
    QCOMPARE(w.currentScenario().gains.alpha, 8.0);
    QCOMPARE(w.controllerPanel()->designChoice(), widgets::DesignChoice::Region);
    QVERIFY2(!m->earlier(), "a cell of the study is the same study");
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

  // Before any study the map names no scenario and no design: nothing ran.
  void placeholderNamesNoDesign() {
    gui::MainWindow w;
    const QString title = w.studyDock()->panel()->map()->titleText();
    QVERIFY2(title.startsWith("No study yet"), qPrintable(title));
    QVERIFY2(!title.contains("design") && !title.contains("forward-90"), qPrintable(title));
  }

  // An equality study parks every cell to within rounding of the goal: the map is one colour
  // and its caption says that y_e is constant within the solver's tolerance.
  void constantMapIsOneColourAndSaysSo() {
    gui::MainWindow w;
    w.resize(1400, 900);
    w.show();
    StudyDock* d = w.studyDock();
    d->show();
    d->raise();
    StudyPanel* p = d->panel();
    setAxes(p, "equality", "q22", "log:0.5:20:3", "alpha", "1:30:3");
    p->metricBox()->setCurrentText("ye_mm");
    QSignalSpy done(d, &StudyDock::studyFinished);
    QVERIFY(d->runStudy());
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 120000);
    widgets::StudyMap* m = p->map();
    QCOMPARE(doneCells(m), 9);
    QVERIFY(m->spread().constant());
    QVERIFY(m->spread().hi > m->spread().lo);  // they differ, by rounding
    QVERIFY2(m->titleText().contains("ye_mm: constant within 0.001 mm, the solver's tolerance\n(all 9 cells "),
             qPrintable(m->titleText()));
    QCOMPARE(m->constantText(), QString::fromStdString(study::constantText(
                                    m->spread(), *study::findMetric("ye_mm"))));
    QVERIFY(m->titleText().endsWith(m->constantText().replace(" (all", "\n(all")));
    m->replot();
    const QImage img = m->toPixmap(m->width(), m->height()).toImage();
    const QRgb first = cellColour(m, img, 0, 0);
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) QCOMPARE(cellColour(m, img, col, row), first);
    // The hovered values are still the cells' own, not the one colour's.
    QCOMPARE(m->valueOf(0), study::findMetric("ye_mm")->value(m->cells()[0].lanes[0]));
    // gamma changes with the weights and gains: bands, and no such caption.
    p->metricBox()->setCurrentText("gamma");
    QVERIFY2(!m->spread().constant(), qPrintable(m->titleText()));
    QVERIFY(!m->titleText().contains("constant"));
  }

  // A map stays the study it ran: when the main window's settings or the dock's fields change
  // afterwards, it says that it is the earlier study's, and stops saying so when they are back.
  void staleMapIsMarkedAsTheEarlierStudy() {
    gui::MainWindow w;
    StudyDock* d = w.studyDock();
    StudyPanel* p = d->panel();
    setAxes(p, "region", "q22", "0.5,2", "", "");
    QSignalSpy done(d, &StudyDock::studyFinished);
    QVERIFY(d->runStudy());
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 120000);
    widgets::StudyMap* m = p->map();
    QVERIFY(!m->earlier());
    QVERIFY2(m->titleText().startsWith("forward-90, design region"), qPrintable(m->titleText()));
    // The metric shown is a view of the same study, not another study.
    p->metricBox()->setCurrentText("gamma");
    QVERIFY(!m->earlier());
    const double alpha = w.currentScenario().gains.alpha;
    w.controllerPanel()->setAlpha(alpha + 1.0);
    QVERIFY(m->earlier());
    QVERIFY2(m->titleText().startsWith("Earlier study: forward-90, design region\n"
                                       "(the main window's settings changed since)"),
             qPrintable(m->titleText()));
    w.controllerPanel()->setAlpha(alpha);
    QVERIFY(!m->earlier());
    // The dock's own fields: the design, then a preset (which loads a scenario too).
    p->designBox()->setCurrentText("equality");
    QVERIFY2(m->titleText().contains("the study's fields changed since"), qPrintable(m->titleText()));
    p->designBox()->setCurrentText("region");
    QVERIFY(!m->earlier());
    p->presetBox()->setCurrentText("Remove the stall");  // parallel-0
    QVERIFY(m->earlier());
    QVERIFY2(m->titleText().contains("main window's settings and study's fields changed since"),
             qPrintable(m->titleText()));
    setAxes(p, "region", "q22", "0.5,2", "", "");
    // A new study clears the mark.
    QVERIFY(m->earlier());
    QVERIFY(d->runStudy());
    QVERIFY(!m->earlier());
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 2, 120000);
  }

  // The elapsed time ticks from the start, and the estimate waits for a basis: no
  // "about 0.0 s left" while the first cell runs.
  void progressTicksBeforeTheFirstCell() {
    gui::MainWindow w;
    Scenario s = *findScenario("forward-90");
    s.duration = 3600.0;  // a first cell far longer than the test looks
    w.applyScenario(s);
    StudyDock* d = w.studyDock();
    StudyPanel* p = d->panel();
    setAxes(p, "region", "q22", "0.5,1", "", "");
    QSignalSpy done(d, &StudyDock::studyFinished);
    QVERIFY(d->runStudy());
    const QString first = p->statusLabel()->text();
    QVERIFY2(first.startsWith("0 of 2 cells, 0.0 s elapsed, estimating"), qPrintable(first));
    QTRY_VERIFY_WITH_TIMEOUT(p->statusLabel()->text() != first, 30000);
    const QString later = p->statusLabel()->text();
    QCOMPARE(doneCells(p->map()), 0);
    QVERIFY2(later.startsWith("0 of 2 cells, ") && later.endsWith("elapsed, estimating\u2026"), qPrintable(later));
    QVERIFY(!later.contains("left"));
    p->cancelButton()->click();
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 120000);
  }

  // Once a cell of this run has finished, the status gives the rate and the failures so far,
  // as the CLI's progress line does; cells read back from a journal count in neither.
  void progressSaysTheRateAndTheFailures() {
    StudyPanel p;
    study::StudyProgress pr;
    pr.total = 10;
    pr.done = 3;
    pr.resumed = 1;
    pr.elapsedS = 1.0;
    pr.etaS = 4.0;
    pr.failures = 1;
    p.setProgress(pr);
    const QString text = p.statusLabel()->text();
    QVERIFY2(text.startsWith("3 of 10 cells, 1.0 s elapsed, about "), qPrintable(text));
    QVERIFY2(text.endsWith(" left\n2 cells/s, 1 failed"), qPrintable(text));
    pr.done = pr.resumed;  // none of this run yet: no basis for a rate
    p.setProgress(pr);
    QVERIFY2(!p.statusLabel()->text().contains("cells/s"), qPrintable(p.statusLabel()->text()));
  }

  // The map's ticks sit at round values, and a heading's at fractions of pi.
  void mapTicksAreRoundAndHeadingsInPi() {
    gui::MainWindow w;
    w.resize(1400, 900);
    w.show();
    StudyDock* d = w.studyDock();
    d->show();
    d->raise();
    widgets::StudyMap* m = d->panel()->map();
    study::StudyConfig c = study::presets()[1].config;  // feasible horizon: N x theta_r
    QCOMPARE(study::info(c.axes[1].param).name, std::string_view("theta_r"));
    c.axes[0] = study::parseAxis("q22=log:0.5:20:8");
    m->resize(900, 700);
    m->setStudy(c);
    m->replot();
    m->refresh();
    QStringList x, y;
    for (const study::AxisTick& t : m->ticks(Qt::Horizontal)) x << QString::fromStdString(t.label);
    for (const study::AxisTick& t : m->ticks(Qt::Vertical)) y << QString::fromStdString(t.label);
    QCOMPARE(x, (QStringList{"0.5", "1", "2", "5", "10", "20"}));
    const QString pi = QString::fromUtf8("\u03c0");
    QCOMPARE(y, (QStringList{"0", pi + "/4", pi + "/2", "3" + pi + "/4", pi, "5" + pi + "/4", "3" + pi + "/2"}));
    // The hover names a heading in pi too.
    QVERIFY2(m->describeCell(2 * 8).contains("theta_r = 1.571 rad (" + pi + "/2)"), qPrintable(m->describeCell(16)));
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
