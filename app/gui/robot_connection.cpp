#include "app/gui/robot_connection.hpp"

namespace wmr::gui {

using namespace wmr::pioneer;

RobotConnection::RobotConnection(RobotEndpoint endpoint, RobotTiming timing)
    : endpoint_(std::move(endpoint)), timing_(timing) {}

RobotConnection::~RobotConnection() {
  close();
  plants_.clear();  // each one's destructor closes the client again, which is a no-op now
}

void RobotConnection::connect() {
  std::lock_guard life(lifecycle_);
  if (closed()) throw PioneerError("the connection to " + endpoint_.describe() + " was closed");
  client_.connect(endpoint_);
  if (timing_.delay != RobotTiming::Delay::Measured) return;
  // At rest, where the robot stands; a run's reset() puts its odometry at the start after.
  PioneerPlant probe(client_, InputBounds{}, PioneerPlantOptions{});
  const Measurement m = probe.reset(Pose{});
  if (!m.ok) throw PioneerError("measuring the command delay: " + m.error);
  const double d = probe.measureCommandDelay();
  std::lock_guard lock(m_);
  measured_ = d;
}

std::optional<double> RobotConnection::measuredDelay() const {
  std::lock_guard lock(m_);
  return measured_;
}

double RobotConnection::delayForRuns() const {
  switch (timing_.delay) {
    case RobotTiming::Delay::Fixed: return timing_.fixedDelay;
    case RobotTiming::Delay::Measured: return measuredDelay().value_or(-1.0);
    case RobotTiming::Delay::Peer: break;
  }
  return -1.0;
}

void RobotConnection::close() noexcept {
  stopRobot();  // first, before waiting for anything
  std::lock_guard life(lifecycle_);
  {
    std::lock_guard lock(m_);
    closed_ = true;
  }
  // The plants stay until the destructor: a lane still running may hold one of them.
  client_.close();
}

bool RobotConnection::closed() const {
  std::lock_guard lock(m_);
  return closed_;
}

void RobotConnection::stopRobot() noexcept {
  std::lock_guard lock(m_);
  for (auto& p : plants_) p->stop();
  client_.stop();  // also before any plant exists (connected, no run yet)
}

std::shared_ptr<PioneerPlant> RobotConnection::plantFor(const InputBounds& b) {
  std::lock_guard lock(m_);
  PioneerPlant* plant = nullptr;
  for (auto& p : plants_) {
    const InputBounds& o = p->bounds();
    if (o.v_min == b.v_min && o.v_max == b.v_max && o.omega_min == b.omega_min && o.omega_max == b.omega_max)
      plant = p.get();
  }
  if (!plant) {
    // Around the shared client, so that the status line sees the same link the run drives.
    PioneerPlantOptions o;
    o.grid = timing_.packetGrid ? ControlGrid::Packets : ControlGrid::WallClock;
    plants_.push_back(std::make_unique<PioneerPlant>(client_, b, o));
    plant = plants_.back().get();
  }
  return std::shared_ptr<PioneerPlant>(shared_from_this(), plant);
}

}  // namespace wmr::gui
