// What a user expects of a desktop app's files and helpers: opening a saved run
// with its metadata (scrubbing included) and overlaying a second one, recent files, the
// window title with its unsaved-changes mark, shortcuts, undo and redo of setting edits,
// the built-in help at the focused panel's section, and the window icon.
#include <QAction>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QTextBlock>
#include <QUndoStack>
#include <QtTest>

#include "app/gui/help_browser.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/recent_files.hpp"
#include "app/gui/run_loader.hpp"
#include "app/gui/scrubber.hpp"
#include "app/gui/settings_undo.hpp"
#include "core/experiment/csv_log.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/scenario/limits.hpp"
#include "core/settings/scenario_document.hpp"
#include "core/settings/scenario_io.hpp"
#include "core/scenario/scenario_label.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/editors/number_field.hpp"
#include "widgets/editors/simulator_panel.hpp"
#include "widgets/map/map_view.hpp"
#include "widgets/metrics/metrics_table.hpp"
#include "widgets/model/step_cursor.hpp"
#include "widgets/plots/time_plot.hpp"
#include "widgets/plots/time_plots_panel.hpp"
#include "widgets/stability/conditions_table.hpp"
#include "widgets/stability/stability_panel.hpp"

#include "tests/gui_run_support.hpp"
#include "tests/gui_test_support.hpp"
#include "tests/scenario_documents.hpp"

using namespace wmr;
using wmr::test::finished;
using wmr::test::kFullSpeed;
using wmr::test::runToEnd;
using gui::RunSession;
using widgets::ConditionsTable;

namespace {


// A short compare run with a simulator effect on, exported as CSV: run-equality.csv and
// run-region.csv in `dir`.
QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QStringList exportedRun(gui::MainWindow& w, const QTemporaryDir& dir) {
  w.experimentPanel()->field("duration")->setValue(4.5);
  test::typeInto(w.experimentPanel()->field("duration"), "4.5");
  w.simulatorPanel()->setOptions([] {
    SimulatorOptions o;
    o.accelerationLimits = true;
    return o;
  }());
  runToEnd(w);
  return w.exportCsv(dir.filePath("run.csv"));
}

// A short run of the window's scenario with `design`, exported: the log's path.
QString shortRun(gui::MainWindow& w, widgets::DesignChoice design, const QString& path) {
  w.controllerPanel()->setDesignChoice(design);
  w.experimentPanel()->field("duration")->setValue(3);
  test::typeInto(w.experimentPanel()->field("duration"), "3");
  runToEnd(w);
  return w.exportCsv(path).front();
}

// A log of `rows` steps without metadata or plans, dt = 0.5 s: rows / 2 s long.
void writeLongLog(const QString& path, int rows) {
  std::vector<StepRecord> records(static_cast<std::size_t>(rows));
  for (int k = 0; k < rows; ++k) {
    StepRecord& r = records[std::size_t(k)];
    r.k = k;
    r.t = 0.5 * k;
    r.x = State(1e-4 * k, 2.0 - 1e-4 * k, 0.5);
    r.u = Control(0.25, -0.125);
    r.solve.iterations = 7;
    r.solve.solveMs = 1.5;
    r.solve.status = SolveStatus::Solved;  // a solved step has its cost and (18) flag
    r.solve.cost = 0.5;
    r.solve.terminalRegion = RegionMembership{};
    r.solve.predictedErrors.push_back(ErrorState::Zero());  // the terminal state x_eT
  }
  writeCsvLog(path.toStdString(), records);
}

QMenu* menuNamed(QMainWindow& w, const QString& title) {
  for (QAction* a : w.menuBar()->actions())
    if (a->menu() && a->text().remove('&') == title) return a->menu();
  return nullptr;
}

}  // namespace

