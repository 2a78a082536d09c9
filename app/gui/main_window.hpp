#pragma once
// The main window: the map in the middle, dockable panels around it (experiment,
// controller, simulator, stability, time plots, metrics) whose layout persists, and the
// run controls. It assembles the scenario from the panels, evaluates (17)-(18) as the
// weights change, and drives a RunSession.
#include <QDateTime>
#include <QMainWindow>
#include <QPointer>
#include <QProgressDialog>
#include <cstdint>
#include <memory>
#include <vector>

#include "app/gui/plant_factory.hpp"
#include "app/gui/robot_connection.hpp"
#include "app/gui/run_files.hpp"
#include "app/gui/run_session.hpp"
#include "core/settings/solver_settings.hpp"
#include "core/scenario/scenario.hpp"

namespace wmr {
struct ScenarioDocument;
}

class QAction;
class QComboBox;
class QLabel;

namespace wmr::widgets {
class ControllerPanel;
class ExperimentPanel;
class MapView;
class MetricsTable;
struct MetricsColumn;
class SimulatorPanel;
class StabilityPanel;
class TimePlotsPanel;
}  // namespace wmr::widgets

namespace wmr::gui {

class HandDrive;
class HelpBrowser;
class LessonDock;
class RecentFiles;
class RobotLink;
class RunLoader;
class RobotStatusLine;
class Scrubber;
class SettingsUndo;
class StudyDock;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  // The speeds of the toolbar, in its order; the last means "as fast as possible".
  static const std::vector<double>& speeds();

  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // A whole scenario (a preset or a file): every panel shows it.
  void applyScenario(const Scenario& s);
  // The scenario of the panels' valid fields, with design = the first design that runs.
  Scenario currentScenario() const;
  // A scenario file's whole content: the scenario with its design, and the solver's and the
  // simulator's settings when the file has them (what Save writes and Open reads).
  void applyScenarioDocument(const ScenarioDocument& d);
  ScenarioDocument currentScenarioDocument() const;
  SolverSettings currentSolverOptions() const;
  // What a run started now would run: the panels' scenario, solver and simulator as one value
  // (the solver keeping a real-time schedule on a robot).
  RunSettings currentRunSettings() const;
  PlantSpec currentPlant() const;
  // What keeps Run disabled, in words; empty when the settings can run.
  QStringList validationErrors() const;
  QString validationMessage() const;
  // For tests: how many times the panels' settings were validated (on edits and changes of
  // state, never per frame of a run).
  int validationCount() const { return validations_; }

  void setSpeedIndex(int index);
  // Exports of the last run; throw std::runtime_error on failure.
  QStringList exportCsv(const QString& path) const;
  QStringList exportPlots(const QString& dir, const QString& stem) const;

  widgets::ExperimentPanel* experimentPanel() const { return experiment_; }
  widgets::ControllerPanel* controllerPanel() const { return controller_; }
  widgets::SimulatorPanel* simulatorPanel() const { return simulator_; }
  widgets::StabilityPanel* stabilityPanel() const { return stability_; }
  widgets::MapView* mapView() const { return map_; }
  widgets::TimePlotsPanel* timePlots() const { return plots_; }
  widgets::MetricsTable* metricsTable() const { return metrics_; }
  RunSession* session() const { return session_; }
  QAction* runAction() const { return runAct_; }
  QAction* pauseAction() const { return pauseAct_; }
  QAction* stepAction() const { return stepAct_; }
  QAction* stopAction() const { return stopAct_; }
  QAction* resetAction() const { return resetAct_; }
  QAction* connectRobotAction() const { return connectAct_; }
  QAction* disconnectRobotAction() const { return disconnectAct_; }
  RobotLink* robotLink() const { return robot_; }
  RobotStatusLine* robotStatusLine() const { return robotStatus_; }
  StudyDock* studyDock() const { return study_; }

