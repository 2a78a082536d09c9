// The Controller panel's solver group: the solver, the real-time iteration, the tolerance,
// the limits per solve, and Ipopt's own KKT choice and options file.
#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QToolButton>

#include "widgets/common/row.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/number_field.hpp"

namespace wmr::widgets {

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

QGroupBox* ControllerPanel::solverGroup() {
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
  return sv;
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

void ControllerPanel::applyTo(SolverSettings& o) const {
  if (auto v = field("tolerance")->value()) o.tolerance = *v;
  if (auto v = field("maxIterations")->value()) o.maxIterations = int(*v);
  if (auto v = field("timeLimitMs")->value()) o.timeLimit = *v / 1000.0;
  o.ipopt.linearSolver = linearSolver_->currentData().toString().toStdString();
  o.solver = solverKind(solver_->currentData().toString().toStdString()).value_or(SolverKind::Riccati);
  o.riccati.realTimeIteration = o.solver == SolverKind::Riccati && rti_->isChecked();
  o.ipopt.optionsFile = ipoptOptionsFile_->text().trimmed().toStdString();
}

}  // namespace wmr::widgets
