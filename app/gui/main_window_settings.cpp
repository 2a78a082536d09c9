// The window's settings: the panels' scenario, solver and simulator read as one value, a
// scenario put into the panels, and what is wrong with the settings (the Run button's
// reasons, checked when they change).
#include <QDateTime>
#include <QFileInfo>

#include "app/gui/main_window.hpp"
#include "app/gui/robot_link.hpp"
#include "app/gui/settings_undo.hpp"
#include "core/nmpc/ipopt_settings.hpp"
#include "core/scenario/limits.hpp"
#include "core/scenario/scenario_label.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/editors/simulator_panel.hpp"
#include "widgets/map/map_view.hpp"

namespace wmr::gui {

void MainWindow::applyScenario(const Scenario& s) {
  {
    // One undoable step; the new scenario is the clean state of the unsaved-changes mark.
    SettingsUndo::Batch batch(undo_, tr("Scenario %1").arg(QString::fromStdString(s.name)));
    base_ = s;
    scenarioPath_.clear();  // Save asks for a name until a file is opened or saved
    experiment_->setFileMessage({}, false);  // a file's "Loaded" is not this scenario's
    experiment_->setScenario(s);
    controller_->setScenario(s);
    // A run of the previous scenario must not stay on screen (or be exported) as this one's.
    if (!session_->active()) resetRun();
    map_->fitAll();
  }
  undo_->markClean();
  setDocument(QString::fromStdString(s.name));
}

Scenario MainWindow::currentScenario() const {
  Scenario s = base_;
  experiment_->applyTo(s);
  controller_->applyTo(s);
  // A dragged goal or an edited weight makes a preset custom: its name and description say so.
  return labelledByContent(std::move(s));
}

SolverSettings MainWindow::currentSolverOptions() const {
  SolverSettings o;
  controller_->applyTo(o);
  return o;
}

// While connected, runs go to the robot; the simulator's settings wait for the next
// simulated run.
PlantSpec MainWindow::currentPlant() const {
  return PlantSpec{simulator_->options(), robot_->connection(), currentScenario().bounds};
}

QStringList MainWindow::settingsErrors() const {
  ++validations_;
  QStringList e = experiment_->errors() + controller_->errors();
  if (const QString d = controller_->pausedDesignError(); !d.isEmpty()) e << d;
  // The simulator's settings do not apply to a robot (and its panel is locked then).
  if (!robot_->active()) e += simulator_->errors();
  if (const QString opt = ipoptOptionsError(); !opt.isEmpty()) e << opt;
  if (e.isEmpty()) {
    const Scenario s = currentScenario();
    if (auto size = limits::runSizeError(s)) e << tr("duration: %1").arg(QString::fromStdString(*size));
  }
  return e;
}

// The user's Ipopt options file, checked by core against the options Ipopt registers; again
// only when its name or its modification time changes, since this runs on every keystroke.
QString MainWindow::ipoptOptionsError() const {
  const SolverSettings o = currentSolverOptions();
  const QString path = QString::fromStdString(o.ipopt.optionsFile);
  if (path.isEmpty() || o.solver != SolverKind::Ipopt) return {};  // the file is Ipopt's alone
  const QDateTime modified = QFileInfo(path).lastModified();
  if (path != ipoptCheck_.path || modified != ipoptCheck_.modified) {
    ipoptCheck_ = {path, modified, {}};
    try {
      nmpc::checkIpoptOptionsFile(path.toStdString());
    } catch (const std::exception& e) {
      ipoptCheck_.error = tr("Ipopt options: %1").arg(QString::fromStdString(e.what()));
    }
  }
  return ipoptCheck_.error;
}

QStringList MainWindow::validationErrors() const { return settingsErrors() + robotErrors(); }

QString MainWindow::validationMessage() const { return validation_->text(); }

RunSettings MainWindow::currentRunSettings() const {
  RunSettings s;
  s.scenario = currentScenario();
  s.solver = currentSolverOptions();
  // The speed is how fast the views play the run, so it never changes the control: on the
  // simulator a solve is limited by iterations (the same control as the CLI's, on every
  // machine); a robot keeps the real-time limit.
  s.solver.realTime = robot_->connected();
  s.simulator = currentPlant().simulator;
  return s;
}

}  // namespace wmr::gui