class TestGuiFiles : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    test::isolateSettings();
    QSettings().clear();
  }

  void openRunShowsItAsARunThatJustEnded() {
    QTemporaryDir dir;
    std::vector<std::vector<StepRecord>> original;
    QStringList files;
    Scenario ran;
    {
      gui::MainWindow w;
      w.show();
      files = exportedRun(w, dir);
      QCOMPARE(files.size(), 2);
      for (int i = 0; i < 2; ++i) original.push_back(w.session()->records(i));
      ran = w.session()->scenario(0);
    }
    gui::MainWindow w;
    w.show();
    test::typeInto(w.controllerPanel()->field("q11"), "3");  // the panels change to the run's
    QCOMPARE(w.openRun(files), QString());
    QVERIFY(w.session()->state() == RunSession::State::Finished);
    QCOMPARE(w.session()->laneCount(), 2);
    QVERIFY(w.controllerPanel()->designChoice() == widgets::DesignChoice::Compare);
    QCOMPARE(w.controllerPanel()->field("q11")->value().value_or(0), ran.weights.q11);
    QCOMPARE(w.experimentPanel()->field("duration")->value().value_or(0), 4.5);
    QVERIFY(w.simulatorPanel()->options().accelerationLimits);
    for (int i = 0; i < 2; ++i) {
      const auto& rec = w.session()->records(i);
      QCOMPARE(rec.size(), original[std::size_t(i)].size());
      for (std::size_t k = 0; k < rec.size(); ++k) {
        QCOMPARE(rec[k].t, original[std::size_t(i)][k].t);
        QVERIFY(rec[k].x == original[std::size_t(i)][k].x);
        QVERIFY(rec[k].u == original[std::size_t(i)][k].u);
        QCOMPARE(rec[k].solve.cost, original[std::size_t(i)][k].solve.cost);
      }
      QVERIFY(w.session()->scenario(i).design == (i == 0 ? TerminalDesign::Equality : TerminalDesign::Region));
      QCOMPARE(w.mapView()->travelledPoints(i), int(rec.size()));
    }
    QCOMPARE(w.metricsTable()->columnCount(), 2);
    QVERIFY(w.windowTitle().startsWith("run-equality.csv, run-region.csv"));
    QVERIFY(!w.isWindowModified());
    // Scrubbing a loaded run: step k shows record k's plan.
    gui::Scrubber* s = w.scrubber();
    QVERIFY(s->enabled());
    s->slider()->setValue(6);
    const auto& plan = w.session()->records(1)[6].solve.predictedStates;
    QCOMPARE(w.mapView()->horizon(1).size(), qsizetype(plan.size()));
    QCOMPARE(w.mapView()->horizon(1).back().x(), plan.back()(0));
    QCOMPARE(*w.timePlots()->plots()[0]->stepLine(), w.session()->records(1)[6].t);
    // Exported again, the logs hold the same rows.
    const QStringList again = w.exportCsv(dir.filePath("again.csv"));
    for (int i = 0; i < 2; ++i) {
      const CsvLog a = readCsvLog(files[i].toStdString()), b = readCsvLog(again[i].toStdString());
      QCOMPARE(b.records.size(), a.records.size());
      std::ostringstream x, y;
      writeCsvLog(x, a.records);
      writeCsvLog(y, b.records);
      QVERIFY(x.str() == y.str());
      QCOMPARE(*b.metadata.find("scenario.json"), *a.metadata.find("scenario.json"));
      QCOMPARE(*b.metadata.find("simulator.acceleration_limits"), std::string("on"));
    }
    // Both files are recent now.
    QVERIFY(w.recentFiles()->paths().contains(QFileInfo(files[0]).absoluteFilePath()));
  }

  void malformedRunLosesNothing() {
    QTemporaryDir dir;
    gui::MainWindow w;
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Equality);
    w.show();
    w.experimentPanel()->field("duration")->setValue(3);
    test::typeInto(w.experimentPanel()->field("duration"), "3");
    runToEnd(w);
    const QString good = w.exportCsv(dir.filePath("good.csv")).front();
    const auto before = w.session()->records(0).size();
    const QString title = w.windowTitle();
    QFile in(good);
    QVERIFY(in.open(QIODevice::ReadOnly));
    QList<QByteArray> lines = in.readAll().split('\n');
    int header = 0;
    while (lines[header].startsWith('#')) ++header;
    lines[header + 3].replace(0, lines[header + 3].indexOf(','), "three");
    QFile bad(dir.filePath("bad.csv"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write(lines.join('\n'));
    bad.close();
    const QString e = w.openRun({bad.fileName()});
    QVERIFY2(e.contains("bad.csv") && e.contains(QString("line %1").arg(header + 4)) && e.contains("column t"),
             qPrintable(e));
    // The run on screen is untouched.
    QCOMPARE(w.session()->records(0).size(), before);
    QCOMPARE(w.windowTitle(), title);
    QVERIFY(w.session()->state() == RunSession::State::Finished);
    QVERIFY(!w.recentFiles()->paths().contains(QFileInfo(bad.fileName()).absoluteFilePath()));
    // Not a log at all, and a missing file.
    QVERIFY(!w.openRun({dir.filePath("none.csv")}).isEmpty());
    QFile text(dir.filePath("notes.csv"));
    QVERIFY(text.open(QIODevice::WriteOnly));
    text.write("name,score\nada,3\n");
    text.close();
    QVERIFY(w.openRun({text.fileName()}).contains("not a run log"));
    QCOMPARE(w.session()->records(0).size(), before);
  }

  // A goal dragged to (1, 1) and saved was still named forward-90 and described
  // as the paper's Table I, in the file, in the log and in the status bar after reopening.
  void customScenarioIsNamedByItsContent() {
    QTemporaryDir dir;
    const QString path = dir.filePath("moved.wmr.json");
    {
      gui::MainWindow w;
      w.show();
      QVERIFY(w.validationMessage().contains("Forward parking to (2 m, 2 m, 90 deg), paper Table I"));
      w.experimentPanel()->setGoal(Pose{1.0, 1.0, M_PI / 2});  // what a drag on the map does
      QCOMPARE(w.currentScenario().name, std::string("custom-forward-90"));
      QVERIFY(w.saveScenarioFile(path));
    }
    const ScenarioDocument saved = loadScenarioDocument(path.toStdString());
    QCOMPARE(saved.scenario.name, std::string("custom-forward-90"));
    QCOMPARE(saved.scenario.description,
             std::string("Custom parking to (1 m, 1 m, 90 deg), from forward-90 (changed: goal)"));
    gui::MainWindow w;
    w.show();
    QVERIFY(w.openScenarioFile(path));
    QVERIFY2(w.validationMessage().contains("Custom parking to (1 m, 1 m, 90 deg), from forward-90") &&
                 !w.validationMessage().contains("Table I"),
             qPrintable(w.validationMessage()));
    const QString log = shortRun(w, widgets::DesignChoice::Equality, dir.filePath("moved.csv"));
    const QString text = QString::fromUtf8(readAll(log));
    QVERIFY(text.contains("# scenario: custom-forward-90\n"));
    QVERIFY(text.contains("# description: Custom parking to (1 m, 1 m, 90 deg), from forward-90 (changed: goal)\n"));
    // A file edited by hand that still claims the name is named by what it holds.
    Scenario claims = saved.scenario;
    claims.name = "forward-90";
    claims.description = findScenario("forward-90")->description;
    saveScenarioFile(claims, dir.filePath("claims.json").toStdString());
    QVERIFY(w.openScenarioFile(dir.filePath("claims.json")));
    QCOMPARE(w.currentScenario().name, std::string("custom-forward-90"));
    QVERIFY2(!w.validationMessage().contains("Table I"), qPrintable(w.validationMessage()));
    // Dragged back, it is forward-90 again.
    w.experimentPanel()->setGoal(findScenario("forward-90")->reference.goal);
    QCOMPARE(w.currentScenario().name, std::string("forward-90"));
    QVERIFY(w.validationMessage().contains("paper Table I"));
  }

  // Two logs of different scenarios were opened as one compare run, silently.
  void compareOfDifferentScenariosIsRefused() {
    QTemporaryDir dir;
    gui::MainWindow w;
    w.show();
    const QString a = shortRun(w, widgets::DesignChoice::Equality, dir.filePath("a.csv"));
    w.experimentPanel()->setGoal(Pose{1.0, 1.0, M_PI / 2});
    const QString b = shortRun(w, widgets::DesignChoice::Region, dir.filePath("b.csv"));
    const auto before = w.session()->records(0).size();
    const QString title = w.windowTitle();
    const QString e = w.openRun({a, b});
    QVERIFY2(e.contains("different scenarios") && e.contains("goal") &&
                 e.contains("a.csv: forward-90 (equality)") && e.contains("b.csv: custom-forward-90 (region)") &&
                 e.contains("Overlay"),
             qPrintable(e));
    QCOMPARE(w.session()->records(0).size(), before);
    QCOMPARE(w.windowTitle(), title);
    // Overlaid instead, the other scenario is labelled with its name.
    QCOMPARE(w.openRun({a}), QString());
    QCOMPARE(w.overlayRun({b}), QString());
    QCOMPARE(w.session()->traces().traces.back().label, QString("b region (custom-forward-90)"));
    // Two designs of one scenario still open as a compare run.
    w.applyScenario(*findScenario("forward-90"));
    const QString c = shortRun(w, widgets::DesignChoice::Region, dir.filePath("c.csv"));
    QCOMPARE(w.openRun({a, c}), QString());
    QVERIFY(w.controllerPanel()->designChoice() == widgets::DesignChoice::Compare);
  }

  // A log cut off mid-row was refused whole ("line 97: 3 cells where ...").
  void truncatedLogOpensItsCompleteRows() {
    QTemporaryDir dir;
    gui::MainWindow w;
    w.show();
    const QString good = shortRun(w, widgets::DesignChoice::Equality, dir.filePath("good.csv"));
    const int rows = int(w.session()->records(0).size());
    QByteArray text = readAll(good);
    const int lines = int(text.count('\n'));
    text.chop(text.size() - text.lastIndexOf('\n', text.size() - 2) - 12);  // 11 bytes of the last row
    QFile cut(dir.filePath("cut.csv"));
    QVERIFY(cut.open(QIODevice::WriteOnly));
    cut.write(text);
    cut.close();
    QCOMPARE(w.openRun({cut.fileName()}), QString());
    QCOMPARE(int(w.session()->records(0).size()), rows - 1);
    QCOMPARE(w.mapView()->travelledPoints(0), rows - 1);
    const QString where = QString("line %1").arg(lines);
    QVERIFY2(w.statusBar()->currentMessage().contains("TRUNCATED") && w.statusBar()->currentMessage().contains(where),
             qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(w.experimentPanel()->fileMessage().contains(where));
    auto* box = w.findChild<QMessageBox*>("truncatedLogMessage");
    QVERIFY(box);
    QTRY_VERIFY(box->isVisible());
    QVERIFY2(box->text().contains("cut.csv") && box->text().contains(where) &&
                 box->text().contains(QString("%1 complete rows").arg(rows - 1)),
             qPrintable(box->text()));
    box->accept();
  }

  // A log of 10^6 rows froze the window for 12 s, then left the duration field
  // red and the previous scenario's path on the map.
  void largeLogOpensInTheBackground() {
    QTemporaryDir dir;
    const QString big = dir.filePath("big.csv");
    writeLongLog(big, 200000);
    QVERIFY(QFileInfo(big).size() > qint64(gui::MainWindow::kBackgroundBytes));
    gui::MainWindow w;
    w.show();
    const QString small = shortRun(w, widgets::DesignChoice::Equality, dir.filePath("small.csv"));
    QCOMPARE(w.openRun({small}), QString());
    const auto before = w.session()->records(0).size();
    const int path = w.mapView()->travelledPoints(0);
    const QString title = w.windowTitle();
    // Cancelled: the window as it was.
    QCOMPARE(w.openRun({big}), QString());
    auto* progress = w.findChild<QProgressDialog*>("runLoadProgress");
    QVERIFY(progress && progress->isVisible());
    QVERIFY(w.runLoader()->busy());
    auto* cancel = progress->findChild<QPushButton*>();
    QVERIFY(cancel && cancel->text().contains("Cancel"));
    cancel->click();
    QTRY_VERIFY(!w.runLoader()->busy());
    QTRY_VERIFY(!w.findChild<QProgressDialog*>("runLoadProgress"));
    QVERIFY2(w.statusBar()->currentMessage().contains("cancelled"), qPrintable(w.statusBar()->currentMessage()));
    QCOMPARE(w.session()->records(0).size(), before);
    QCOMPARE(w.mapView()->travelledPoints(0), path);
    QCOMPARE(w.windowTitle(), title);
    QCOMPARE(w.experimentPanel()->field("duration")->value().value_or(0), 3.0);
    QVERIFY(!w.recentFiles()->paths().contains(QFileInfo(big).absoluteFilePath()));
    // Read to the end: progress on the way, then the run, with fields that are valid.
    QSignalSpy ticks(w.runLoader(), &gui::RunLoader::progress);
    QCOMPARE(w.openRun({big}), QString());
    QTRY_VERIFY_WITH_TIMEOUT(w.session()->records(0).size() == 200000u, 120000);
    QVERIFY(!w.runLoader()->busy());
    QVERIFY(ticks.count() > 1);
    QCOMPARE(ticks.last().at(0).toInt(), 1000);
    QCOMPARE(w.mapView()->travelledPoints(0), 200000);
    QVERIFY(w.windowTitle().startsWith("big.csv"));
    // 100 000 s of log, longer than a run can be set to: Duration holds the longest.
    widgets::NumberField* duration = w.experimentPanel()->field("duration");
    QVERIFY2(duration->valid(), qPrintable(duration->error()));
    QCOMPARE(duration->value().value_or(0), limits::kDuration.hi);
    QVERIFY2(w.experimentPanel()->fileMessage().contains("100000 s"), qPrintable(w.experimentPanel()->fileMessage()));
    QVERIFY2(w.runAction()->isEnabled(), qPrintable(w.validationMessage()));
    QCOMPARE(w.session()->scenario(0).duration, 100000.0);
  }

  void overlayIsDrawnBesideTheRun() {
    QTemporaryDir dir;
    gui::MainWindow w;
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Region);
    w.show();
    w.experimentPanel()->field("duration")->setValue(3);
    test::typeInto(w.experimentPanel()->field("duration"), "3");
    runToEnd(w);
    const QString saved = w.exportCsv(dir.filePath("saved.csv")).front();
    test::typeInto(w.controllerPanel()->field("q11"), "4");
    w.resetRun();
    runToEnd(w);
    QCOMPARE(w.overlayRun({saved}), QString());
    const auto& traces = w.session()->traces().traces;
    QCOMPARE(int(traces.size()), 2);
    QVERIFY(!traces[0].overlay && traces[1].overlay);
    // The run on screen has another q11: the overlay names its scenario.
    QCOMPARE(traces[1].label, QString("saved region (forward-90)"));
    QVERIFY(traces[1].color != traces[0].color);
    QCOMPARE(w.mapView()->travelledPoints(1), traces[1].size());
    // In the map's legend, and in the plots' key.
    bool inLegend = false;
    for (int i = 0; i < w.mapView()->legend->itemCount(); ++i)
      if (auto* item = qobject_cast<QCPPlottableLegendItem*>(w.mapView()->legend->item(i)))
        inLegend = inLegend || item->plottable()->name() == "saved region (forward-90)";
    QVERIFY(inLegend);
    QCOMPARE(w.timePlots()->seriesPoints(0, 2), traces[1].size());
    // It stays over the next run, and scrubbing moves it too.
    w.resetRun();
    QCOMPARE(int(w.session()->traces().traces.size()), 2);
    runToEnd(w);
    QCOMPARE(w.mapView()->travelledPoints(1), traces[1].size());
    w.scrubber()->cursor()->seek(4);
    QCOMPARE(w.mapView()->horizon(1).front().x(), w.session()->traces().traces[1].planX[4].front());
    // Table I of both, side by side.
    QCOMPARE(w.metricsTable()->columnCount(), 2);
    QVERIFY(w.metricsTable()->horizontalHeaderItem(1)->text().startsWith("saved region"));
    w.clearOverlays();
    QCOMPARE(w.metricsTable()->columnCount(), 1);
    QCOMPARE(int(w.session()->traces().traces.size()), 1);
  }

  // Every file the app saves opens again unchanged: each case of the generated files
  // (the catalogue with its solver and simulator settings at the ends of their ranges, and
  // values whose milliseconds or digits would not survive a careless field) goes into the
  // window by Open, out by Save, and the saved file holds what was opened; opened and saved
  // once more, the text is the same to the byte.
  void everyFileTheAppSavesOpensUnchanged() {
    QTemporaryDir dir;
    auto cases = wmr::testing::documentCases();
    ScenarioDocument odd{*findScenario("eight"), SolverSettings{}, SimulatorOptions{}};
    odd.solver->timeLimit = 0.123;
    odd.solver->tolerance = 1.5e-7;
    odd.simulator->noisePosition = 0.1 + 0.2;
    odd.simulator->maxAngularAcceleration = 100 * M_PI / 180;
    odd.scenario.gains.beta = 2.2598997359646504;
    cases.push_back({"odd digits", odd});
    gui::MainWindow w;
    w.show();
    const QString in = dir.filePath("in.wmr.json"), out = dir.filePath("out.wmr.json"),
                  again = dir.filePath("again.wmr.json");
    for (const auto& c : cases) {
      ScenarioDocument d = c.document;
      // A file without the sections opens into the settings the window has, and saves them.
      if (!d.solver) d.solver = w.currentSolverOptions();
      if (!d.simulator) d.simulator = w.currentScenarioDocument().simulator;
      // Saved under the name its content calls for ("odd digits" is a custom eight).
      d.scenario = labelledByContent(d.scenario);
      saveScenarioDocument(c.document, in.toStdString());
      QVERIFY2(w.openScenarioFile(in), c.label.c_str());
      QVERIFY2(w.saveScenarioFile(out), c.label.c_str());
      const std::string saved = scenarioDocumentToJson(loadScenarioDocument(out.toStdString()));
      QVERIFY2(saved == scenarioDocumentToJson(d), qPrintable(QString::fromStdString(c.label + "\n" + saved)));
      QVERIFY2(w.openScenarioFile(out), c.label.c_str());
      QVERIFY2(w.saveScenarioFile(again), c.label.c_str());
      QCOMPARE(readAll(again), readAll(out));
    }
  }

  void recentFilesTitleAndModifiedMark() {
    QTemporaryDir dir;
    const QString path = dir.filePath("mine.json");
    Scenario s = *findScenario("circle");
    s.name = "mine";
    saveScenarioFile(s, path.toStdString());
    {
      gui::MainWindow w;
      w.show();
      QVERIFY(w.windowTitle().startsWith("forward-90"));
      QVERIFY(!w.isWindowModified());
      QVERIFY(w.openScenarioFile(path));
      QVERIFY2(w.windowTitle().startsWith("mine.json[*]"), qPrintable(w.windowTitle()));
      QVERIFY(!w.isWindowModified());
      test::typeInto(w.controllerPanel()->field("q33"), "0.3");
      QVERIFY(w.isWindowModified());
      QVERIFY(w.saveScenarioFile(dir.filePath("mine2.json")));
      QVERIFY(!w.isWindowModified());
      QVERIFY(w.windowTitle().startsWith("mine2.json"));
      QCOMPARE(w.recentFiles()->paths(), QStringList({dir.filePath("mine2.json"), path}));
    }
    // Kept across sessions, newest first, in File > Open recent.
    gui::MainWindow w;
    w.show();
    QMenu* file = menuNamed(w, "File");
    QVERIFY(file);
    QMenu* recent = w.recentFiles()->menu();
    QVERIFY(file->actions().contains(recent->menuAction()));
    QList<QAction*> entries;
    for (QAction* a : recent->actions())
      if (a->data().isValid()) entries << a;
    QCOMPARE(entries.size(), 2);
    QVERIFY(entries[0]->text().contains("mine2.json"));
    QVERIFY(entries[1]->text().contains("mine.json"));
    entries[1]->trigger();
    QVERIFY(w.currentScenario().reference.kind == ReferenceKind::Circle);
    QVERIFY(w.windowTitle().startsWith("mine.json"));
    QCOMPARE(w.recentFiles()->paths().first(), path);  // moved to the top
    // At most kMax, and Clear empties the list.
    for (int i = 0; i < 12; ++i) w.recentFiles()->add(dir.filePath(QString("f%1.json").arg(i)));
    QCOMPARE(w.recentFiles()->paths().size(), gui::RecentFiles::kMax);
    w.recentFiles()->clear();
    QVERIFY(w.recentFiles()->paths().isEmpty());
  }

  void shortcuts() {
    gui::MainWindow w;
    QCOMPARE(w.resetAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_R));
    QCOMPARE(w.exportCsvAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_E));
    QCOMPARE(w.exportPlotsAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
    QCOMPARE(w.undoAction()->shortcut(), QKeySequence(QKeySequence::Undo));
    QVERIFY(w.redoAction()->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)));
    // Ctrl+R resets a finished run.
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::Equality);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.experimentPanel()->field("duration")->setValue(1.5);
    test::typeInto(w.experimentPanel()->field("duration"), "1.5");
    runToEnd(w);
    w.mapView()->setFocus();
    QTest::keyClick(w.mapView(), Qt::Key_R, Qt::ControlModifier);
    QVERIFY(w.session()->state() == RunSession::State::Idle);
    QCOMPARE(w.session()->traces().traces[0].size(), 0);
  }

  void undoRedoOfAWeightEdit() {
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* q22 = w.controllerPanel()->field("q22");
    const ConditionsTable* t = w.stabilityPanel()->conditions();
    const QString before = q22->text();
    const QString passed = t->text(ConditionsTable::k17a, ConditionsTable::kStatus);
    QVERIFY(!w.undoAction()->isEnabled());
    test::typeInto(q22, "-1");  // three keystrokes, one edit
    QCOMPARE(t->text(ConditionsTable::k17a, ConditionsTable::kStatus), QString("invalid input"));
    QVERIFY(!w.runAction()->isEnabled());
    QCOMPARE(w.settingsUndo()->stack()->count(), 1);
    QVERIFY(w.isWindowModified());
    // Ctrl+Z with the focus still in the field: the window's undo, not the field's.
    QTest::keyClick(q22, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(q22->text(), before);
    QVERIFY(q22->valid());
    QCOMPARE(t->text(ConditionsTable::k17a, ConditionsTable::kStatus), passed);
    QVERIFY(w.runAction()->isEnabled());
    QVERIFY(!w.isWindowModified());
    QTest::keyClick(q22, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(q22->text(), QString("-1"));
    QCOMPARE(t->text(ConditionsTable::k17a, ConditionsTable::kStatus), QString("invalid input"));
    QVERIFY(!w.runAction()->isEnabled());
    // Two fields, two edits; a preset is one more, undone at once.
    test::typeInto(q22, "1");
    test::typeInto(w.controllerPanel()->field("alpha"), "5");
    const int edits = w.settingsUndo()->stack()->count();
    w.applyScenario(*findScenario("circle"));
    QCOMPARE(w.settingsUndo()->stack()->count(), edits + 1);
    QVERIFY(w.currentScenario().reference.kind == ReferenceKind::Circle);
    w.undoAction()->trigger();
    QVERIFY(w.currentScenario().reference.kind == ReferenceKind::Parking);
    QCOMPARE(w.controllerPanel()->field("alpha")->text(), QString("5"));
    w.undoAction()->trigger();
    QCOMPARE(w.controllerPanel()->field("alpha")->text(), QString("4"));
    QVERIFY(w.undoAction()->text().contains("alpha") || w.redoAction()->text().contains("alpha"));
    // In the Edit menu.
    QMenu* edit = menuNamed(w, "Edit");
    QVERIFY(edit && edit->actions().contains(w.undoAction()) && edit->actions().contains(w.redoAction()));
  }

  void helpOpensAtTheFocusedPanelsSection() {
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* q11 = w.controllerPanel()->field("q11");
    q11->setFocus();
    QTest::keyClick(q11, Qt::Key_F1);
    gui::HelpBrowser* h = w.helpBrowser();
    QVERIFY(h && h->isVisible());
    QCOMPARE(h->section(), QString("Controller panel"));
    QCOMPARE(h->browser()->textCursor().block().text(), QString("Controller panel"));
    QVERIFY(h->browser()->verticalScrollBar()->value() > 0);
    const int controllerAt = h->browser()->verticalScrollBar()->value();
    w.activateWindow();
    w.mapView()->setFocus();
    QTest::keyClick(w.mapView(), Qt::Key_F1);
    QCOMPARE(h->section(), QString("Map"));
    QVERIFY(h->browser()->verticalScrollBar()->value() > controllerAt);
    // Every panel's section exists in the guide.
    const QStringList headings = h->headings();
    for (const char* dock : {"dock-experiment", "dock-controller", "dock-simulator", "dock-stability",
                             "dock-plots", "dock-metrics", "mapView", "toolbar-scrub", "toolbar-run"}) {
      QWidget* target = w.findChild<QWidget*>(dock);
      QVERIFY2(target, dock);
      const QString section = gui::helpSectionFor(target);
      QVERIFY2(headings.contains(section), qPrintable(section));
    }
  }

  // The guide is compiled in with every screenshot it shows, and renders them.
  void guideAndScreenshotsAreResources() {
    QFile guide(":/docs/user-guide.md");
    QVERIFY(guide.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(guide.readAll());
    QFile source(QStringLiteral(WMR_SOURCE_DIR_FOR_TESTS "/docs/user-guide.md"));
    QVERIFY(source.open(QIODevice::ReadOnly));
    QCOMPARE(text, QString::fromUtf8(source.readAll()));
    const QRegularExpression image(R"(!\[[^\]]*\]\(([^)]+)\))");
    int images = 0;
    gui::HelpBrowser h;
    for (auto m = image.globalMatch(text); m.hasNext();) {
      const QString path = m.next().captured(1);
      QVERIFY2(QFile::exists(":/docs/" + path), qPrintable(path + " is not in resources/wmr-nmpc.qrc"));
      const QVariant img = h.browser()->document()->resource(QTextDocument::ImageResource, QUrl(path));
      QVERIFY2(img.isValid(), qPrintable(path));
      ++images;
    }
    QVERIFY(images >= 8);
  }

  void windowIcon() {
    gui::MainWindow w;
    QVERIFY(!w.windowIcon().isNull());
    const QImage expected(":/icons/wmr-nmpc.png");
    QVERIFY(!expected.isNull());
    QCOMPARE(w.windowIcon().pixmap(expected.size()).toImage().convertToFormat(QImage::Format_ARGB32_Premultiplied),
             expected.convertToFormat(QImage::Format_ARGB32_Premultiplied));
  }
};

WMR_GUI_TEST_MAIN(TestGuiFiles)
#include "test_gui_files.moc"
