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

#include "core/settings/parameter.hpp"
#include "core/settings/run_settings.hpp"
#include "widgets/common/row.hpp"
#include "widgets/editors/number_field.hpp"

namespace wmr::widgets {

std::vector<TerminalDesign> designsOf(DesignChoice c) {
  switch (c) {
    case DesignChoice::Compare: return {TerminalDesign::Equality, TerminalDesign::Region};
    case DesignChoice::Equality: return {TerminalDesign::Equality};
    case DesignChoice::Region: return {TerminalDesign::Region};
    case DesignChoice::None: return {TerminalDesign::None};
  }
  return {TerminalDesign::Equality};
}

namespace {
enum RuleKind { kPositive, kNonNegative, kAny, kCount };

// The solver's fields take their ranges from core's limits too, so that everything the panel
// accepts can be saved and loaded again (the parameters' fields from the table, parameter()).
std::optional<NumberRule> limitOf(const QString& name, const QString& why) {
  if (name == "timeLimitMs") return NumberRule::within(limits::kTimeLimit, why, false, 1000.0);
  if (name == "tolerance") return NumberRule::within(limits::kTolerance, why);
  if (name == "maxIterations") return NumberRule::within(limits::kIterations, why, true);
  return std::nullopt;
}

// The equation a parameter's field belongs to, named in its errors.
QString whyOf(const settings::Parameter& p) {
  if (p.section == settings::Section::Bounds) return ControllerPanel::tr("input bounds (21)");
  if (p.name == "dt" || p.name == "N") return ControllerPanel::tr("T = N dt of (7)");
  if (p.name == "alpha" || p.name == "beta") return ControllerPanel::tr("gain of (15)");
  if (p.conditions) return ControllerPanel::tr("Q, R positive definite (13)");
  return {};
}

QString text(std::string_view v) { return QString::fromUtf8(v.data(), int(v.size())); }

NumberRule ruleOf(int kind, const QString& why) {
  switch (kind) {
    case kPositive: return NumberRule::positive(why);
    case kNonNegative: return NumberRule::nonNegative(why);
    case kCount: return NumberRule::integerAtLeast(1, why);
    default: return NumberRule::any();
  }
}
}  // namespace

NumberField* ControllerPanel::add(const QString& name, int ruleKind, const QString& help) {
  auto* f = new NumberField(name, limitOf(name, {}).value_or(ruleOf(ruleKind, {})));
  f->setHelp(help);
  fields_[name] = f;
  inOrder_.push_back(f);
  connect(f, &NumberField::edited, this, &ControllerPanel::onEdited);
  return f;
}

NumberField* ControllerPanel::parameter(const char* name) { return parameter(settings::parameter(name)); }

// A parameter's field is the table's row: its name, range, whole numbers or not, and help.
NumberField* ControllerPanel::parameter(const settings::Parameter& p) {
  const QString name = text(p.name);
  auto* f = new NumberField(name, NumberRule::within(p.range, whyOf(p), p.integer));
  f->setHelp(text(p.help) + "; " + tr("in %1").arg(QString::fromStdString(p.range.text())) +
             (p.unit.empty() ? QString() : " " + text(p.unit)) + ".");
  fields_[name] = f;
  inOrder_.push_back(f);
  parameters_.emplace_back(&p, f);
  connect(f, &NumberField::edited, this, &ControllerPanel::onEdited);
  return f;
}

ControllerPanel::ControllerPanel(QWidget* parent) : QWidget(parent) {
  auto* top = new QVBoxLayout(this);

  design_ = new QComboBox;
  design_->setObjectName("design");
  design_->addItem(tr("Compare equality and region"), int(DesignChoice::Compare));
  design_->addItem(tr("Terminal equality (8)-(9)"), int(DesignChoice::Equality));
  design_->addItem(tr("Terminal region + terminal cost (10), (12), (18)"),
                   int(DesignChoice::Region));
  design_->addItem(tr("No terminal ingredient (baseline)"), int(DesignChoice::None));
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

  // Every other parameter of the controller or the bounds in the table (a registered one: a
  // terminal design's, a new weight) gets its field here, without an edit to this panel.
  QGroupBox* more = nullptr;
  QFormLayout* moreForm = nullptr;
  for (const settings::Parameter& p : settings::parameters()) {
    const bool panels = p.section == settings::Section::Controller || p.section == settings::Section::Bounds;
    if (!panels || field(text(p.name))) continue;
    if (!more) {
      more = new QGroupBox(tr("More parameters"));
      more->setObjectName("moreParameters");
      moreForm = new QFormLayout(more);
    }
    moreForm->addRow(QString::fromStdString(p.axisLabel()), parameter(p));
  }
  if (more) top->addWidget(more);

  auto* sv = new QGroupBox(tr("Solver"));
  auto* svForm = new QFormLayout(sv);
  solver_ = new QComboBox;
  solver_->setObjectName("solver");
  // The names are core's (kSolverNames); the words are the panel's.
  for (const auto& [kind, name] : kSolverNames)
    solver_->addItem(kind == SolverKind::Ipopt ? tr("Ipopt (the reference)") : tr("Riccati interior point (structured)"),
                     QString::fromUtf8(name.data(), int(name.size())));
  solver_->setToolTip(
      tr("Ipopt: the general NLP solver, with the app's own KKT solve (the reference).\n"
         "Riccati: the interior point method that knows the stage structure of (7); each Newton "
         "step is one backward Riccati recursion over the N stages, a few per cent of Ipopt's "
         "time per step and fewer failed steps: the default (docs/performance.md). The KKT "
         "choice and an Ipopt options file apply to Ipopt only."));
  connect(solver_, &QComboBox::currentIndexChanged, this, [this] {
    updateSolverFields();
    onEdited();
  });
  svForm->addRow(tr("solver"), solver_);
  rti_ = new QCheckBox(tr("real-time iteration (RTI)"));
  rti_->setObjectName("rti");
  rti_->setToolTip(
      tr("Riccati only. Diehl's real-time iteration: instead of solving (7) to the tolerance at "
         "every sample, take one Newton step from the shifted plan. The step is prepared right "
         "after the previous control (derivatives and the Riccati factorisation at the "
         "predicted state); the measurement then costs only a forward sweep. A bounded, small "
         "time per step, for a plan that is not converged: it converges over the samples while "
         "the robot moves. The first step, and the one after a failure, are converged "
         "solves."));
  connect(rti_, &QCheckBox::toggled, this, &ControllerPanel::onEdited);
  svForm->addRow(QString(), rti_);
  svForm->addRow(tr("tolerance"),
                 row({add("tolerance", kPositive,
                          tr("Ipopt's convergence tolerance `tol` for the NLP of (7).")),
                      new QLabel(tr("max iter")),
                      add("maxIterations", kCount, tr("Ipopt's iteration limit `max_iter` per solve."))}));
  linearSolver_ = new QComboBox;
  linearSolver_->setObjectName("linearSolver");
  linearSolver_->addItem(tr("LDL'"), QStringLiteral("ldl"));
  linearSolver_->addItem(tr("MUMPS"), QStringLiteral("mumps"));
  linearSolver_->setToolTip(
      tr("The linear solver of Ipopt's KKT systems. LDL' (the default) orders the multiplier of each "
         "constraint after the states and controls it couples, keeps the analysis between "
         "solves and is two to four times as fast; MUMPS is Debian's general sparse solver. Both "
         "give the same steps (docs/performance.md)."));
  connect(linearSolver_, &QComboBox::currentIndexChanged, this, &ControllerPanel::onEdited);
  svForm->addRow(tr("limit (ms)"),
                 row({add("timeLimitMs", kNonNegative,
                          tr("Wall-clock limit per solve, checked at every iteration; a solve "
                             "cut short falls back to the previous plan. 0 (the default): none on "
                             "the simulator, so that a run gives the same control on every "
                             "machine; 80 % of dt on a robot. A limit set here applies to every "
                             "run, and its results then depend on the machine.")),
                      new QLabel(tr("KKT")), linearSolver_}));
  ipoptOptionsFile_ = new QLineEdit;
  ipoptOptionsFile_->setObjectName("ipoptOptionsFile");
  // Empty means no file of the user's: only the app's own Ipopt options apply.
  ipoptOptionsFile_->setPlaceholderText(tr("none (the app's own options)"));
  ipoptOptionsFile_->setClearButtonEnabled(true);
  ipoptOptionsFile_->setToolTip(
      tr("An Ipopt options file, one \"name value\" pair per line ('#' starts a comment), "
         "applied over the app's own options. Unknown options and refused values are "
         "reported with their line before a run starts. An ipopt.opt in the working "
         "directory is never read."));
  connect(ipoptOptionsFile_, &QLineEdit::textChanged, this, &ControllerPanel::onEdited);
  auto* browse = new QToolButton;
  ipoptBrowse_ = browse;
  browse->setObjectName("ipoptOptionsBrowse");
  browse->setText(QStringLiteral("…"));
  browse->setToolTip(tr("Choose an Ipopt options file"));
  connect(browse, &QToolButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Ipopt options file"),
                                                   ipoptOptionsFile_->text(),
                                                   tr("Ipopt options (*.opt);;All files (*)"));
    if (!f.isEmpty()) ipoptOptionsFile_->setText(f);
  });
  svForm->addRow(tr("options file"), row({ipoptOptionsFile_, browse}));
  top->addWidget(sv);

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

