#include "app/gui/robot_link.hpp"

#include <QMetaObject>
#include <chrono>

#include "app/gui/robot_connection.hpp"
#include "core/robot/endpoint.hpp"

namespace wmr::gui {

using namespace wmr::pioneer;

RobotLink::RobotLink(QObject* parent) : QObject(parent) {
  // A connect that waits out its timeouts must not hold up the close of the one before it.
  pool_.setMaxThreadCount(4);
}

RobotLink::~RobotLink() {
  if (conn_) {
    conn_->stopRobot();
    launch([c = std::move(conn_)] { c->close(); });
  }
  // A connect attempt still under way ends within its timeouts; its queued result is
  // dropped with this object.
  pool_.waitForDone();
}

void RobotLink::launch(std::function<void()> job) {
  // The pool deletes the job (and what it captured: a connection whose destructor may
  // block) on the worker thread, after it ran.
  pool_.start(std::move(job));
}

QString RobotLink::connectTo(const QString& address, const RobotTiming& timing) {
  RobotEndpoint endpoint;
  try {
    endpoint = parseRobotEndpoint(address.trimmed().toStdString());
  } catch (const EndpointError& e) {
    return QString::fromStdString(e.what());
  }
  if (active()) disconnectRobot();
  const int gen = ++generation_;
  conn_ = std::make_shared<RobotConnection>(endpoint, timing);
  address_ = QString::fromStdString(endpoint.describe());
  lastError_.clear();
  runFault_.clear();
  state_ = State::Connecting;
  launch([this, gen, c = conn_] {
    QString error;
    try {
      c->connect();
    } catch (const std::exception& e) {
      error = QString::fromUtf8(e.what());
      if (error.isEmpty()) error = tr("the connection failed");
    }
    QMetaObject::invokeMethod(
        this, [this, gen, error] { onConnectResult(gen, error); }, Qt::QueuedConnection);
  });
  emit stateChanged();
  return {};
}

void RobotLink::onConnectResult(int generation, const QString& error) {
  if (generation != generation_) return;  // disconnected or replaced meanwhile
  if (error.isEmpty()) {
    state_ = State::Connected;
  } else {
    state_ = State::Disconnected;
    lastError_ = error;
    launch([c = std::move(conn_)] { c->close(); });
  }
  emit stateChanged();
  if (!error.isEmpty()) emit connectFailed(error);
}

void RobotLink::disconnectRobot() {
  if (!conn_) return;
  ++generation_;
  conn_->stopRobot();  // the robot stops now, the close sequence follows
  launch([c = std::move(conn_)] { c->close(); });
  state_ = State::Disconnected;
  lastError_.clear();
  runFault_.clear();
  emit stateChanged();
}

void RobotLink::noteRunFault(const QString& reason) {
  runFault_ = reason;
  emit stateChanged();
}

void RobotLink::stopRobot() {
  if (conn_) conn_->stopRobot();
}

std::shared_ptr<RobotConnection> RobotLink::connection() const {
  return state_ == State::Connected ? conn_ : nullptr;
}

RobotStatus RobotLink::status() const {
  RobotStatus s;
  s.address = address_;
  s.lastError = lastError_;
  if (state_ == State::Disconnected) return s;
  if (state_ == State::Connecting) {
    s.link = RobotStatus::Link::Connecting;
    return s;
  }
  const PioneerClient& c = conn_->client();
  const ClientStatistics st = c.statistics();
  const RobotSnapshot snap = c.latest();
  s.link = c.connected() ? RobotStatus::Link::Connected : RobotStatus::Link::Lost;
  if (const auto id = c.identity()) {
    s.name = QString::fromStdString(id->name);
    s.subclass = QString::fromStdString(id->subclass);
  }
  s.sip = snap.valid;
  s.battery = snap.reading.battery;
  s.motorsEnabled = snap.reading.motorsEnabled;
  s.packetsPerSecond = st.packetsPerSecond;
  s.period = snap.period;
  s.jitter = snap.jitter;
  s.poseAge = snap.valid ? std::chrono::duration<double>(Clock::now() - snap.received).count() : 0.0;
  const RobotTiming& t = conn_->timing();
  s.packetGrid = t.packetGrid;
  const auto ms = [](double d) { return tr("%1 ms").arg(d * 1000.0, 0, 'f', 0); };
  switch (t.delay) {
    case RobotTiming::Delay::Fixed: s.delay = ms(t.fixedDelay); break;
    case RobotTiming::Delay::Measured:
      if (const auto d = conn_->measuredDelay()) s.delay = tr("%1 (measured)").arg(ms(*d));
      else s.delay = tr("not measured");
      break;
    case RobotTiming::Delay::Peer:
      s.delay = tr("%1 (the peer's)").arg(ms(peerCommandDelay(s.name.toStdString())));
      break;
  }
  s.lastError = st.lastError.empty() ? runFault_ : QString::fromStdString(st.lastError);
  return s;
}

}  // namespace wmr::gui
