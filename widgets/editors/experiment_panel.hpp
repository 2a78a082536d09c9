#pragma once
// The experiment: point stabilization (the paper's forward and parallel parking presets,
// or any goal pose) or trajectory tracking (circle (19), figure eight (20) with editable
// parameters); the start pose and the duration; loading and saving scenario files.
#include <QStringList>
#include <QWidget>
#include <map>

#include "core/scenario/scenario.hpp"

class QComboBox;
class QLabel;
class QStackedWidget;

namespace wmr::widgets {

class NumberField;

class ExperimentPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ExperimentPanel(QWidget* parent = nullptr);

  // Shows a scenario's experiment part; picks the matching preset when the goal is one.
  void setScenario(const Scenario& s);
  void applyTo(Scenario& s) const;
  QStringList errors() const;

  // A goal dragged on the map: a custom goal from now on.
  void setGoal(const Pose& goal);
  // Which choices take input, as the others' values say (after an undo put values back).
  void refreshEnabled();
  // Result of the last file operation, shown under the buttons (red when an error).
  void setFileMessage(const QString& text, bool error);
  // The settings moved on from the file last loaded or saved: its message says so.
  void markFileEdited();
  QString fileMessage() const;
  NumberField* field(const QString& name) const;
  bool tracking() const;

 signals:
  // A preset was picked: the paper's whole experiment, controller settings included.
  void presetChosen(const wmr::Scenario& s);
  void changed();
  void loadRequested();
  void saveRequested();

 private:
  void setParkingGoal(const Pose& g);
  NumberField* add(const QString& name, const QString& help);
  void emitPreset();
  void onGoalEdited();
  void onEdited();

  QComboBox* task_ = nullptr;
  QComboBox* parking_ = nullptr;
  QComboBox* thetaR_ = nullptr;
  QComboBox* trajectory_ = nullptr;
  QStackedWidget* pages_ = nullptr;
  QLabel* fileLabel_ = nullptr;
  QString fileMessage_;
  bool fileError_ = false, fileEdited_ = false;
  QLabel* errorLabel_ = nullptr;
  std::map<QString, NumberField*> fields_;
  bool loading_ = false;
};

}  // namespace wmr::widgets