  // The dialog's path to a robot: `address` as RobotConnectDialog::address() builds it.
  // A malformed one returns parseRobotEndpoint()'s message (also shown in the status bar)
  // and leaves the app as it was; otherwise connecting starts off the GUI thread and the
  // status line follows it. While connected, runs go to the robot.
  QString connectToRobot(const QString& address, const RobotTiming& timing = {});

  // main_window_files.cpp: files, recent files, undo, help, scrubbing.
  // A scenario file into the panels; false (and the reason shown) when it cannot be read.
  bool openScenarioFile(const QString& path);
  bool saveScenarioFile(const QString& path);
  // Saved runs (CSV logs, one per lane) into the views, as a run that just ended; an error
  // message naming the file and line when one cannot be read, and nothing changed then.
  QString openRun(const QStringList& paths);
  // Saved runs drawn beside the current run for comparison; they stay until cleared.
  QString overlayRun(const QStringList& paths);
  // main_window_run_files.cpp: logs larger than this together are read on a worker thread
  // behind a progress dialog with Cancel; openRun and overlayRun then return at once (an
  // empty message), and the run appears when it has been read, or the error is shown then.
  static constexpr std::uint64_t kBackgroundBytes = std::uint64_t(8) << 20;
  RunLoader* runLoader() const { return loader_; }
  void clearOverlays();
  // The user guide at the section of the focused panel (F1), or at `section`.
  void showHelp(const QString& section = {});
  Scrubber* scrubber() const { return scrub_; }
  RecentFiles* recentFiles() const { return recent_; }
  SettingsUndo* settingsUndo() const { return undo_; }
  HelpBrowser* helpBrowser() const { return help_; }
  QAction* undoAction() const { return undoAct_; }
  QAction* redoAction() const { return redoAct_; }
  QAction* exportCsvAction() const { return exportCsvAct_; }
  QAction* exportPlotsAction() const { return exportPlotsAct_; }
  QAction* helpAction() const { return helpAct_; }
  // main_window_lessons.cpp: guided lessons and driving by hand.
  LessonDock* lessonDock() const { return lessons_; }
  HandDrive* handDrive() const { return drive_; }
  // A run of one lane driven by `controller` in place of the NMPC (driving by hand): the
  // panels' scenario for `duration` s, in real time. False when the settings cannot run or
  // a run is active.
  bool startDrivenRun(std::unique_ptr<Controller> controller, double duration);
  // main_window_view.cpp: presentation mode (View menu, Ctrl+Shift+P), saved with the layout.
  QAction* presentationAction() const { return presentationAct_; }
  bool presentation() const;
  void setPresentation(bool on);

 public slots:
  void run();          // starts a run, or resumes a paused one
  void pause();
  void step();
  void stop();
  void resetRun();
  void toggleRun();    // Space (outside text fields): run, pause, resume
  void connectRobotDialog();
  void disconnectRobot();  // stops a run on the robot first

