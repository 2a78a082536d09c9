#pragma once
// The robot's line in the status bar: link state, robot name and subclass, battery, motors,
// packets per second and the last error. It polls RobotLink::status() a few times a
// second (the client's getters only take a mutex, so polling never blocks the GUI).
#include <QLabel>
#include <QPointer>
#include <QTimer>

#include "app/gui/robot_link.hpp"

namespace wmr::gui {

class RobotStatusLine : public QLabel {
  Q_OBJECT
 public:
  static constexpr int kRefreshMs = 250;
  // Wide enough for a connected robot's line; longer texts (errors) are elided, the
  // tooltip has them whole.
  static constexpr int kMaxWidth = 900;

  explicit RobotStatusLine(const RobotLink* link, QWidget* parent = nullptr);
  // The whole line for `s`, as shown before eliding.
  static QString describe(const RobotStatus& s);
  QString fullText() const { return full_; }
  void refresh();

 private:
  QPointer<const RobotLink> link_;  // the window may take it down first at exit
  QTimer timer_;
  QString full_;
};

}  // namespace wmr::gui
