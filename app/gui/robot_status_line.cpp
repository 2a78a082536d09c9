#include "app/gui/robot_status_line.hpp"

namespace wmr::gui {

RobotStatusLine::RobotStatusLine(const RobotLink* link, QWidget* parent)
    : QLabel(parent), link_(link) {
  setObjectName("robotStatus");
  setMaximumWidth(kMaxWidth);
  timer_.setInterval(kRefreshMs);
  connect(&timer_, &QTimer::timeout, this, &RobotStatusLine::refresh);
  connect(link, &RobotLink::stateChanged, this, &RobotStatusLine::refresh);
  timer_.start();
  refresh();
}

QString RobotStatusLine::describe(const RobotStatus& s) {
  using Link = RobotStatus::Link;
  switch (s.link) {
    case Link::Disconnected:
      if (!s.lastError.isEmpty()) return tr("Robot: not connected; %1").arg(s.lastError);
      return tr("Robot: not connected, runs use the simulator");
    case Link::Connecting:
      return tr("Robot: connecting to %1…").arg(s.address);
    case Link::Lost:
      return tr("Robot: link to %1 lost (the next run reconnects): %2")
          .arg(s.address, s.lastError.isEmpty() ? tr("no reason given") : s.lastError);
    case Link::Connected:
      break;
  }
  QString who = s.name.isEmpty() ? tr("unnamed robot") : s.name;
  if (!s.subclass.isEmpty()) who += QStringLiteral(" (%1)").arg(s.subclass);
  QStringList parts = {tr("Robot: connected to %1").arg(s.address), who};
  if (s.sip) {
    parts << tr("%1 V").arg(s.battery, 0, 'f', 1)
          << (s.motorsEnabled ? tr("motors on") : tr("motors off"));
  }
  // The link's timing first (docs/robot.md, "Timing of the link"), so that it stays in
  // sight when the line is cut; the packet rate after it.
  if (s.period > 0.0)
    parts << tr("SIP every %1 ± %2 ms").arg(s.period * 1000.0, 0, 'f', 2).arg(s.jitter * 1000.0, 0, 'f', 1)
          << tr("pose %1 ms old").arg(s.poseAge * 1000.0, 0, 'f', 0);
  parts << (s.packetGrid ? tr("grid: packets") : tr("grid: wall clock"));
  if (!s.delay.isEmpty()) parts << tr("delay %1").arg(s.delay);
  parts << tr("%1 packets/s").arg(s.packetsPerSecond, 0, 'f', 1);
  if (!s.lastError.isEmpty()) parts << tr("last error: %1").arg(s.lastError);
  return parts.join(QStringLiteral(" · "));
}

void RobotStatusLine::refresh() {
  if (!link_) return;
  const RobotStatus s = link_->status();
  const QString text = describe(s);
  if (text == full_) return;
  full_ = text;
  setText(fontMetrics().elidedText(text, Qt::ElideRight, kMaxWidth - 8));
  setToolTip(text);
  using Link = RobotStatus::Link;
  const bool bad = s.link == Link::Lost || (s.link == Link::Disconnected && !s.lastError.isEmpty());
  setStyleSheet(bad ? "color: #b71c1c;" : s.link == Link::Connected ? "color: #1b5e20;" : "");
}

}  // namespace wmr::gui
