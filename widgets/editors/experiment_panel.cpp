#include "widgets/editors/experiment_panel.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <cmath>
#include <numbers>

#include "core/scenario/catalogue.hpp"
#include "widgets/common/row.hpp"
#include "widgets/editors/number_field.hpp"

namespace wmr::widgets {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
enum Preset { kForward, kParallel, kCustom };
}  // namespace

namespace {

// Every field here is a value of the scenario file: its range is core's (limits.hpp), so
// that the app never saves a file it then refuses to open.
NumberRule ruleFor(const QString& name) {
  if (name == "duration") return NumberRule::within(limits::kDuration, {});
  // Headings are typed in degrees: the file's limit in radians, scaled to what is shown.
  if (name.endsWith("Theta")) return NumberRule::within(limits::kAngle, {}, false, 1.0 / kDeg);
  if (name == "px" || name == "py") return NumberRule::within(limits::kAngle, {});
  if (name == "wx" || name == "wy") return NumberRule::within(limits::kFrequency, {});
  return NumberRule::within(limits::kPosition, {});
}

}  // namespace

NumberField* ExperimentPanel::add(const QString& name, const QString& help) {
  auto* f = new NumberField(name, ruleFor(name));
  f->setHelp(help);
  fields_[name] = f;
  connect(f, &NumberField::edited, this, &ExperimentPanel::onEdited);
  return f;
}

ExperimentPanel::ExperimentPanel(QWidget* parent) : QWidget(parent) {
  auto* top = new QVBoxLayout(this);
  auto* taskForm = new QFormLayout;
  task_ = new QComboBox;
  task_->setObjectName("task");
  task_->addItem(tr("Point stabilization (parking)"));
  task_->addItem(tr("Trajectory tracking"));
  task_->setToolTip(tr("Point stabilization: a fixed reference x_r with u_r = 0.\n"
                       "Trajectory tracking: a moving reference robot (2). Picking a task "
                       "loads the paper's experiment with its parameters (section IV)."));
  taskForm->addRow(tr("Task"), task_);
  top->addLayout(taskForm);

  pages_ = new QStackedWidget;
  auto* park = new QGroupBox(tr("Goal pose x_r (m, m, deg)"));
  auto* parkForm = new QFormLayout(park);
  parking_ = new QComboBox;
  parking_->setObjectName("parkingPreset");
  parking_->addItem(tr("Forward (2, 2, theta_r)"));
  parking_->addItem(tr("Parallel (0, 2, theta_r)"));
  parking_->addItem(tr("Custom goal"));
  parking_->setToolTip(tr("The paper's parking experiments (Table I) start at (0, 0, 0)."));
  thetaR_ = new QComboBox;
  for (QComboBox* c : {task_, parking_}) {
    c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    c->setMinimumContentsLength(12);
  }
  thetaR_->setObjectName("thetaR");
  for (const char* t : {"0", "pi/2", "pi", "3pi/2"}) thetaR_->addItem(t);
  thetaR_->setToolTip(tr("theta_r of the parking goal; Table I prints 3pi/2 as -pi/2."));
  parkForm->addRow(tr("Preset"), row({parking_, thetaR_}));
  const QString goalHelp = tr("Goal pose x_r = (x_r, y_r, theta_r) of point stabilization; "
                              "drag the goal on the map (Shift+drag turns it).");
  parkForm->addRow(tr("x, y, theta"),
                   row({add("goalX", goalHelp), add("goalY", goalHelp),
                        add("goalTheta", goalHelp)}));
  pages_->addWidget(park);

  auto* track = new QGroupBox(tr("Reference trajectory (2)"));
  auto* trackForm = new QFormLayout(track);
  trajectory_ = new QComboBox;
  trajectory_->setObjectName("trajectory");
  trajectory_->addItem(tr("Circle (19)"));
  trajectory_->addItem(tr("Figure eight (20)"));
  trajectory_->addItem(tr("General sinusoid"));
  trajectory_->setToolTip(tr("Circle (19) and eight (20) load the paper's tracking experiment; "
                             "a general sinusoid keeps the settings and uses the parameters "
                             "below."));
  trackForm->addRow(tr("Path"), trajectory_);
  const QString sHelp = tr("x_r = cx + ax sin(wx t + px), y_r = cy + ay cos(wy t + py): "
                           "circle (19) and eight (20) are two choices of these parameters.");
  trackForm->addRow(tr("cx, ax, wx, px"), row({add("cx", sHelp), add("ax", sHelp),
                                              add("wx", sHelp), add("px", sHelp)}));
  trackForm->addRow(tr("cy, ay, wy, py"), row({add("cy", sHelp), add("ay", sHelp),
                                              add("wy", sHelp), add("py", sHelp)}));
  pages_->addWidget(track);
  top->addWidget(pages_);
  // The stack is as tall as the page shown, not as its tallest page: the parking page
  // leaves no gap on a short screen.
  connect(pages_, &QStackedWidget::currentChanged, this, [this](int shown) {
    for (int i = 0; i < pages_->count(); ++i)
      pages_->widget(i)->setSizePolicy(QSizePolicy::Preferred,
                                       i == shown ? QSizePolicy::Preferred : QSizePolicy::Ignored);
  });

  auto* run = new QGroupBox(tr("Run (start pose in m, m, deg)"));
  auto* runForm = new QFormLayout(run);
  const QString startHelp = tr("Start pose of the robot (1) at t = 0.");
  runForm->addRow(tr("start x, y, theta"),
                  row({add("startX", startHelp), add("startY", startHelp),
                       add("startTheta", startHelp)}));
  runForm->addRow(tr("duration (s)"),
                  add("duration", tr("Simulated time of the run; Table I reports the "
                                           "error after 30 s.")));
  auto* load = new QPushButton(tr("Load…"));
  auto* save = new QPushButton(tr("Save…"));
  runForm->addRow(tr("scenario file"), row({load, save}));
  top->addWidget(run);

  load->setToolTip(tr("Load a scenario file (docs/scenario-format.md)."));
  save->setToolTip(tr("Save the experiment and the controller settings as a scenario file."));
  fileLabel_ = new QLabel;
  fileLabel_->setObjectName("fileMessage");
  fileLabel_->setWordWrap(true);
  top->addWidget(fileLabel_);
  errorLabel_ = new QLabel;
  errorLabel_->setObjectName("experimentErrors");
  errorLabel_->setWordWrap(true);
  errorLabel_->setStyleSheet("color: #b71c1c;");
  top->addWidget(errorLabel_);
  top->addStretch(1);

  connect(load, &QPushButton::clicked, this, &ExperimentPanel::loadRequested);
  connect(save, &QPushButton::clicked, this, &ExperimentPanel::saveRequested);
  connect(task_, &QComboBox::activated, this, &ExperimentPanel::emitPreset);
  connect(parking_, &QComboBox::activated, this, &ExperimentPanel::emitPreset);
  connect(thetaR_, &QComboBox::activated, this, &ExperimentPanel::emitPreset);
  connect(trajectory_, &QComboBox::activated, this, &ExperimentPanel::emitPreset);
  for (const char* g : {"goalX", "goalY", "goalTheta"})
    connect(field(g), &NumberField::edited, this, &ExperimentPanel::onGoalEdited);
  // Both pages filled: the tracking page with the circle, the parking page shown.
  setScenario(paperTracking(ReferenceKind::Circle));
  setScenario(paperParking(true, 90));
}

