// The window's files and helpers around them: scenario files opened and saved (run logs:
// main_window_run_files.cpp), recent files, the title with its unsaved-changes mark, undo
// and redo of setting edits, scrubbing, the built-in help and the window icon.
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QMenu>
#include <QFileDialog>
#include <QFileInfo>
#include <QIcon>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>
#include <algorithm>

#include "app/gui/help_browser.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/recent_files.hpp"
#include "app/gui/run_files.hpp"
#include "app/gui/run_loader.hpp"
#include "app/gui/scrubber.hpp"
#include "app/gui/settings_undo.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/run_verdict.hpp"
#include "core/settings/scenario_document.hpp"
#include "core/settings/scenario_io.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/editors/simulator_panel.hpp"
#include "widgets/metrics/metrics_table.hpp"
#include "widgets/model/step_cursor.hpp"
#include "widgets/plots/time_plots_panel.hpp"
#include "widgets/stability/stability_panel.hpp"

// The resources (resources/wmr-nmpc.qrc: the icon, the user guide and its screenshots) are
// compiled into the static wmr_gui_lib, whose resource object nothing names: without this
// call the linker leaves them out of the program.
static void initResources() { Q_INIT_RESOURCE(wmr_nmpc); }

namespace wmr::gui {

using namespace wmr::widgets;

void MainWindow::buildFileSupport() {
  initResources();
  setWindowIcon(QIcon(QStringLiteral(":/icons/wmr-nmpc.png")));

  scrub_ = new Scrubber(this, session_, map_, plots_, stability_->region());
  addToolBar(Qt::BottomToolBarArea, scrub_->toolBar());

  undo_ = new SettingsUndo({experiment_, controller_, simulator_}, this);
  connect(experiment_, &ExperimentPanel::changed, undo_, [this] { undo_->capture(); });
  connect(controller_, &ControllerPanel::changed, undo_, [this] { undo_->capture(); });
  connect(simulator_, &SimulatorPanel::changed, undo_, [this] { undo_->capture(); });
  // Undo puts values back; which widgets take input follows from them, never from a snapshot.
  connect(undo_, &SettingsUndo::restored, this, [this] {
    experiment_->refreshEnabled();
    controller_->refreshEnabled();
  });
  connect(undo_, &SettingsUndo::restored, this, &MainWindow::onSettingsEdited);
  connect(undo_->stack(), &QUndoStack::cleanChanged, this, [this](bool clean) { setWindowModified(!clean); });
  undoAct_ = undo_->stack()->createUndoAction(this, tr("&Undo"));
  undoAct_->setObjectName("undoAction");
  undoAct_->setShortcut(QKeySequence::Undo);
  redoAct_ = undo_->stack()->createRedoAction(this, tr("&Redo"));
  redoAct_->setObjectName("redoAction");
  redoAct_->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});

  recent_ = new RecentFiles(new QMenu(tr("Open &recent"), this), this);
  connect(recent_, &RecentFiles::openRequested, this, [this](const QString& path, RecentFiles::Kind kind) {
    if (!QFileInfo::exists(path)) {
      QMessageBox::warning(this, tr("Open recent"), tr("%1 no longer exists.").arg(path));
      recent_->remove(path);
      return;
    }
    if (kind == RecentFiles::Kind::Scenario) {
      openScenarioFile(path);
    } else if (const QString e = openRun({path}); !e.isEmpty()) {
      QMessageBox::warning(this, tr("Cannot open run"), e);
    }
  });

  loader_ = new RunLoader(this);
  openRunAct_ = new QAction(tr("Open &run…"), this);
  openRunAct_->setObjectName("openRunAction");
  openRunAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  openRunAct_->setToolTip(tr("View a saved run (CSV log of the app, the CLI or a robot run); "
                             "select both logs of a compare run"));
  connect(openRunAct_, &QAction::triggered, this, [this] { openRunDialog(false); });
  overlayAct_ = new QAction(tr("&Overlay run…"), this);
  overlayAct_->setObjectName("overlayRunAction");
  overlayAct_->setToolTip(tr("Draw a saved run beside the current one, dashed and in its own colours"));
  connect(overlayAct_, &QAction::triggered, this, [this] { openRunDialog(true); });
  clearOverlayAct_ = new QAction(tr("Remove overlays"), this);
  clearOverlayAct_->setEnabled(false);
  connect(clearOverlayAct_, &QAction::triggered, this, &MainWindow::clearOverlays);

  // Shortcuts for the actions made in main_window_actions.cpp.
  resetAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  resetAct_->setToolTip(tr("Forget the run and put the robots back at the start pose (Ctrl+R)"));
  exportCsvAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  exportPlotsAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));

  helpAct_ = new QAction(tr("&User guide"), this);
  helpAct_->setObjectName("helpAction");
  helpAct_->setShortcut(QKeySequence::HelpContents);
  helpAct_->setShortcutContext(Qt::ApplicationShortcut);
  connect(helpAct_, &QAction::triggered, this, [this] { showHelp(); });
  addAction(helpAct_);
}

