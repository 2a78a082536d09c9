#pragma once
// The controller's settings: terminal design (or compare), dt and N (T = N dt), Q and R
// (13), alpha and beta (15), input bounds (21), and Ipopt's tolerance, iteration limit, time
// limit per solve and KKT solver.
// Every field validates as the user types; errors() lists what is wrong, in words.
#include <QStringList>
#include <QWidget>
#include <map>
#include <vector>

#include "core/nmpc/solver_options.hpp"
#include "core/scenario/scenario.hpp"

class QCheckBox;
class QComboBox;
class QLineEdit;
class QLabel;

namespace wmr::widgets {

class NumberField;

// What the Run button runs: one design, or the two stabilizing designs side by side.
enum class DesignChoice { Compare, Equality, Region, None };
std::vector<TerminalDesign> designsOf(DesignChoice c);

class ControllerPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ControllerPanel(QWidget* parent = nullptr);

  // Shows a scenario's controller settings; emits changed() once.
  void setScenario(const Scenario& s);
  // Writes the valid fields into s (invalid ones leave s as it was).
  void applyTo(Scenario& s) const;
  void setSolverOptions(const SolverOptions& o);
  void applyTo(SolverOptions& o) const;

  DesignChoice designChoice() const;
  void setDesignChoice(DesignChoice c);
  void setAlpha(double a);  // as if typed, emits changed()
  void setBeta(double b);

  QStringList errors() const;
  NumberField* field(const QString& name) const;  // "q11", "alpha", "vMax", ...

 signals:
  void changed();

 private:
  NumberField* add(const QString& name, int ruleKind, const QString& help);
  void crossCheck();
  void onEdited();

  QComboBox* design_ = nullptr;
  QComboBox* linearSolver_ = nullptr;
  QComboBox* solver_ = nullptr;  // ipopt or riccati (kSolvers)
  QCheckBox* rti_ = nullptr;     // the real-time iteration (riccati only)
  QWidget* ipoptBrowse_ = nullptr;
  void updateSolverFields();
  QLineEdit* ipoptOptionsFile_ = nullptr;  // checked by the app, which owns the solver
  QLabel* horizon_ = nullptr;
  QLabel* errorLabel_ = nullptr;
  std::map<QString, NumberField*> fields_;
  std::vector<NumberField*> inOrder_;  // as laid out: the order errors() reports them in
  bool loading_ = false;
};

}  // namespace wmr::widgets
