#pragma once
// "Drive by hand" (Run menu, or a lesson's step): the robot on the embedded simulator (or a
// connected robot) driven by the arrow keys or the drive pad's buttons, through a core
// ManualController in an ordinary run of the RunSession, so that the map and the time plots
// show its error state (3)-(5) live. A held key raises that part of the target by one step
// at once and again every kRepeatMs while held; letting go sends it back to zero, which the
// controller reaches at its bounded rate (the robot slows to a stop). Leaving the mode stops
// the run. Threads: the GUI thread; the command crosses to the runner's inside ManualCommand.
#include <QObject>
#include <QTimer>
#include <memory>

#include "core/control/manual_controller.hpp"
#include "widgets/drive/drive_pad.hpp"

class QAction;
class QDockWidget;

namespace wmr::gui {

class MainWindow;

class HandDrive : public QObject {
  Q_OBJECT
 public:
  static constexpr double kVStep = 0.05;      // m/s per step of a held key
  static constexpr double kOmegaStep = 0.1;   // rad/s
  static constexpr int kRepeatMs = 150;
  static constexpr double kDuration = 3600.0;  // s: a drive ends when the person leaves

  explicit HandDrive(MainWindow* window);

  QAction* action() const { return action_; }  // checkable: the mode
  QDockWidget* dock() const { return dock_; }
  widgets::DrivePad* pad() const { return pad_; }
  bool active() const { return active_; }
  // On: stops any run, starts one driven by hand; false (the reason in the status bar) when
  // the settings cannot run. Off: stops the robot.
  bool setActive(bool on);
  // The target of the current drive (none when not driving).
  Control target() const;

 protected:
  bool eventFilter(QObject* o, QEvent* e) override;

 private:
  using Direction = widgets::DrivePad::Direction;
  void hold(Direction d, bool down);
  void nudge(Direction d);
  void repeat();
  void onSessionChanged();

  MainWindow* window_;
  QAction* action_;
  QDockWidget* dock_;
  widgets::DrivePad* pad_;
  std::shared_ptr<ManualCommand> command_;
  QTimer repeat_;
  bool held_[4] = {};
  bool active_ = false;
  bool starting_ = false;
};

}  // namespace wmr::gui
