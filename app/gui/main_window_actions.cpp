// Menus, toolbar, shortcuts, scenario files, exports and the persisted layout.
#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>

#include "app/gui/help.hpp"
#include "app/gui/recent_files.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/hand_drive.hpp"
#include "app/gui/lesson_dock.hpp"
#include "app/gui/robot_link.hpp"
#include "core/settings/scenario_io.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/map/map_view.hpp"

namespace wmr::gui {

using namespace wmr::widgets;

void MainWindow::buildActions() {
  QStyle* st = style();
  runAct_ = new QAction(st->standardIcon(QStyle::SP_MediaPlay), tr("Run"), this);
  runAct_->setObjectName("runAction");
  runAct_->setToolTip(tr("Run the closed loop (F5 or Ctrl+Return, from any field; Space outside "
                         "text fields); resumes a paused run with its edits"));
  // Keys that no text field takes for itself, so they run from wherever the focus is.
  runAct_->setShortcuts({QKeySequence(Qt::Key_F5), QKeySequence(Qt::CTRL | Qt::Key_Return),
                         QKeySequence(Qt::CTRL | Qt::Key_Enter)});
  addAction(runAct_);
  pauseAct_ = new QAction(st->standardIcon(QStyle::SP_MediaPause), tr("Pause"), this);
  pauseAct_->setObjectName("pauseAction");
  stepAct_ = new QAction(st->standardIcon(QStyle::SP_MediaSkipForward), tr("Step"), this);
  stepAct_->setObjectName("stepAction");
  stepAct_->setToolTip(tr("One control step dt: solve (7) once and apply u (pauses the run)"));
  stepAct_->setShortcut(QKeySequence(Qt::Key_Period));
  stopAct_ = new QAction(st->standardIcon(QStyle::SP_MediaStop), tr("Stop"), this);
  stopAct_->setObjectName("stopAction");
  stopAct_->setShortcut(QKeySequence(Qt::Key_Escape));
  stopAct_->setToolTip(tr("Stop the run; the robot comes to a standstill (Esc)"));
  resetAct_ = new QAction(st->standardIcon(QStyle::SP_BrowserReload), tr("Reset"), this);
  resetAct_->setObjectName("resetAction");
  resetAct_->setToolTip(tr("Forget the run and put the robots back at the start pose"));
  // Space is a window-wide toggle; line edits still get their spaces (shortcut override).
  toggleAct_ = new QAction(tr("Run / Pause"), this);
  toggleAct_->setShortcut(QKeySequence(Qt::Key_Space));
  toggleAct_->setShortcutContext(Qt::WindowShortcut);
  addAction(toggleAct_);
  connect(runAct_, &QAction::triggered, this, &MainWindow::run);
  connect(pauseAct_, &QAction::triggered, this, &MainWindow::pause);
  connect(stepAct_, &QAction::triggered, this, &MainWindow::step);
  connect(stopAct_, &QAction::triggered, this, &MainWindow::stop);
  connect(resetAct_, &QAction::triggered, this, &MainWindow::resetRun);
  connect(toggleAct_, &QAction::triggered, this, &MainWindow::toggleRun);

  exportCsvAct_ = new QAction(tr("Export run as CSV…"), this);
  exportCsvAct_->setObjectName("exportCsvAction");
  exportPlotsAct_ = new QAction(tr("Export plots as PNG and PDF…"), this);
  connect(exportCsvAct_, &QAction::triggered, this, &MainWindow::exportCsvDialog);
  connect(exportPlotsAct_, &QAction::triggered, this, &MainWindow::exportPlotsDialog);

  speed_ = new QComboBox;
  speed_->setObjectName("speed");
  speed_->addItems({tr("Real time"), tr("2x"), tr("5x"), tr("10x"), tr("As fast as possible")});
  speed_->setToolTip(tr("Pace of the simulated loop: one step per dt of wall-clock time divided "
                        "by the factor, or no pacing at all"));
  connect(speed_, &QComboBox::currentIndexChanged, this,
          [this](int i) { session_->setSpeed(speeds()[std::max(0, i)]); });

  auto* tb = addToolBar(tr("Run"));
  tb->setObjectName("toolbar-run");
  tb->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  tb->addActions({runAct_, pauseAct_, stepAct_, stopAct_, resetAct_});
  tb->addSeparator();
  tb->addWidget(speed_);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open scenario…"), QKeySequence::Open, this, &MainWindow::loadScenario);
  file->addAction(tr("&Save scenario"), QKeySequence::Save, this, &MainWindow::saveScenario)
      ->setObjectName("saveAction");
  file->addAction(tr("Save scenario &as…"), QKeySequence::SaveAs, this, &MainWindow::saveScenarioAs)
      ->setObjectName("saveAsAction");
  file->addSeparator();
  file->addActions({openRunAct_, overlayAct_, clearOverlayAct_});
  file->addMenu(recent_->menu());
  file->addSeparator();
  file->addAction(exportCsvAct_);
  file->addAction(exportPlotsAct_);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addActions({undoAct_, redoAct_});

  QMenu* runMenu = menuBar()->addMenu(tr("&Run"));
  runMenu->addActions({runAct_, pauseAct_, stepAct_, stopAct_, resetAct_});
  runMenu->addAction(toggleAct_);
  runMenu->addSeparator();
  runMenu->addAction(drive_->action());

  QMenu* robotMenu = menuBar()->addMenu(tr("R&obot"));
  robotMenu->addActions({connectAct_, disconnectAct_});

  menuBar()->addMenu(lessons_->menu());

  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
  view->addSeparator();
  view->addAction(presentationAct_);
  view->addAction(tr("Fit map"), this, [this] { map_->fitAll(); });
  view->addAction(tr("Reset layout"), this, [this] { restoreState(defaultLayout_); });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(helpAct_);
  help->addMenu(lessons_->menu());
  help->addAction(tr("&About WMR-NMPC Lab"), this, [this] { showAbout(this); });
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::loadScenario() {
  QSettings settings;
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open scenario"), settings.value("files/dir", QDir::homePath()).toString(),
      tr("Scenario files (*.wmr.json *.json);;All files (*)"));
  if (path.isEmpty()) return;
  settings.setValue("files/dir", QFileInfo(path).absolutePath());
  openScenarioFile(path);  // main_window_files.cpp
}

void MainWindow::saveScenario() {
  if (scenarioPath_.isEmpty()) {
    saveScenarioAs();
    return;
  }
  if (!settingsErrors().isEmpty()) {
    QMessageBox::warning(this, tr("Cannot save scenario"), settingsErrors().join('\n'));
    return;
  }
  saveScenarioFile(scenarioPath_);
}

void MainWindow::saveScenarioAs() {
  // The panels' errors only: what the robot forbids (compare) is no reason not to save.
  if (!settingsErrors().isEmpty()) {
    QMessageBox::warning(this, tr("Cannot save scenario"), settingsErrors().join('\n'));
    return;
  }
  QSettings settings;
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save scenario"),
      settings.value("files/dir", QDir::homePath()).toString() + "/" +
          QString::fromStdString(currentScenario().name.empty() ? "scenario" : currentScenario().name) + ".wmr.json",
      tr("Scenario files (*.wmr.json *.json)"));  // .wmr.json: the desktop's MIME type
  if (path.isEmpty()) return;
  settings.setValue("files/dir", QFileInfo(path).absolutePath());
  saveScenarioFile(path);  // main_window_files.cpp
}