// Ipopt's own settings wait, greyed, while the structured solver is chosen; the real-time
// iteration is the structured solver's alone, so Ipopt unticks it: a greyed tick would read
// as in effect.
void ControllerPanel::updateSolverFields() {
  const bool ipopt = solver_->currentData().toString() == QStringLiteral("ipopt");
  linearSolver_->setEnabled(ipopt);
  if (ipopt) rti_->setChecked(false);
  rti_->setEnabled(!ipopt);
  ipoptOptionsFile_->setEnabled(ipopt);
  if (ipoptBrowse_) ipoptBrowse_->setEnabled(ipopt);
}

NumberField* ControllerPanel::field(const QString& name) const {
  const auto it = fields_.find(name);
  return it == fields_.end() ? nullptr : it->second;
}

void ControllerPanel::setScenario(const Scenario& s) {
  loading_ = true;
  RunSettings settings;
  settings.scenario = s;
  for (const auto& [p, f] : parameters_) f->setValue(p->value(settings));
  loading_ = false;
  onEdited();
}

void ControllerPanel::setSolverOptions(const SolverSettings& o) {
  loading_ = true;
  field("tolerance")->setValue(o.tolerance);
  field("maxIterations")->setValue(o.maxIterations);
  field("timeLimitMs")->setValue(o.timeLimit * 1000.0);
  const int solver = linearSolver_->findData(QString::fromStdString(o.ipopt.linearSolver));
  linearSolver_->setCurrentIndex(solver < 0 ? 0 : solver);
  const std::string_view name = toString(o.solver);
  const int method = solver_->findData(QString::fromUtf8(name.data(), int(name.size())));
  solver_->setCurrentIndex(method < 0 ? 0 : method);
  rti_->setChecked(o.riccati.realTimeIteration);
  updateSolverFields();
  ipoptOptionsFile_->setText(QString::fromStdString(o.ipopt.optionsFile));
  loading_ = false;
  onEdited();
}

