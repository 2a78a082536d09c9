// Saved runs into the window: File > Open run and Overlay run. Small logs are read at once;
// large ones on a worker thread (RunLoader) behind a progress dialog with Cancel, the window
// untouched until the whole run has been read. Logs of different scenarios are not one
// compare run, and a log cut off mid-row opens with its complete rows and says so.
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <algorithm>

#include "app/gui/main_window.hpp"
#include "app/gui/recent_files.hpp"
#include "app/gui/run_files.hpp"
#include "app/gui/run_loader.hpp"
#include "app/gui/scrubber.hpp"
#include "app/gui/settings_undo.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/run_verdict.hpp"
#include "core/scenario/scenario_label.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/editors/simulator_panel.hpp"
#include "widgets/metrics/metrics_table.hpp"

namespace wmr::gui {

using namespace wmr::widgets;

namespace {

// A message that does not stop the event loop (a test, a worker's result): shown, not waited for.
void warnLater(QWidget* parent, const QString& title, const QString& text, const char* objectName) {
  auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, parent);
  box->setObjectName(objectName);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

QStringList truncations(const std::vector<OpenedRun>& runs) {
  QStringList out;
  for (const OpenedRun& r : runs)
    if (!r.truncation.isEmpty()) out << r.truncation;
  return out;
}

}  // namespace

void MainWindow::openRunDialog(bool overlay) {
  QSettings settings;
  const QStringList paths = QFileDialog::getOpenFileNames(
      this, overlay ? tr("Overlay run") : tr("Open run"),
      settings.value("files/dir", QDir::homePath()).toString(),
      tr("Run logs (*.csv);;All files (*)"));
  if (paths.isEmpty()) return;
  settings.setValue("files/dir", QFileInfo(paths.first()).absolutePath());
  const QString e = overlay ? overlayRun(paths) : openRun(paths);
  if (!e.isEmpty()) QMessageBox::warning(this, overlay ? tr("Cannot overlay run") : tr("Cannot open run"), e);
}

void MainWindow::readRunsInBackground(const QStringList& paths, bool overlay) {
  if (loadDialog_) loadDialog_->deleteLater();
  QStringList names;
  for (const QString& p : paths) names << QFileInfo(p).fileName();
  auto* dialog = new QProgressDialog(
      tr("Reading %1 (%2 MB)…").arg(names.join(", ")).arg(double(runFilesSize(paths)) / 1e6, 0, 'f', 0),
      tr("Cancel"), 0, 1000, this);
  dialog->setObjectName("runLoadProgress");
  dialog->setWindowTitle(overlay ? tr("Overlay run") : tr("Open run"));
  dialog->setWindowModality(Qt::WindowModal);
  dialog->setAutoClose(false);
  dialog->setAutoReset(false);
  dialog->setMinimumDuration(0);
  dialog->setValue(0);
  dialog->show();
  loadDialog_ = dialog;
  connect(loader_, &RunLoader::progress, dialog, &QProgressDialog::setValue);
  // Cancel, Esc and the close button all end the reading.
  const auto cancelled = [this, dialog, names] {
    dialog->disconnect(this);
    loader_->cancel();
    dialog->deleteLater();
    statusBar()->showMessage(tr("Opening %1 cancelled: the run on screen is as it was").arg(names.join(", ")), 10000);
  };
  connect(dialog, &QProgressDialog::canceled, this, cancelled);
  connect(dialog, &QDialog::rejected, this, cancelled);
  statusBar()->showMessage(tr("Reading %1…").arg(names.join(", ")));
  loader_->start(paths, [this, dialog, paths, overlay](RunLoader::Result r) {
    dialog->disconnect(this);
    dialog->hide();
    dialog->deleteLater();
    QString e = r.error;
    if (e.isEmpty()) e = overlay ? showOverlaidRun(paths, std::move(r.runs)) : showOpenedRun(paths, std::move(r.runs));
    if (e.isEmpty()) return;
    statusBar()->showMessage((overlay ? tr("Cannot overlay run: %1") : tr("Cannot open run: %1")).arg(e), 10000);
    warnLater(this, overlay ? tr("Cannot overlay run") : tr("Cannot open run"), e, "runLoadError");
  });
}

QString MainWindow::openRun(const QStringList& paths) {
  if (paths.isEmpty()) return tr("no file given");
  if (runFilesSize(paths) > kBackgroundBytes) {
    readRunsInBackground(paths, false);
    return {};
  }
  std::vector<OpenedRun> runs;
  try {
    runs = readRunFiles(paths);
  } catch (const std::exception& e) {
    statusBar()->showMessage(tr("Cannot open run: %1").arg(QString::fromUtf8(e.what())), 10000);
    return QString::fromUtf8(e.what());
  }
  return showOpenedRun(paths, std::move(runs));
}

QString MainWindow::showOpenedRun(const QStringList& paths, std::vector<OpenedRun> runs) {
  if (runs.empty()) return tr("no file given");
  // Compare mode is the designs on one scenario: a pair of other scenarios would be read as
  // that, with the first one's settings on the panels.
  if (const QString differ = differentScenarios(runs); !differ.isEmpty()) {
    statusBar()->showMessage(tr("Cannot open run: the logs are of different scenarios"), 10000);
    return differ;
  }
  // Equality before region, as compare mode runs them.
  std::stable_sort(runs.begin(), runs.end(), [](const OpenedRun& a, const OpenedRun& b) {
    return a.lane.description.settings.scenario.design < b.lane.description.settings.scenario.design;
  });
  const OpenedRun& first = runs.front();
  QString longer;
  {
    SettingsUndo::Batch batch(undo_, tr("Open run %1").arg(QFileInfo(first.path).fileName()));
    // A log is a recording: one longer than a run can be set to is shown whole, and the
    // panels hold the longest run they can (the field is not left red).
    applyScenario(settableScenario(first.lane.description.settings.scenario, &longer));
    const bool compare = runs.size() == 2 && runs[0].lane.description.settings.scenario.design == TerminalDesign::Equality &&
                         runs[1].lane.description.settings.scenario.design == TerminalDesign::Region;
    const TerminalDesign d = first.lane.description.settings.scenario.design;
    controller_->setDesignChoice(compare ? DesignChoice::Compare : DesignChoice::of(d));
    controller_->setSolverOptions(first.lane.description.settings.solver);
    if (first.lane.description.simulated) simulator_->setOptions(first.lane.description.settings.simulator);
  }
  undo_->markClean();
  const QStringList cut = truncations(runs);
  std::vector<RunSession::RecordedLane> lanes;
  for (OpenedRun& r : runs) lanes.push_back(std::move(r.lane));
  session_->load(std::move(lanes));
  prepareViews({});
  onFinished();
  scrub_->sync();
  QStringList names;
  for (const QString& p : paths) {
    names << QFileInfo(p).fileName();
    recent_->add(p);
  }
  setDocument(names.join(", "));
  QString from = first.info.description.app.empty() ? tr("a log without metadata")
                                        : QStringLiteral("%1 %2").arg(QString::fromStdString(first.info.description.app),
                                                                      QString::fromStdString(first.info.description.version));
  if (!first.info.date.empty()) from += tr(", %1").arg(QString::fromStdString(first.info.date));
  // A log never chooses the Ipopt options of the next run (describeLog leaves them out).
  if (!first.info.ipoptOptionsFile.empty())
    from += tr("; its Ipopt options file %1 was not applied (choose it in the solver's panel to use it)")
                .arg(QString::fromStdString(first.info.ipoptOptionsFile));
  if (!longer.isEmpty()) experiment_->setFileMessage(longer, false);
  if (!cut.isEmpty()) {
    // Said where it is seen and cannot be missed: the status bar and a message.
    experiment_->setFileMessage(cut.join('\n'), true);
    statusBar()->showMessage(tr("Opened %1 (%2), TRUNCATED: %3").arg(names.join(", "), from, cut.join("; ")));
    warnLater(this, tr("Truncated run log"), cut.join("\n\n"), "truncatedLogMessage");
  } else {
    statusBar()->showMessage(tr("Opened %1 (%2): use the slider or the arrow keys to scrub")
                                 .arg(names.join(", "), from), 10000);
  }
  return {};
}

QString MainWindow::overlayRun(const QStringList& paths) {
  if (paths.isEmpty()) return tr("no file given");
  if (runFilesSize(paths) > kBackgroundBytes) {
    readRunsInBackground(paths, true);
    return {};
  }
  std::vector<OpenedRun> runs;
  try {
    runs = readRunFiles(paths);
  } catch (const std::exception& e) {
    statusBar()->showMessage(tr("Cannot overlay run: %1").arg(QString::fromUtf8(e.what())), 10000);
    return QString::fromUtf8(e.what());
  }
  return showOverlaidRun(paths, std::move(runs));
}

QString MainWindow::showOverlaidRun(const QStringList& paths, std::vector<OpenedRun> runs) {
  std::vector<RunTrace> traces = session_->overlays();
  std::vector<RunTrace> added = overlayTraces(runs);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunDescription& d = runs[i].lane.description;
    // An overlay of another scenario says which: the views put it beside this run's.
    if (session_->laneCount() > 0 && !sameContent(d.settings.scenario, session_->scenario(0)))
      added[i].label += QStringLiteral(" (%1)").arg(QString::fromStdString(d.settings.scenario.name));
    const RunMetrics m = computeMetrics(d.settings.scenario, runs[i].lane.records, d.outcome);
    const QString outcome = QString::fromStdString(describeOutcome(d.outcome));
    overlayColumns_.push_back({added[i].label, added[i].color, m, outcome, hasMetrics(d.outcome)});
    traces.push_back(std::move(added[i]));
  }
  session_->setOverlays(std::move(traces));
  redrawWithOverlays();
  clearOverlayAct_->setEnabled(true);
  for (const QString& p : paths) recent_->add(p);
  const QStringList cut = truncations(runs);
  if (!cut.isEmpty()) {
    statusBar()->showMessage(tr("Overlaid %1 (dashed), TRUNCATED: %2").arg(paths.join(", "), cut.join("; ")));
    warnLater(this, tr("Truncated run log"), cut.join("\n\n"), "truncatedLogMessage");
  } else {
    statusBar()->showMessage(tr("Overlaid %1 (dashed)").arg(paths.join(", ")), 10000);
  }
  return {};
}

}  // namespace wmr::gui