// Exports are of the run, whatever the panels show now.
std::string MainWindow::runName() const {
  const std::string n = session_->laneCount() > 0 ? session_->scenario(0).name : currentScenario().name;
  return n.empty() ? "run" : n;
}

void MainWindow::exportCsvDialog() {
  QSettings settings;
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export run as CSV"),
      settings.value("files/dir", QDir::homePath()).toString() + "/" +
          QString::fromStdString(runName()) + ".csv",
      tr("CSV files (*.csv)"));
  if (path.isEmpty()) return;
  settings.setValue("files/dir", QFileInfo(path).absolutePath());
  try {
    statusBar()->showMessage(tr("Wrote %1").arg(exportCsv(path).join(", ")), 8000);
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Export failed"), QString::fromUtf8(e.what()));
  }
}

void MainWindow::exportPlotsDialog() {
  QSettings settings;
  const QString dir = QFileDialog::getExistingDirectory(
      this, tr("Export plots into"), settings.value("files/dir", QDir::homePath()).toString());
  if (dir.isEmpty()) return;
  settings.setValue("files/dir", dir);
  try {
    const QStringList files = exportPlots(dir, QString::fromStdString(runName()));
    statusBar()->showMessage(tr("Wrote %1 files into %2").arg(files.size()).arg(dir), 8000);
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Export failed"), QString::fromUtf8(e.what()));
  }
}

void MainWindow::setSpeedIndex(int index) { speed_->setCurrentIndex(index); }

void MainWindow::restoreLayout() {
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  setPresentation(settings.value("window/presentation", false).toBool());
  const int speed = settings.value("run/speed", 0).toInt();
  if (speed >= 0 && speed < int(speeds().size())) speed_->setCurrentIndex(speed);
}

void MainWindow::saveLayout() const {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  settings.setValue("window/presentation", presentation());
  settings.setValue("run/speed", speed_->currentIndex());
}

void MainWindow::closeEvent(QCloseEvent* e) {
  session_->stop();           // a robot run stops the robot now
  robot_->disconnectRobot();  // close sequence off the GUI thread; RobotLink waits for it
  saveLayout();
  e->accept();
}

}  // namespace wmr::gui
