#include "app/gui/dock_scroll.hpp"
#include "app/gui/main_window.hpp"

#include <limits>

#include <QGuiApplication>
#include <algorithm>
#include <map>
#include <QScreen>

#include <QAction>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QResizeEvent>
#include <QScrollArea>
#include <QScrollBar>
#include <QTimer>
#include <QStatusBar>
#include <QUndoStack>

#include "app/gui/preview.hpp"
#include "app/gui/robot_link.hpp"
#include "app/gui/settings_undo.hpp"
#include "app/gui/scenario_summary.hpp"
#include "app/gui/study_dock.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/scenario/limits.hpp"
#include "core/scenario/scenario_label.hpp"
#include "core/stability/conditions.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/editors/number_field.hpp"
#include "widgets/editors/simulator_panel.hpp"
#include "widgets/map/map_view.hpp"
#include "widgets/metrics/metrics_table.hpp"
#include "widgets/plots/time_plots_panel.hpp"
#include "widgets/stability/region_view.hpp"
#include "widgets/stability/stability_panel.hpp"

namespace wmr::gui {

using namespace wmr::widgets;

const std::vector<double>& MainWindow::speeds() {
  // "As fast as possible" is a pace no solver reaches: the runner then never sleeps.
  static const std::vector<double> s = {1.0, 2.0, 5.0, 10.0, 1e9};
  return s;
}

namespace {
QDockWidget* dock(QMainWindow* w, const QString& title, const QString& name, QWidget* content,
                  bool scroll) {
  auto* d = new QDockWidget(title, w);
  d->setObjectName(name);
  d->setWidget(scroll ? dockScrollArea(content) : content);
  return d;
}
// A status-bar text that wraps: one line when it fits, as many as it needs at the bar's width
// when not. The layout gets its height from sizeHint() at the width it has (a layout that
// asked heightForWidth() would ask at a squeezed width, one word a line), and never a width
// of its own, so that a long text cannot widen the window.
class WrappingLabel : public QLabel {
 public:
  QSize minimumSizeHint() const override { return {1, fontMetrics().height()}; }
  QSize sizeHint() const override {
    // On a screen under 400 px tall (1024 x 600 at scale 2) a second line would push the
    // window past the screen: one line there, the whole message in the tooltip.
    const QScreen* s = screen();
    if (s && s->availableGeometry().height() < 400) return {1, fontMetrics().height()};
    return {1, std::max(fontMetrics().height(), QLabel::heightForWidth(std::max(width(), 200)))};
  }
  bool hasHeightForWidth() const override { return false; }

 protected:
  void resizeEvent(QResizeEvent* e) override {
    QLabel::resizeEvent(e);
    if (e->oldSize().width() != e->size().width()) updateGeometry();  // fewer or more lines now
  }
};

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("mainWindow");
  session_ = new RunSession(this);
  robot_ = new RobotLink(this);
  // The first start: 1600 x 1000, or what the screen offers (a 1280 x 800 laptop); later
  // starts restore the saved geometry.
  resize(firstSize());
  buildDocks();
  buildLessons();
  buildActions();
  buildRobotActions();
  buildLessonsToolBar();
  buildFileSupport();
  buildViewSupport();
  buildMenus();
  arrangeDocks();
  connect(session_, &RunSession::frame, this, &MainWindow::onFrame);
  connect(session_, &RunSession::finished, this, &MainWindow::onFinished);
  connect(session_, &RunSession::stateChanged, this, &MainWindow::updateActions);

