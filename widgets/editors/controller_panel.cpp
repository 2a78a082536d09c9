#include "widgets/editors/controller_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

#include "core/settings/parameter.hpp"
#include "core/settings/run_settings.hpp"
#include "widgets/common/row.hpp"
#include "widgets/editors/number_field.hpp"

namespace wmr::widgets {

namespace {
// The equation a parameter's field belongs to, named in its errors.
QString whyOf(const settings::Parameter& p) {
  if (p.section == settings::Section::Bounds) return ControllerPanel::tr("input bounds (21)");
  if (p.name == "dt" || p.name == "N") return ControllerPanel::tr("T = N dt of (7)");
  if (p.name == "alpha" || p.name == "beta") return ControllerPanel::tr("gain of (15)");
  if (p.conditions) return ControllerPanel::tr("Q, R positive definite (13)");
  return {};
}

QString text(std::string_view v) { return QString::fromUtf8(v.data(), int(v.size())); }

}  // namespace

NumberField* ControllerPanel::parameter(const char* name) { return parameter(settings::parameter(name)); }

// A parameter's field is the table's row: its name, range, whole numbers or not, and help.
NumberField* ControllerPanel::parameter(const settings::Parameter& p, double shown, const QString& unit) {
  const QString name = text(p.name);
  auto* f = new NumberField(name, NumberRule::within(p.range, whyOf(p), p.integer, shown));
  const limits::Range r{p.range.lo * shown, p.range.hi * shown, p.range.loOpen};
  const QString shownUnit = unit.isEmpty() ? text(p.unit) : unit;
  f->setHelp(text(p.help) + "; " + tr("in %1").arg(QString::fromStdString(r.text())) +
             (shownUnit.isEmpty() ? QString() : " " + shownUnit) + ".");
  fields_[name] = f;
  inOrder_.push_back(f);
  parameters_.push_back({&p, f, shown});
  connect(f, &NumberField::edited, this, &ControllerPanel::onEdited);
  return f;
}

ControllerPanel::ControllerPanel(QWidget* parent) : QWidget(parent) {
  auto* top = new QVBoxLayout(this);

  design_ = new QComboBox;
  design_->setObjectName("design");
  design_->addItem(tr("Compare equality and region"), DesignChoice::Compare.key());
  // The designs' words are core's, so that a registered design is listed as it registered.
  for (const TerminalDesign d : terminalDesigns())
    design_->addItem(QString::fromStdString(info(d).label), DesignChoice::of(d).key());
  design_->setToolTip(tr("Terminal ingredient of the optimal control problem (7).\n"
                         "Equality: x_e(t+T) = 0, (8)-(9). Region: terminal cost (12) and "
                         "terminal region (18), (10).\nCompare runs the two stabilizing "
                         "designs side by side, each on its own identical simulator."));
  design_->setProperty("help", design_->toolTip());  // setRunLock() adds to it
  design_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  design_->setMinimumContentsLength(16);
  connect(design_, &QComboBox::currentIndexChanged, this, &ControllerPanel::onEdited);
  auto* designForm = new QFormLayout;
  designForm->addRow(tr("Design"), design_);
  top->addLayout(designForm);

  auto* hz = new QGroupBox(tr("Horizon (7)"));
  auto* hzForm = new QFormLayout(hz);
  horizon_ = new QLabel;
  horizon_->setObjectName("horizonLabel");
  horizon_->setToolTip(tr("Prediction horizon T = N dt of the cost (7); \"?\" until dt and N are valid."));
  // A fixed width for the longest horizon the limits allow, so that the fields beside it
  // never move under the cursor when the text changes.
  horizon_->setFixedWidth(horizon_->fontMetrics().horizontalAdvance(QStringLiteral("T = 20000.00 s")) + 4);
  hzForm->addRow(tr("dt (s)"),
                 row({parameter("dt"), new QLabel(tr("N")), parameter("N"), horizon_}));
  top->addWidget(hz);

  auto* wt = new QGroupBox(tr("Weights (13)"));
  auto* wtForm = new QFormLayout(wt);
  wtForm->addRow(tr("Q = diag"), row({parameter("q11"), parameter("q22"), parameter("q33")}));
  wtForm->addRow(tr("R = diag"), row({parameter("r11"), parameter("r22")}));
  wtForm->addRow(tr("alpha, beta"), row({parameter("alpha"), parameter("beta")}));
  // alpha and beta never enter the optimisation: the terminal cost (12) is 1/2 x_e(T)' x_e(T).
  wt->setToolTip(tr("Q and R (13) weigh the stage cost (7). alpha and beta are the gains of the "
                    "terminal controller (15), which certifies (16) through (17a), (17b); "
                    "they never enter the optimisation."));
  top->addWidget(wt);

  auto* bd = new QGroupBox(tr("Input bounds (21): min, max"));
  auto* bdForm = new QFormLayout(bd);
  bdForm->addRow(tr("v (m/s)"), row({parameter("v_min"), parameter("v_max")}));
  bdForm->addRow(tr("omega (rad/s)"), row({parameter("omega_min"), parameter("omega_max")}));
  top->addWidget(bd);

  // Every other parameter of the controller or the bounds in the table gets its field here,
  // without an edit to this panel: a registered weight under "More parameters", a terminal
  // design's own in a group of that design's, shown while the design is chosen.
  std::map<int, QGroupBox*> groups;  // by the design's index; -1 for "More parameters"
  for (const settings::Parameter& p : settings::parameters()) {
    const bool panels = p.section == settings::Section::Controller || p.section == settings::Section::Bounds;
    if (!panels || field(text(p.name))) continue;
    const int key = p.design ? p.design->index() : -1;
    QGroupBox*& group = groups[key];
    if (!group) {
      group = new QGroupBox(p.design ? QString::fromStdString(info(*p.design).label) : tr("More parameters"));
      group->setObjectName(p.design ? "designParameters-" + text(toString(*p.design)) : QStringLiteral("moreParameters"));
      new QFormLayout(group);
      top->addWidget(group);
      if (p.design) designGroups_.emplace_back(*p.design, group);
    }
    static_cast<QFormLayout*>(group->layout())->addRow(QString::fromStdString(p.axisLabel()), parameter(p));
  }

  top->addWidget(solverGroup());

  runNote_ = new QLabel;
  runNote_->setObjectName("pausedNote");
  runNote_->setWordWrap(true);
  runNote_->setVisible(false);
  top->insertWidget(0, runNote_);

  errorLabel_ = new QLabel;
  errorLabel_->setObjectName("controllerErrors");
  errorLabel_->setWordWrap(true);
  errorLabel_->setStyleSheet("color: #b71c1c;");
  top->addWidget(errorLabel_);
  top->addStretch(1);

  Scenario defaults;
  setScenario(defaults);
  setSolverOptions(SolverSettings{});
}

NumberField* ControllerPanel::field(const QString& name) const {
  const auto it = fields_.find(name);
  return it == fields_.end() ? nullptr : it->second;
}

void ControllerPanel::setScenario(const Scenario& s) {
  loading_ = true;
  RunSettings settings;
  settings.scenario = s;
  for (const auto& [p, f, shown] : parameters_)
    if (p->section != settings::Section::Solver) f->setValue(p->value(settings) * shown);
  loading_ = false;
  onEdited();
}

void ControllerPanel::applyTo(Scenario& s) const {
  RunSettings settings;
  settings.scenario = std::move(s);
  settings.scenario.design = designChoice().designs().front();
  for (const auto& [p, f, shown] : parameters_)
    if (p->section != settings::Section::Solver && inEffect(*p))
      if (auto v = f->value()) p->assign(settings, *v / shown);  // the field checked it against p's range
  s = std::move(settings.scenario);
}

// A design's own parameter is in effect while one of the chosen lanes runs that design.
bool ControllerPanel::inEffect(const settings::Parameter& p) const {
  if (!p.design) return true;
  const auto designs = designChoice().designs();
  return std::find(designs.begin(), designs.end(), *p.design) != designs.end();
}

DesignChoice ControllerPanel::designChoice() const { return DesignChoice::fromKey(design_->currentData().toInt()); }

void ControllerPanel::setDesignChoice(DesignChoice c) { design_->setCurrentIndex(design_->findData(c.key())); }

void ControllerPanel::setAlpha(double a) {
  field("alpha")->setValue(a);
  onEdited();
}

void ControllerPanel::setBeta(double b) {
  field("beta")->setValue(b);
  onEdited();
}

// Checks that involve two fields: an empty box (21) or one without 0 leaves the
// optimizer no feasible stop.
void ControllerPanel::crossCheck() {
  for (const auto& [lo, hi] : {std::pair{"v_min", "v_max"}, std::pair{"omega_min", "omega_max"}}) {
    NumberField* a = field(lo);
    NumberField* b = field(hi);
    a->setExtraError({});
    b->setExtraError({});
    if (!a->value() || !b->value()) continue;
    if (*a->value() > 0.0) a->setExtraError(tr("must be <= 0 so that the robot can stop (21)"));
    if (*b->value() < 0.0) b->setExtraError(tr("must be >= 0 so that the robot can stop (21)"));
    if (*a->value() >= *b->value()) b->setExtraError(tr("must exceed %1 (21)").arg(lo));
  }
}

void ControllerPanel::onEdited() {
  if (loading_) return;
  const auto designs = designChoice().designs();
  for (const auto& [design, group] : designGroups_)
    group->setVisible(std::find(designs.begin(), designs.end(), design) != designs.end());
  crossCheck();
  const auto dt = field("dt")->value();
  const auto n = field("N")->value();
  horizon_->setText(dt && n ? tr("T = %1 s").arg(*dt * *n, 0, 'f', 2) : tr("T = ?"));
  errorLabel_->setText(errors().join('\n'));
  emit changed();
}

void ControllerPanel::setRunLock(RunLock lock, int lanes) {
  if (lock == lock_ && lanes == lockedLanes_) return;  // called on every frame of a run
  lock_ = lock;
  lockedLanes_ = lanes;
  const bool paused = lock == RunLock::Paused;
  setEnabled(lock != RunLock::Running);
  const QString fixed =
      tr("Fixed until the run ends: the run's rows are at t = k dt, and the plant was made "
         "with the input bounds (21). Stop the run to change it.");
  for (const char* n : {"dt", "v_min", "v_max", "omega_min", "omega_max"}) {
    field(n)->setEnabled(!paused);
    field(n)->setLockNote(paused ? fixed : QString());
  }
  const bool compare = lanes > 1;
  design_->setEnabled(!(paused && compare));
  const QString designHelp = design_->property("help").toString();
  design_->setToolTip(paused && compare
                          ? designHelp + "\n\n" + tr("A compare run keeps its two designs until it ends: stop it to choose one.")
                          : designHelp);
  runNote_->setVisible(paused);
  runNote_->setText(
      tr("Paused: the design, N, the weights, the gains and the solver apply from the next step "
         "(a new controller). dt and the input bounds wait for the next run.%1")
          .arg(compare ? tr(" A compare run keeps its two designs.") : QString()));
}

QString ControllerPanel::pausedDesignError() const {
  if (lock_ != RunLock::Paused || lockedLanes_ > 1 || designChoice() != DesignChoice::Compare) return {};
  return tr("design: a paused run of one design cannot become a compare run; stop it to compare");
}

QStringList ControllerPanel::errors() const {
  QStringList out;
  for (const NumberField* f : inOrder_) {
    const auto bound = std::find_if(parameters_.begin(), parameters_.end(), [f](const Bound& b) { return b.field == f; });
    if (!f->valid() && (bound == parameters_.end() || inEffect(*bound->row))) out << f->error();
  }
  return out;
}

}  // namespace wmr::widgets