NumberField* ExperimentPanel::field(const QString& name) const {
  const auto it = fields_.find(name);
  return it == fields_.end() ? nullptr : it->second;
}

bool ExperimentPanel::tracking() const { return task_->currentIndex() == 1; }

void ExperimentPanel::emitPreset() {
  if (tracking()) {
    pages_->setCurrentIndex(1);
    if (trajectory_->currentIndex() == 2) {
      onEdited();
      return;
    }
    emit presetChosen(paperTracking(trajectory_->currentIndex() == 0 ? ReferenceKind::Circle
                                                                     : ReferenceKind::Eight));
    return;
  }
  pages_->setCurrentIndex(0);
  if (parking_->currentIndex() == kCustom) {
    onEdited();
    return;
  }
  emit presetChosen(paperParking(parking_->currentIndex() == kForward, thetaR_->currentIndex() * 90));
}

void ExperimentPanel::setScenario(const Scenario& s) {
  loading_ = true;
  const bool trk = s.reference.kind != ReferenceKind::Parking;
  task_->setCurrentIndex(trk ? 1 : 0);
  pages_->setCurrentIndex(trk ? 1 : 0);
  // Each task's page keeps what it had while the other task's scenario is shown, so that
  // switching the task back finds its last preset again.
  if (trk) {
    trajectory_->setCurrentIndex(s.reference.kind == ReferenceKind::Eight      ? 1
                                 : s.reference.kind == ReferenceKind::Sinusoid ? 2
                                                                               : 0);
    const SinusoidParams& p = s.reference.sinusoid;
    const std::pair<const char*, double> sin[] = {{"cx", p.cx}, {"ax", p.ax}, {"wx", p.wx},
                                                  {"px", p.px}, {"cy", p.cy}, {"ay", p.ay},
                                                  {"wy", p.wy}, {"py", p.py}};
    for (const auto& [name, v] : sin) field(name)->setValue(v);
  } else {
    setParkingGoal(s.reference.goal);
  }
  field("startX")->setValue(s.start.x);
  field("startY")->setValue(s.start.y);
  field("startTheta")->setValue(s.start.theta / kDeg);
  field("duration")->setValue(s.duration);
  loading_ = false;
  onEdited();
}