  // The paper's forward parking to (2, 2, pi/2) with both stabilizing designs side by side.
  controller_->setDesignChoice(DesignChoice::Compare);
  applyScenario(*findScenario("forward-90"));
  resetRun();
  undo_->stack()->clear();  // the start is no edit to undo
  undo_->markClean();
  defaultLayout_ = saveState();
  restoreLayout();
  buildLessonsLayout();
}

MainWindow::~MainWindow() = default;

// Grown back from a small size, panels that scroll take the room they need again, as far as
// the window has it; shrinking leaves the user's sizes alone.
void MainWindow::resizeEvent(QResizeEvent* e) {
  QMainWindow::resizeEvent(e);
  keepMapRoom();
  fitToolBars();
  if (e->oldSize().isValid() && (e->size().width() > e->oldSize().width() ||
                                 e->size().height() > e->oldSize().height()))
    QTimer::singleShot(0, this, &MainWindow::unclipDocks);
}

void MainWindow::showEvent(QShowEvent* e) {
  QMainWindow::showEvent(e);
  fitToScreen();
  QTimer::singleShot(0, this, [this] {
    fitToScreen();  // the frame's margins are known once it is up
    unclipDocks();  // a restored geometry may be larger
  });
}

void MainWindow::unclipDocks() {
  // Presentation mode keeps the map large; its panels scroll (main_window_view.cpp).
  if (presentation()) return;
  // resizeDocks may give a dock less than it was asked for (seen at 1600 x 1000: the plots
  // asked 263 px and got 260, 1 px short of their content), so ask again, for more each
  // time, until nothing scrolls; the layout runs at once, so each pass measures the last.
  for (int pass = 0, extra = 0; pass < 6; ++pass, extra = 2 * extra + 4) {
    // What each panel misses of its content (its scroll bars' ranges); docks that share a
    // tab group share one size, so the group takes the largest need of its members.
    std::map<QDockWidget*, QSize> need;
    for (QDockWidget* d : findChildren<QDockWidget*>()) {
      auto* area = qobject_cast<QScrollArea*>(d->widget());
      if (!area || !area->widget() || d->isFloating() || d->isHidden()) continue;
      need[d] = {area->horizontalScrollBar()->maximum(), area->verticalScrollBar()->maximum()};
    }
    QList<QDockWidget*> wide, tall;
    QList<int> widths, heights;
    for (auto [d, n] : need) {
      for (QDockWidget* other : tabifiedDockWidgets(d))
        if (auto it = need.find(other); it != need.end()) n = n.expandedTo(it->second);
      if (n.width() > 0) wide << d, widths << d->width() + n.width() + 2 + extra;
      if (n.height() > 0) tall << d, heights << d->height() + n.height() + 2 + extra;
    }
    if (wide.isEmpty() && tall.isEmpty()) return;
    if (!wide.isEmpty()) resizeDocks(wide, widths, Qt::Horizontal);
    if (!tall.isEmpty()) resizeDocks(tall, heights, Qt::Vertical);
    layout()->activate();
  }
}

void MainWindow::buildDocks() {
  map_ = new MapView;
  setCentralWidget(map_);
  experiment_ = new ExperimentPanel;
  controller_ = new ControllerPanel;
  simulator_ = new SimulatorPanel;
  stability_ = new StabilityPanel;
  plots_ = new TimePlotsPanel;
  metrics_ = new MetricsTable;

  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);
  auto* dExp = dock(this, tr("Experiment"), "dock-experiment", experiment_, true);
  auto* dCtl = dock(this, tr("Controller"), "dock-controller", controller_, true);
  auto* dSim = dock(this, tr("Simulator"), "dock-simulator", simulator_, true);
  auto* dStab = dock(this, tr("Stability (17)-(18)"), "dock-stability", stability_, true);
  // The plots scroll too: six of them below the map need more height than a projector at
  // scale 2 (a 960 x 540 screen) has.
  auto* dPlots = dock(this, tr("Time plots"), "dock-plots", plots_, true);
  auto* dMet = dock(this, tr("Metrics (Table I)"), "dock-metrics", metrics_, false);
  addDockWidget(Qt::LeftDockWidgetArea, dExp);
  addDockWidget(Qt::LeftDockWidgetArea, dCtl);
  tabifyDockWidget(dCtl, dSim);
  dCtl->raise();
  addDockWidget(Qt::RightDockWidgetArea, dStab);
  addDockWidget(Qt::RightDockWidgetArea, dMet);
  addDockWidget(Qt::BottomDockWidgetArea, dPlots);
  study_ = new StudyDock(this);  // parameter studies, behind the time plots
  addDockWidget(Qt::BottomDockWidgetArea, study_);
  tabifyDockWidget(dPlots, study_);
  dPlots->raise();
  // Their sizes, and whether panels share a side or stack as tabs: arrangeDocks(), once
  // the toolbars and the status bar are there (main_window_view.cpp).

  // The status line's texts wrap onto more lines rather than being cut or running into the
  // run state; each is also its own tooltip. The status bar's temporary messages show in a
  // label of their own, in place of the validation text while they last: the bar itself
  // would paint them on one clipped line.
  const auto wrapping = [](const char* name) {
    auto* l = new WrappingLabel;
    l->setObjectName(name);
    l->setWordWrap(true);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // Never widening the window: the width is the bar's, the height what the text needs.
    l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    l->setMinimumWidth(1);
    return l;
  };
  validation_ = wrapping("validationMessage");
  statusMessage_ = wrapping("statusMessage");
  statusMessage_->hide();
  runState_ = new QLabel;
  runState_->setObjectName("runState");
  statusBar()->addPermanentWidget(validation_, 1);
  statusBar()->addPermanentWidget(statusMessage_, 1);
  statusBar()->addPermanentWidget(runState_);
  connect(statusBar(), &QStatusBar::messageChanged, this, [this](const QString& m) {
    statusMessage_->setText(m);
    statusMessage_->setToolTip(m);
    statusMessage_->setVisible(!m.isEmpty());
    validation_->setVisible(m.isEmpty());
  });

  connect(experiment_, &ExperimentPanel::presetChosen, this, &MainWindow::applyScenario);
  connect(experiment_, &ExperimentPanel::changed, this, &MainWindow::onSettingsEdited);
  connect(experiment_, &ExperimentPanel::loadRequested, this, &MainWindow::loadScenario);
  connect(experiment_, &ExperimentPanel::saveRequested, this, &MainWindow::saveScenarioAs);  // "Save…" asks
  connect(controller_, &ControllerPanel::changed, this, &MainWindow::onSettingsEdited);
  connect(simulator_, &SimulatorPanel::changed, this, &MainWindow::onSettingsEdited);
  connect(stability_, &StabilityPanel::alphaSuggested, controller_, &ControllerPanel::setAlpha);
  connect(stability_, &StabilityPanel::betaSuggested, controller_, &ControllerPanel::setBeta);
  connect(map_, &MapView::goalDragged, experiment_, &ExperimentPanel::setGoal);
}

