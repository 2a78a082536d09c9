#include "app/gui/hand_drive.hpp"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QKeyEvent>
#include <QStatusBar>
#include <optional>

#include "app/gui/main_window.hpp"

namespace wmr::gui {

namespace {
std::optional<widgets::DrivePad::Direction> directionOf(int key) {
  using D = widgets::DrivePad::Direction;
  switch (key) {
    case Qt::Key_Up: return D::Forward;
    case Qt::Key_Down: return D::Back;
    case Qt::Key_Left: return D::Left;
    case Qt::Key_Right: return D::Right;
    default: return std::nullopt;
  }
}
}  // namespace

HandDrive::HandDrive(MainWindow* window) : QObject(window), window_(window) {
  action_ = new QAction(tr("&Drive by hand"), this);
  action_->setObjectName("driveAction");
  action_->setCheckable(true);
  action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
  action_->setToolTip(tr("Drive the robot with the arrow keys and watch its error state (3)"));
  window->addAction(action_);
  connect(action_, &QAction::toggled, this, [this](bool on) { setActive(on); });

  pad_ = new widgets::DrivePad;
  dock_ = new QDockWidget(tr("Drive by hand"), window);
  dock_->setObjectName("dock-drive");
  dock_->setWidget(pad_);
  dock_->hide();
  connect(pad_, &widgets::DrivePad::held, this, &HandDrive::hold);
  connect(pad_, &widgets::DrivePad::stopRequested, this, [this] {
    if (command_) command_->setTarget(Control::Zero());
  });
  connect(pad_, &widgets::DrivePad::leaveRequested, this, [this] { setActive(false); });

  repeat_.setInterval(kRepeatMs);
  connect(&repeat_, &QTimer::timeout, this, &HandDrive::repeat);
  connect(window->session(), &RunSession::stateChanged, this, &HandDrive::onSessionChanged);
  connect(window->session(), &RunSession::frame, this, [this] {
    if (!active_ || !command_) return;
    const auto& traces = window_->session()->traces().traces;
    const Control applied = traces.empty() || traces[0].v.isEmpty()
                                ? Control::Zero()
                                : Control(traces[0].v.back(), traces[0].omega.back());
    pad_->setCommand(command_->target(), applied);
  });
}

Control HandDrive::target() const { return command_ ? command_->target() : Control::Zero(); }

bool HandDrive::setActive(bool on) {
  if (on == active_) return true;
  RunSession* session = window_->session();
  if (!on) {
    active_ = false;
    qApp->removeEventFilter(this);
    repeat_.stop();
    for (bool& h : held_) h = false;
    command_.reset();
    if (session->active()) window_->stop();
    dock_->hide();
  } else {
    if (session->active()) {
      // The run in progress ends first; the drive starts once it has.
      window_->stop();
      connect(session, &RunSession::finished, this, [this] {
        if (action_->isChecked() && !active_) setActive(true);
      }, Qt::SingleShotConnection);
      return true;
    }
    auto command = std::make_shared<ManualCommand>(window_->currentScenario().bounds);
    auto controller = std::make_unique<ManualController>(command, window_->currentScenario().dt);
    starting_ = true;
    const bool started = window_->startDrivenRun(std::move(controller), kDuration);
    starting_ = false;
    if (!started) {
      window_->statusBar()->showMessage(tr("Cannot drive: %1").arg(window_->validationErrors().join("; ")));
      const QSignalBlocker block(action_);
      action_->setChecked(false);
      return false;
    }
    command_ = std::move(command);
    active_ = true;
    qApp->installEventFilter(this);
    dock_->show();
    dock_->raise();
    pad_->setCommand(Control::Zero(), Control::Zero());
  }
  const QSignalBlocker block(action_);
  action_->setChecked(active_);
  return true;
}

// The drive's run ended (Esc, the duration, a fault): the mode ends with it.
void HandDrive::onSessionChanged() {
  if (active_ && !starting_ && !window_->session()->active()) setActive(false);
}

void HandDrive::nudge(Direction d) {
  if (!command_) return;
  switch (d) {
    case Direction::Forward: command_->nudge(kVStep, 0); break;
    case Direction::Back: command_->nudge(-kVStep, 0); break;
    case Direction::Left: command_->nudge(0, kOmegaStep); break;
    case Direction::Right: command_->nudge(0, -kOmegaStep); break;
  }
}

void HandDrive::hold(Direction d, bool down) {
  // A pad button pressed before the mode is on (a lesson's step shows the pad) starts it.
  if (!command_ && down && !window_->session()->active()) setActive(true);
  if (!command_) return;
  bool& h = held_[int(d)];
  if (down == h) return;
  h = down;
  if (down) {
    nudge(d);
    repeat_.start();
    return;
  }
  const bool linear = d == Direction::Forward || d == Direction::Back;
  command_->release(linear, !linear);
  if (!(held_[0] || held_[1] || held_[2] || held_[3])) repeat_.stop();
}

void HandDrive::repeat() {
  for (int i = 0; i < 4; ++i)
    if (held_[i]) nudge(Direction(i));
}

// While driving, the arrow keys anywhere in the window are the robot's, not the scrubber's
// or a field's; a key's auto-repeat is ignored (the repeat timer paces every key alike).
bool HandDrive::eventFilter(QObject* o, QEvent* e) {
  const QEvent::Type t = e->type();
  if (t != QEvent::ShortcutOverride && t != QEvent::KeyPress && t != QEvent::KeyRelease) return false;
  auto* w = qobject_cast<QWidget*>(o);
  if (!w || w->window() != window_) return false;
  auto* k = static_cast<QKeyEvent*>(e);
  const auto d = directionOf(k->key());
  const Qt::KeyboardModifiers mods = k->modifiers() & ~Qt::KeyboardModifiers(Qt::KeypadModifier);
  if (!d || mods != Qt::NoModifier) return false;
  e->accept();
  if (t == QEvent::KeyPress && !k->isAutoRepeat()) hold(*d, true);
  if (t == QEvent::KeyRelease && !k->isAutoRepeat()) hold(*d, false);
  return true;
}

}  // namespace wmr::gui
