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

#include "core/settings/parameter.hpp"
#include "core/settings/run_settings.hpp"
#include "widgets/common/row.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/number_field.hpp"

namespace wmr::widgets {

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
  // When a solve ends: the table's solver rows, the time limit shown in ms.
  svForm->addRow(tr("tolerance"), row({parameter("tolerance"), new QLabel(tr("max iter")), parameter("max_iterations")}));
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
  svForm->addRow(tr("limit (ms)"), row({parameter(settings::parameter("time_limit"), 1000.0, tr("ms")),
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
  RunSettings rows;
  rows.solver = o;
  for (const auto& [p, f, shown] : parameters_)
    if (p->section == settings::Section::Solver) f->setValue(p->value(rows) * shown);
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
  RunSettings rows;
  rows.solver = o;
  for (const auto& [p, f, shown] : parameters_)
    if (p->section == settings::Section::Solver)
      if (auto v = f->value()) p->assign(rows, *v / shown);  // the field checked it against p's range
  o = rows.solver;
  o.ipopt.linearSolver = linearSolver_->currentData().toString().toStdString();
  o.solver = solverKind(solver_->currentData().toString().toStdString()).value_or(SolverKind::Riccati);
  o.riccati.realTimeIteration = o.solver == SolverKind::Riccati && rti_->isChecked();
  o.ipopt.optionsFile = ipoptOptionsFile_->text().trimmed().toStdString();
}

}  // namespace wmr::widgets