void MainWindow::onSettingsEdited() {
  experiment_->markFileEdited();
  updateStability();
  if (!session_->active()) updatePreview();
  updateActions();
}

// (17a), (17b) and the admissible gains, recomputed on every keystroke: they cost nothing.
// A field that does not parse is NaN, so that the other condition is still shown.
void MainWindow::updateStability() {
  QStringList bad;
  const auto read = [&](const char* n) {
    const auto* f = controller_->field(n);
    if (f->valid() && f->value()) return *f->value();
    bad << f->error();
    return std::numeric_limits<double>::quiet_NaN();
  };
  const Weights w{read("q11"), read("q22"), read("q33"), read("r11"), read("r22")};
  const TerminalGains g{read("alpha"), read("beta")};
  stability_->evaluate(w, g, bad);
}

void MainWindow::updatePreview() {
  if (!experiment_->errors().isEmpty()) return;
  const Scenario s = currentScenario();
  const ScenarioPreview p = previewOf(s);
  map_->setGoal(p.goal);
  map_->setReferencePath(p.pathX, p.pathY);
  map_->setStart(s.start);
  if (session_->state() == RunSession::State::Idle) {
    // A new design choice shows its robots at the start before anything runs.
    const auto designs = designsOf(controller_->designChoice());
    const auto& traces = session_->traces().traces;
    bool same = std::size_t(session_->traces().lanes()) == designs.size();
    for (std::size_t i = 0; same && i < designs.size(); ++i) same = traces[i].design == designs[i];
    if (!same) {
      session_->reset(designs);
      prepareViews(designs);
    }
    map_->fitAll();
  }
}

void MainWindow::updateActions() {
  const QStringList errors = validationErrors();
  const bool canRun = errors.isEmpty();
  const RunSession::State st = session_->state();
  const bool active = session_->active();
  // A paused run resumes or steps with the panels' edits, so those must be valid too.
  runAct_->setEnabled(canRun && st != RunSession::State::Running);
  runAct_->setText(st == RunSession::State::Paused ? tr("Resume") : tr("Run"));
  pauseAct_->setEnabled(st == RunSession::State::Running);
  stepAct_->setEnabled(st == RunSession::State::Running || canRun);
  stopAct_->setEnabled(active);
  resetAct_->setEnabled(st != RunSession::State::Idle);
  exportCsvAct_->setEnabled(st == RunSession::State::Finished);
  exportPlotsAct_->setEnabled(st == RunSession::State::Finished);
  // While paused the controller's settings stay editable and apply from the next step; the
  // scenario and the simulator are the run's plant and reference, fixed until it ends.
  const bool paused = st == RunSession::State::Paused;
  experiment_->setEnabled(!active);
  experiment_->setToolTip(paused ? tr("The scenario, its reference, start and duration are the "
                                      "paused run's own: stop the run to change them.")
                                 : QString());
  controller_->setRunLock(!active ? RunLock::None : paused ? RunLock::Paused : RunLock::Running,
                          session_->laneCount());
  // On the robot the simulator's settings and the speed do not apply: it runs in real time.
  const bool robot = robot_->active();
  simulator_->setEnabled(!active && !robot);
  speed_->setEnabled(!robot);
  connectAct_->setEnabled(!active);
  disconnectAct_->setEnabled(robot);
  map_->setGoalEditable(!active);
  if (!canRun && (!active || paused)) {
    validation_->setText((paused ? tr("Resume disabled: %1") : tr("Run disabled: %1")).arg(errors.join("; ")));
    validation_->setStyleSheet("color: #b71c1c;");
  } else {
    const QString where = robot_->connected() ? tr(" on the robot") : QString();
    const QString what = active ? scenarioSummary(session_->scenario(0), session_->scenario(0))
                                : scenarioSummary(currentScenario(), base_);
    // F5 and Ctrl+Return work wherever the focus is; Space only outside a text field.
    validation_->setText(paused   ? tr("Paused %1%2: edits to the controller apply from the next step. "
                                       "F5 resumes, . steps, Esc stops.").arg(what, where)
                         : active ? tr("Running %1%2").arg(what, where)
                                  : tr("Ready: %1. F5 runs%2, Esc stops.").arg(what, where));
    validation_->setStyleSheet({});
  }
  validation_->setToolTip(validation_->text());
  updateRunState();
}

void MainWindow::updateRunState() {
  static const char* names[] = {"idle", "running", "paused", "finished"};
  runState_->setText(tr("%1  t = %2 s").arg(names[int(session_->state())]).arg(session_->displayTime(), 0, 'f', 1));
}

}  // namespace wmr::gui
