#pragma once
// The on-screen buttons of "Drive by hand" (for a projector, where nobody reaches the
// keyboard): forward, back, left, right, held as the arrow keys are, a stop, and what the
// robot is asked for and gets. A view: the app turns the buttons into commands.
#include <QWidget>

#include "core/model/types.hpp"

class QLabel;
class QPushButton;

namespace wmr::widgets {

class DrivePad : public QWidget {
  Q_OBJECT
 public:
  enum class Direction { Forward, Back, Left, Right };
  explicit DrivePad(QWidget* parent = nullptr);

  // The target the person set and the control applied at the last step (inside (21)).
  void setCommand(const Control& target, const Control& applied);
  QPushButton* button(Direction d) const;

 signals:
  void held(wmr::widgets::DrivePad::Direction d, bool down);
  void stopRequested();
  void leaveRequested();

 private:
  QPushButton* buttons_[4] = {};
  QLabel* readout_ = nullptr;
};

}  // namespace wmr::widgets
