#pragma once
// The controller's settings: terminal design (or compare), dt and N (T = N dt), Q and R
// (13), alpha and beta (15), input bounds (21), a terminal design's own parameters, and the
// solver with its tolerance, iteration limit, time limit per solve and Ipopt's KKT solver.
// Every field validates as the user types; errors() lists what is wrong, in words.
#include <QStringList>
#include <QWidget>
#include <map>
#include <utility>
#include <vector>

#include "core/settings/solver_settings.hpp"
#include "core/scenario/scenario.hpp"
#include "widgets/editors/design_choice.hpp"

class QCheckBox;
class QComboBox;
class QLineEdit;
class QGroupBox;
class QLabel;

namespace wmr::settings {
struct Parameter;
}

namespace wmr::widgets {

class NumberField;

// What a run leaves editable in the panel: everything before and after it, nothing while it
// runs, and while it is paused what takes effect from its next step (a new controller:
// design, N, Q, R, alpha, beta, the solver); dt and the input bounds (21) then wait for the
// next run, greyed, and say why (docs/user-guide.md, "Editing while paused").
enum class RunLock { None, Running, Paused };

class ControllerPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ControllerPanel(QWidget* parent = nullptr);

  // Shows a scenario's controller settings; emits changed() once.
  void setScenario(const Scenario& s);
  // Writes the valid fields into s (invalid ones leave s as it was).
  void applyTo(Scenario& s) const;
  void setSolverOptions(const SolverSettings& o);
  void applyTo(SolverSettings& o) const;

  DesignChoice designChoice() const;
  void setDesignChoice(DesignChoice c);
  void setAlpha(double a);  // as if typed, emits changed()
  void setBeta(double b);

  // `lanes`: the paused run's; a compare run keeps its two designs, a single one cannot
  // become a compare run.
  void setRunLock(RunLock lock, int lanes = 1);
  // Which fields take input, as the solver choice says (after an undo put values back).
  void refreshEnabled() { updateSolverFields(); }
  RunLock runLock() const { return lock_; }
  // The design choice cannot apply to the paused run (compare chosen for one lane); empty
  // when it can.
  QString pausedDesignError() const;

  QStringList errors() const;
  NumberField* field(const QString& name) const;  // "q11", "alpha", "v_max", ...

 signals:
  void changed();

 private:
  // The field of a row of the table of parameters (core/settings/parameter.hpp).
  // `shown`: the field shows the value times this (the time limit's s in ms).
  NumberField* parameter(const settings::Parameter& p, double shown = 1.0, const QString& unit = {});
  NumberField* parameter(const char* name);
  QGroupBox* solverGroup();
  bool inEffect(const settings::Parameter& p) const;
  void crossCheck();
  void onEdited();

  QComboBox* design_ = nullptr;
  QComboBox* linearSolver_ = nullptr;
  QComboBox* solver_ = nullptr;  // ipopt or riccati (kSolverNames)
  QCheckBox* rti_ = nullptr;     // the real-time iteration (riccati only)
  QWidget* ipoptBrowse_ = nullptr;
  void updateSolverFields();
  QLineEdit* ipoptOptionsFile_ = nullptr;  // checked by the app, which owns the solver
  QLabel* horizon_ = nullptr;
  QLabel* errorLabel_ = nullptr;
  QLabel* runNote_ = nullptr;  // while paused: what applies from the next step, what waits
  RunLock lock_ = RunLock::None;
  int lockedLanes_ = 1;
  std::map<QString, NumberField*> fields_;
  std::vector<NumberField*> inOrder_;
  // The parameters' fields, bound to their rows: setScenario() and applyTo() go through them.
  struct Bound {
    const settings::Parameter* row;
    NumberField* field;
    double shown;  // the field's value is the row's times this
  };
  std::vector<Bound> parameters_;  // as laid out: the order errors() reports them in
  // A terminal design's own parameters, shown while it is chosen.
  std::vector<std::pair<TerminalDesign, QGroupBox*>> designGroups_;
  bool loading_ = false;
};

}  // namespace wmr::widgets