void MainWindow::setDocument(const QString& name) {
  document_ = name;
  updateTitle();
}

void MainWindow::updateTitle() {
  // "[*]" is where Qt draws the unsaved-changes mark (setWindowModified).
  setWindowTitle(document_.isEmpty() ? tr("WMR-NMPC Lab[*]") : tr("%1[*] — WMR-NMPC Lab").arg(document_));
}

void MainWindow::applyScenarioDocument(const ScenarioDocument& d) {
  const Scenario& s = d.scenario;
  SettingsUndo::Batch batch(undo_, tr("Scenario %1").arg(QString::fromStdString(s.name)));
  applyScenario(s);
  controller_->setDesignChoice(DesignChoice::of(s.design));
  if (d.solver) controller_->setSolverOptions(*d.solver);
  if (d.simulator) simulator_->setOptions(*d.simulator);
}

ScenarioDocument MainWindow::currentScenarioDocument() const {
  return {currentScenario(), currentSolverOptions(), simulator_->options()};
}

bool MainWindow::openScenarioFile(const QString& path) {
  try {
    const ScenarioDocument d = loadScenarioDocument(path.toStdString());
    {
      SettingsUndo::Batch batch(undo_, tr("Open %1").arg(QFileInfo(path).fileName()));
      applyScenarioDocument(d);
    }
    undo_->markClean();
    experiment_->setFileMessage(tr("Loaded %1").arg(QFileInfo(path).fileName()), false);
    scenarioPath_ = path;
    recent_->add(path);
    setDocument(QFileInfo(path).fileName());
    return true;
  } catch (const ScenarioError& e) {
    // Field and reason apart, so the user knows which member of the file to fix.
    const QString field = e.field.empty() ? tr("(syntax)") : QString::fromStdString(e.field);
    const QString msg = tr("%1\nfield: %2\nreason: %3")
                            .arg(QFileInfo(path).fileName(), field, QString::fromStdString(e.reason));
    experiment_->setFileMessage(msg, true);
    QMessageBox::warning(this, tr("Cannot load scenario"), msg);
  } catch (const std::exception& e) {
    experiment_->setFileMessage(QString::fromUtf8(e.what()), true);
    QMessageBox::warning(this, tr("Cannot load scenario"), QString::fromUtf8(e.what()));
  }
  return false;
}

bool MainWindow::saveScenarioFile(const QString& path) {
  try {
    // A file holds one design; compare mode saves the first of the two (equality).
    saveScenarioDocument(currentScenarioDocument(), path.toStdString());
    experiment_->setFileMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), false);
    scenarioPath_ = path;
    undo_->markClean();
    recent_->add(path);
    setDocument(QFileInfo(path).fileName());
    return true;
  } catch (const std::exception& e) {
    experiment_->setFileMessage(QString::fromUtf8(e.what()), true);
    QMessageBox::warning(this, tr("Cannot save scenario"), QString::fromUtf8(e.what()));
  }
  return false;
}

void MainWindow::clearOverlays() {
  session_->setOverlays({});
  overlayColumns_.clear();
  redrawWithOverlays();
  clearOverlayAct_->setEnabled(false);
}

// Every view anew with the session's traces and the overlays; a finished run keeps its end
// (metrics, fitted plots) and the step shown.
void MainWindow::redrawWithOverlays() {
  const int step = scrub_->cursor()->live() ? -1 : scrub_->cursor()->step();
  prepareViews({});
  if (session_->state() == RunSession::State::Finished) {
    const QString message = statusBar()->currentMessage();
    onFinished();
    statusBar()->showMessage(message);
  } else {
    onFrame();
  }
  scrub_->sync();
  if (step >= 0) scrub_->cursor()->seek(step);
}

void MainWindow::showHelp(const QString& section) {
  // The focus in this window: the help window itself may be the active one.
  QWidget* focus = QApplication::focusWidget();
  if (!focus || focus->window() != this) focus = focusWidget();
  const QString at = section.isEmpty() ? helpSectionFor(focus) : section;
  if (!help_) help_ = new HelpBrowser(this);
  help_->show();
  help_->raise();
  help_->showSection(at);
}

}  // namespace wmr::gui