void ControllerPanel::applyTo(Scenario& s) const {
  RunSettings settings;
  settings.scenario = std::move(s);
  for (const auto& [p, f] : parameters_)
    if (auto v = f->value()) p->assign(settings, *v);  // the field checked it against p's range
  s = std::move(settings.scenario);
  const auto designs = designsOf(designChoice());
  s.design = designs.front();
}

void ControllerPanel::applyTo(SolverSettings& o) const {
  if (auto v = field("tolerance")->value()) o.tolerance = *v;
  if (auto v = field("maxIterations")->value()) o.maxIterations = int(*v);
  if (auto v = field("timeLimitMs")->value()) o.timeLimit = *v / 1000.0;
  o.ipopt.linearSolver = linearSolver_->currentData().toString().toStdString();
  o.solver = solverKind(solver_->currentData().toString().toStdString()).value_or(SolverKind::Riccati);
  o.riccati.realTimeIteration = o.solver == SolverKind::Riccati && rti_->isChecked();
  o.ipopt.optionsFile = ipoptOptionsFile_->text().trimmed().toStdString();
}

DesignChoice ControllerPanel::designChoice() const {
  return DesignChoice(design_->currentData().toInt());
}

void ControllerPanel::setDesignChoice(DesignChoice c) {
  design_->setCurrentIndex(design_->findData(int(c)));
}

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
  for (const NumberField* f : inOrder_)
    if (!f->valid()) out << f->error();
  return out;
}

}  // namespace wmr::widgets