 protected:
  void closeEvent(QCloseEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  void showEvent(QShowEvent* e) override;
  void childEvent(QChildEvent* e) override;

 private:
  // main_window.cpp: panels and their wiring.
  void buildDocks();
  void unclipDocks();
  void onSettingsEdited();
  void updateStability();
  void updatePreview();
  void updateActions();
  // main_window_actions.cpp: menus, toolbar, shortcuts, files, layout.
  void buildActions();
  void buildMenus();
  void loadScenario();
  void saveScenario();    // Ctrl+S: over the current file, or asks when there is none
  void saveScenarioAs();  // Ctrl+Shift+S: always asks
  void exportCsvDialog();
  std::string runName() const;  // the scenario of the run on screen, for export file names
  void exportPlotsDialog();
  void restoreLayout();
  void saveLayout() const;
  // main_window_run.cpp: a run's frames and its end.
  void onFrame();
  void updateRunState();  // the state and time readout, each frame
  void onFinished();
  void prepareViews(const std::vector<TerminalDesign>& designs);
  // The lanes' settings, whole: the panels' one RunSettings with each lane's design.
  std::vector<RunSettings> laneSettings() const;
  bool startRun(bool paused);
  bool applyPausedEdits();  // false (and the reason shown) when the run cannot take them
  // main_window_files.cpp
  void buildFileSupport();  // scrubber, recent files, undo stack, title, shortcuts
  void openRunDialog(bool overlay);
  void readRunsInBackground(const QStringList& paths, bool overlay);
  QString showOpenedRun(const QStringList& paths, std::vector<OpenedRun> runs);
  QString showOverlaidRun(const QStringList& paths, std::vector<OpenedRun> runs);
  void redrawWithOverlays();
  void setDocument(const QString& name);
  void updateTitle();
  // main_window_view.cpp
  void buildViewSupport();
  void arrangeDocks();
  void keepMapRoom();
  void fitToolBars();  // text beside the icons while the top toolbars fit in one row
  QSize firstSize() const;  // the window's size at a first start on this screen
  void fitToScreen();
  // main_window_lessons.cpp
  void buildLessons();
  void buildLessonsToolBar();  // the Lessons button: the lessons a student sees at a start
  void buildLessonsLayout();  // after the saved layout: no lesson and no drive at a start
  // main_window_robot.cpp: the robot's menu, toolbar actions, status line and run rules.
  void buildRobotActions();
  QStringList settingsErrors() const;  // the panels' own, robot or not
  QString ipoptOptionsError() const;   // the user's Ipopt options file, checked by core
  struct IpoptOptionsCheck {
    QString path;
    QDateTime modified;
    QString error;
  };
  mutable int validations_ = 0;
  mutable IpoptOptionsCheck ipoptCheck_;  // the last check, redone when the file changes
  QStringList robotErrors() const;     // what the robot forbids now (compare, connecting)
  void onRobotStateChanged();

  widgets::ExperimentPanel* experiment_ = nullptr;
  widgets::ControllerPanel* controller_ = nullptr;
  widgets::SimulatorPanel* simulator_ = nullptr;
  widgets::StabilityPanel* stability_ = nullptr;
  widgets::MapView* map_ = nullptr;
  widgets::TimePlotsPanel* plots_ = nullptr;
  widgets::MetricsTable* metrics_ = nullptr;
  QLabel* validation_ = nullptr;
  QLabel* runState_ = nullptr;
  QLabel* statusMessage_ = nullptr;  // the status bar's temporary message, whole
  QComboBox* speed_ = nullptr;
  QAction *runAct_ = nullptr, *pauseAct_ = nullptr, *stepAct_ = nullptr, *stopAct_ = nullptr,
          *resetAct_ = nullptr, *toggleAct_ = nullptr, *exportCsvAct_ = nullptr,
          *exportPlotsAct_ = nullptr, *connectAct_ = nullptr, *disconnectAct_ = nullptr;
  RobotLink* robot_ = nullptr;
  RobotStatusLine* robotStatus_ = nullptr;
  QAction *undoAct_ = nullptr, *redoAct_ = nullptr, *helpAct_ = nullptr, *openRunAct_ = nullptr,
          *overlayAct_ = nullptr, *clearOverlayAct_ = nullptr;
  QAction* presentationAct_ = nullptr;
  Scrubber* scrub_ = nullptr;
  RecentFiles* recent_ = nullptr;
  SettingsUndo* undo_ = nullptr;
  HelpBrowser* help_ = nullptr;
  RunLoader* loader_ = nullptr;
  QPointer<QProgressDialog> loadDialog_;  // while a large log is read
  QString document_;  // the scenario, file or run the title names
  QString scenarioPath_;  // the scenario file opened or saved last, for Save; empty: none
  std::vector<widgets::MetricsColumn> overlayColumns_;  // Table I of the overlaid runs
  StudyDock* study_ = nullptr;
  LessonDock* lessons_ = nullptr;
  HandDrive* drive_ = nullptr;
  QByteArray defaultLayout_;
  RunSession* session_ = nullptr;
  Scenario base_;  // name and description of the preset or file the panels started from
};

}  // namespace wmr::gui