void ExperimentPanel::setParkingGoal(const Pose& g) {
  field("goalX")->setValue(g.x);
  field("goalY")->setValue(g.y);
  field("goalTheta")->setValue(g.theta / kDeg);
  // A goal that is one of the paper's (2, 2, k pi/2) or (0, 2, k pi/2) selects its preset.
  const double k = g.theta / (std::numbers::pi / 2);
  const bool quarter = std::abs(k - std::round(k)) < 1e-9 && std::round(k) >= 0 && std::round(k) <= 3;
  int preset = kCustom;
  if (quarter && g.y == 2.0 && (g.x == 2.0 || g.x == 0.0)) preset = g.x == 2.0 ? kForward : kParallel;
  parking_->setCurrentIndex(preset);
  if (quarter) thetaR_->setCurrentIndex(int(std::round(k)));
  thetaR_->setEnabled(preset != kCustom);
}

void ExperimentPanel::applyTo(Scenario& s) const {
  const auto set = [this](const char* name, double& target, double scale = 1.0) {
    if (auto v = field(name)->value()) target = *v * scale;
  };
  if (tracking()) {
    static const ReferenceKind kinds[] = {ReferenceKind::Circle, ReferenceKind::Eight,
                                          ReferenceKind::Sinusoid};
    s.reference.kind = kinds[trajectory_->currentIndex()];
    SinusoidParams& p = s.reference.sinusoid;
    set("cx", p.cx), set("ax", p.ax), set("wx", p.wx), set("px", p.px);
    set("cy", p.cy), set("ay", p.ay), set("wy", p.wy), set("py", p.py);
  } else {
    s.reference.kind = ReferenceKind::Parking;
    set("goalX", s.reference.goal.x);
    set("goalY", s.reference.goal.y);
    set("goalTheta", s.reference.goal.theta, kDeg);
  }
  set("startX", s.start.x);
  set("startY", s.start.y);
  set("startTheta", s.start.theta, kDeg);
  set("duration", s.duration);
}

QStringList ExperimentPanel::errors() const {
  QStringList out;
  const QStringList common = {"startX", "startY", "startTheta", "duration"};
  const QStringList page = tracking()
      ? QStringList{"cx", "ax", "wx", "px", "cy", "ay", "wy", "py"}
      : QStringList{"goalX", "goalY", "goalTheta"};
  for (const QString& n : page + common)
    if (!field(n)->valid()) out << field(n)->error();
  return out;
}

void ExperimentPanel::setGoal(const Pose& goal) {
  loading_ = true;
  field("goalX")->setValue(std::round(goal.x * 1000.0) / 1000.0);
  field("goalY")->setValue(std::round(goal.y * 1000.0) / 1000.0);
  field("goalTheta")->setValue(std::round(goal.theta / kDeg * 10.0) / 10.0);
  loading_ = false;
  onGoalEdited();
}

// The heading of a paper's goal is chosen only with one of the paper's goals.
void ExperimentPanel::refreshEnabled() { thetaR_->setEnabled(parking_->currentIndex() != kCustom); }

void ExperimentPanel::onGoalEdited() {
  if (loading_) return;
  parking_->setCurrentIndex(kCustom);
  thetaR_->setEnabled(false);
  onEdited();
}

void ExperimentPanel::onEdited() {
  if (loading_) return;
  errorLabel_->setText(errors().join('\n'));
  emit changed();
}

void ExperimentPanel::setFileMessage(const QString& text, bool error) {
  fileMessage_ = text;
  fileError_ = error;
  fileEdited_ = false;
  fileLabel_->setText(text);
  fileLabel_->setStyleSheet(error ? "color: #b71c1c;" : "color: #1b5e20;");
}

QString ExperimentPanel::fileMessage() const { return fileLabel_->text(); }

void ExperimentPanel::markFileEdited() {
  if (fileEdited_ || fileError_ || fileMessage_.isEmpty()) return;
  fileEdited_ = true;
  fileLabel_->setText(tr("%1, edited since").arg(fileMessage_));
  fileLabel_->setStyleSheet({});
}

}  // namespace wmr::widgets
