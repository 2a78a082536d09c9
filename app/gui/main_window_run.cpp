// A run from the window's side: starting the lanes, drawing frames, and the end of a run
// (metrics, exports).
#include <QComboBox>
#include <QDockWidget>
#include <QStatusBar>

#include "app/gui/main_window.hpp"
#include "app/gui/robot_link.hpp"
#include "app/gui/run_export.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/run_verdict.hpp"
#include "widgets/common/design_style.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/map/map_view.hpp"
#include "widgets/metrics/metrics_table.hpp"
#include "widgets/plots/time_plot.hpp"
#include "widgets/plots/time_plots_panel.hpp"
#include "widgets/stability/region_view.hpp"
#include "widgets/stability/stability_panel.hpp"

namespace wmr::gui {

using namespace wmr::widgets;

std::vector<RunSettings> MainWindow::laneSettings() const {
  const RunSettings base = currentRunSettings();
  std::vector<RunSettings> lanes;
  for (TerminalDesign d : designsOf(controller_->designChoice())) {
    lanes.push_back(base);
    lanes.back().scenario.design = d;
  }
  return lanes;
}

void MainWindow::prepareViews(const std::vector<TerminalDesign>& designs) {
  (void)designs;  // the session's traces already carry them
  const Scenario s = currentScenario();
  const TraceSet& t = session_->traces();
  map_->configure(t);
  plots_->configure(t, s.dt, s.bounds, s.reference.kind != ReferenceKind::Parking);
  stability_->region()->configure(t);
  metrics_->clearColumns();
}

bool MainWindow::startRun(bool paused) {
  if (!validationErrors().isEmpty()) return false;
  updatePreview();
  const std::vector<RunSettings> lanes = laneSettings();
  RunOptions ro;
  ro.paced = true;  // "as fast as possible" is a speed, so it can change mid-run
  // A robot runs in real time (PioneerPlant::realTime()); the speed is the views' only.
  ro.speed = robot_->connected() ? 1.0 : speeds()[std::max(0, speed_->currentIndex())];
  // On a robot the loop knows the link (docs/robot.md, "Timing of the link"): the pose's
  // age, the delay the dialog set, the robot's rounding. The simulator's runs stay as they were.
  if (const auto robot = robot_->connection()) {
    ro.link.poseAge = true;
    ro.link.delay = robot->delayForRuns();
    ro.link.roundCommands = true;
  }
  statusBar()->clearMessage();  // the last run's verdict is not this one's
  session_->start(lanes, ro, currentPlant(), paused);
  std::vector<TerminalDesign> designs;
  for (const RunSettings& s : lanes) designs.push_back(s.scenario.design);
  prepareViews(designs);
  updateActions();
  return true;
}

void MainWindow::run() {
  if (session_->state() == RunSession::State::Paused) {
    if (applyPausedEdits()) session_->resume();
    return;
  }
  if (!session_->active()) startRun(false);
}

void MainWindow::pause() { session_->pause(); }

void MainWindow::step() {
  if (session_->state() == RunSession::State::Paused && !applyPausedEdits()) return;
  if (!session_->active() && !startRun(true)) return;
  session_->stepOnce();
}

// The panels' controller settings, edited while paused, go to the run before it moves on:
// core builds the new controllers now and swaps them in at the next step.
bool MainWindow::applyPausedEdits() {
  if (!validationErrors().isEmpty()) return false;
  std::vector<Scenario> lanes;
  // A compare run keeps its lanes' designs (the panel cannot change them while paused).
  for (int i = 0; i < session_->laneCount(); ++i) {
    Scenario s = session_->solvingScenario(i);
    const Scenario panel = currentScenario();
    if (session_->laneCount() == 1) s.design = panel.design;
    s.N = panel.N;
    s.weights = panel.weights;
    s.gains = panel.gains;
    lanes.push_back(s);
  }
  SolverSettings solver = currentSolverOptions();
  solver.realTime = robot_->connected();  // as startRun() sets it
  if (const QString e = session_->changeControllers(lanes, solver); !e.isEmpty()) {
    statusBar()->showMessage(tr("The edit cannot apply to this run: %1").arg(e));
    return false;
  }
  return true;
}

void MainWindow::stop() { session_->stop(); }

void MainWindow::resetRun() {
  const auto designs = designsOf(controller_->designChoice());
  session_->reset(designs);
  prepareViews(designs);
  statusBar()->clearMessage();
  updatePreview();
  updateActions();
}

void MainWindow::toggleRun() {
  if (session_->state() == RunSession::State::Running) pause();
  else if (runAct_->isEnabled()) run();
}

void MainWindow::onFrame() {
  const TraceSet& t = session_->traces();
  map_->refresh(t);
  plots_->refresh(t, session_->displayTime(), session_->state() == RunSession::State::Running);
  stability_->region()->refresh(t);
  // The actions and the validation follow edits and changes of state (stateChanged), not
  // the frames: validating stats the Ipopt options file and summarises the scenario.
  updateRunState();
}

void MainWindow::onFinished() {
  onFrame();
  plots_->finish();
  std::vector<MetricsColumn> cols;
  QStringList summary, warnings, faults, stopped;
  bool everyFailed = false;
  for (int i = 0; i < session_->laneCount(); ++i) {
    const Scenario& s = session_->scenario(i);
    const RunOutcome& out = session_->outcome(i);
    const RunTrace& tr = session_->traces().traces[i];
    const RunMetrics m = computeMetrics(s, session_->records(i), out);
    QString outcome = QString::fromStdString(describeOutcome(out));
    const RunVerdict v = verdictOf(out);
    everyFailed = everyFailed || v == RunVerdict::EverySolveFailed;
    if (v == RunVerdict::EverySolveFailed || v == RunVerdict::CompletedWithFailedSolves) {
      if (const std::string w = failureWarning(m); !w.empty()) outcome += QStringLiteral(" — ") + QString::fromStdString(w);
      warnings << QStringLiteral("%1: %2").arg(tr.label, QString::fromStdString(describeOutcome(out)));
    }
    if (out.end == RunEnd::Faulted)
      faults << QStringLiteral("%1: %2").arg(tr.label, QString::fromStdString(describeOutcome(out)));
    if (out.end == RunEnd::Stopped) stopped << tr.label;
    // A run that never took a step has no metrics: its column says why, and nothing else.
    cols.push_back({designLabel(tr.design), tr.color, m, outcome, hasMetrics(out)});
    if (hasMetrics(out))
      summary << QStringLiteral("%1 |e| = %2 mm").arg(tr.label).arg(m.finalPositionError * 1000.0, 0, 'f', 1);
  }
  cols.insert(cols.end(), overlayColumns_.begin(), overlayColumns_.end());  // beside, to compare
  metrics_->setColumns(cols);
  if (auto* d = findChild<QDockWidget*>("dock-metrics")) d->raise();
  // A fault, a stop or failed solves are never "finished": they stay in the status bar until
  // the next message.
  if (!faults.isEmpty()) {
    if (robot_->active()) robot_->noteRunFault(QString::fromStdString(session_->outcome(0).message));
    statusBar()->showMessage(tr("Run ended by a fault. %1").arg(faults.join("; ")));
  } else if (!stopped.isEmpty())
    statusBar()->showMessage(tr("Run stopped by the user%1.%2")
                                 .arg(summary.isEmpty() ? QString() : QStringLiteral(": ") + summary.join(", "),
                                      warnings.isEmpty() ? QString() : QStringLiteral(" ") + warnings.join("; ")));
  else if (warnings.isEmpty())
    statusBar()->showMessage(tr("Run completed: %1").arg(summary.join(", ")), 10000);
  else if (everyFailed)
    statusBar()->showMessage(tr("Run failed: the design never controlled the robot. %1").arg(warnings.join("; ")));
  else
    statusBar()->showMessage(tr("Run with failed solves. %1").arg(warnings.join("; ")));
  updateActions();
}

QStringList MainWindow::exportCsv(const QString& path) const {
  return gui::exportCsv(*session_, path);
}

QStringList MainWindow::exportPlots(const QString& dir, const QString& stem) const {
  std::vector<std::pair<QString, QCustomPlot*>> plots = {{"map", map_},
                                                         {"region", stability_->region()->plot()}};
  const auto& names = TimePlotsPanel::plotNames();
  for (std::size_t i = 0; i < plots_->plots().size(); ++i) plots.push_back({names[i], plots_->plots()[i]});
  QStringList caption;
  if (session_->state() == RunSession::State::Finished)
    for (int i = 0; i < session_->laneCount(); ++i)
      caption << QStringLiteral("%1 / %2: %3")
                     .arg(QString::fromStdString(session_->scenario(i).name),
                          QString::fromUtf8(toString(session_->scenario(i).design).data()),
                          QString::fromStdString(describeOutcome(session_->outcome(i))));
  return gui::exportPlots(plots, dir, stem.isEmpty() ? QStringLiteral("run") : stem,
                          caption.join(QStringLiteral("; ")));
}

}  // namespace wmr::gui
