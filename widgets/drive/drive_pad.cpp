#include "widgets/drive/drive_pad.hpp"

#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "widgets/common/number_format.hpp"

namespace wmr::widgets {

DrivePad::DrivePad(QWidget* parent) : QWidget(parent) {
  setObjectName("drivePad");
  auto* top = new QVBoxLayout(this);
  auto* hint = new QLabel(tr("Hold an arrow key (or a button) to drive; let go and the robot "
                             "slows to a stop. The error state (3) shows on the map and in the "
                             "time plots."));
  hint->setWordWrap(true);
  top->addWidget(hint);
  auto* grid = new QGridLayout;
  const struct {
    Direction d;
    const char* text;
    const char* name;
    int row, col;
  } layout[] = {{Direction::Forward, "▲", "driveForward", 0, 1},
                {Direction::Left, "◀", "driveLeft", 1, 0},
                {Direction::Right, "▶", "driveRight", 1, 2},
                {Direction::Back, "▼", "driveBack", 2, 1}};
  for (const auto& b : layout) {
    auto* p = new QPushButton(QString::fromUtf8(b.text));
    p->setObjectName(b.name);
    p->setMinimumSize(48, 40);
    p->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
    p->setFocusPolicy(Qt::NoFocus);  // the arrow keys stay the window's
    connect(p, &QPushButton::pressed, this, [this, d = b.d] { emit held(d, true); });
    connect(p, &QPushButton::released, this, [this, d = b.d] { emit held(d, false); });
    grid->addWidget(p, b.row, b.col);
    buttons_[int(b.d)] = p;
  }
  auto* stop = new QPushButton(tr("■"));
  stop->setObjectName("driveStop");
  stop->setToolTip(tr("Slow to a stop"));
  stop->setMinimumSize(48, 40);
  stop->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
  stop->setFocusPolicy(Qt::NoFocus);
  connect(stop, &QPushButton::clicked, this, &DrivePad::stopRequested);
  grid->addWidget(stop, 1, 1);
  grid->setColumnStretch(3, 1);  // the pad keeps its size; the room is left of nothing
  top->addLayout(grid);
  readout_ = new QLabel;
  readout_->setObjectName("driveReadout");
  top->addWidget(readout_);
  auto* leave = new QPushButton(tr("Stop driving"));
  leave->setObjectName("driveLeave");
  connect(leave, &QPushButton::clicked, this, &DrivePad::leaveRequested);
  top->addWidget(leave);
  top->addStretch(1);
  setCommand(Control::Zero(), Control::Zero());
}

QPushButton* DrivePad::button(Direction d) const { return buttons_[int(d)]; }

void DrivePad::setCommand(const Control& target, const Control& applied) {
  readout_->setText(tr("v = %1 m/s (asked %2)\nω = %3 rad/s (asked %4)")
                        .arg(fixedText(applied(0), 2), fixedText(target(0), 2), fixedText(applied(1), 2),
                             fixedText(target(1), 2)));
}

}  // namespace wmr::widgets
