// PioneerClient: the thread-safe requests (velocity, motors, odometry reset) and the
// accessors, callable from any thread while the io thread runs the link.
#include <boost/asio/post.hpp>
#include <sstream>

#include "core/robot/client.hpp"

namespace wmr::pioneer {

namespace asio = boost::asio;

bool PioneerClient::connected() const {
  std::lock_guard lock(mutex_);
  return connected_;
}

bool PioneerClient::commandVelocity(double v, double omega) {
  std::lock_guard lock(mutex_);
  return setDesiredLocked(quantizeWithin(Control(v, omega), bounds_));
}

bool PioneerClient::commandVelocity(VelocityCommand c) {
  std::lock_guard lock(mutex_);
  // Whole units already inside the bounds come back unchanged.
  return setDesiredLocked(quantizeWithin(c.toControl(), bounds_));
}

void PioneerClient::setCommandBounds(const InputBounds& bounds) {
  std::lock_guard lock(mutex_);
  bounds_ = bounds;
}

bool PioneerClient::setDesiredLocked(VelocityCommand c) {
  if (!connected_) return false;
  desired_ = c;
  velocityMode_ = true;
  lastCommandCall_ = Clock::now();
  // The io thread takes the mutex only inside the handler, so posting under it is safe.
  asio::post(io_, [this] {
    VelocityCommand d;
    {
      std::lock_guard lock(mutex_);
      if (!connected_) return;
      d = desired_;
    }
    if (!velocitySent_ || d != sent_) sendVelocity(d);
  });
  return true;
}

void PioneerClient::stop() noexcept {
  try {
    {
      std::lock_guard lock(mutex_);
      desired_ = VelocityCommand{};
      velocityMode_ = true;
      lastCommandCall_ = Clock::now();
    }
    // Queued from this thread, so that a command the caller sends next (ENABLE 0, CLOSE)
    // follows the zero on the wire; a post of sendVelocity() would post the bytes again and
    // let those overtake it.
    send(velCommand(0));
    send(rotVelCommand(0));
    {
      std::lock_guard lock(mutex_);
      lastSent_ = VelocityCommand{};
    }
    asio::post(io_, [this] {
      sent_ = VelocityCommand{};
      velocitySent_ = true;
      lastVelocitySendAt_ = Clock::now();
    });
  } catch (...) {
    // Only allocation can fail here; the keep-alive still sends the zero command.
  }
}

void PioneerClient::enableMotors(bool on) { send(enableCommand(on)); }

void PioneerClient::resetOdometry() {
  const auto until = Clock::now() + opt_.odometryTimeout;
  std::unique_lock lock(mutex_);
  if (!connected_) throw PioneerError("cannot reset odometry: not connected. " + stats_.lastError);
  odometryResetPending_ = true;
  odometryResetDone_ = false;
  do {
    lock.unlock();
    send(setOdometryCommand());  // again after each retry interval: a SETO may be lost
    lock.lock();
    changed_.wait_until(lock, std::min(until, Clock::now() + opt_.odometryRetry),
                        [&] { return odometryResetDone_ || !connected_; });
  } while (!odometryResetDone_ && connected_ && Clock::now() < until);
  if (odometryResetDone_) return;
  odometryResetPending_ = false;
  if (!connected_)
    throw PioneerError("connection lost while resetting odometry: " + stats_.lastError);
  std::ostringstream os;
  os << "the robot did not reset its odometry: no SIP near (0, 0, 0) within "
     << opt_.odometryTimeout.count() << " ms of SETO (last raw x " << (snapshot_.raw.xpos & 0x7FFF)
     << ", y " << (snapshot_.raw.ypos & 0x7FFF) << ", th " << snapshot_.raw.thpos
     << "; was the robot moving?)";
  throw PioneerError(os.str());
}

void PioneerClient::setSipTimeout(milliseconds t) {
  std::lock_guard lock(mutex_);
  sipTimeout_ = t;
}

RobotSnapshot PioneerClient::latest() const {
  std::lock_guard lock(mutex_);
  return snapshot_;
}

RobotSnapshot PioneerClient::waitForSip(std::uint64_t afterSequence,
                                        Clock::time_point deadline) const {
  std::unique_lock lock(mutex_);
  changed_.wait_until(lock, deadline,
                      [&] { return snapshot_.sequence > afterSequence || !connected_; });
  return snapshot_;
}

ClientStatistics PioneerClient::statistics() const {
  std::lock_guard lock(mutex_);
  ClientStatistics s = stats_;
  s.connected = connected_;
  return s;
}

std::string PioneerClient::lastError() const {
  std::lock_guard lock(mutex_);
  return stats_.lastError;
}

std::optional<RobotIdentity> PioneerClient::identity() const {
  std::lock_guard lock(mutex_);
  return identity_;
}

std::optional<RobotConfig> PioneerClient::config() const {
  std::lock_guard lock(mutex_);
  return config_;
}

std::optional<RobotEndpoint> PioneerClient::endpoint() const {
  std::lock_guard lock(mutex_);
  return endpoint_;
}

ConversionFactors PioneerClient::factors() const {
  std::lock_guard lock(mutex_);
  return factors_;
}

VelocityCommand PioneerClient::lastCommandSent() const {
  std::lock_guard lock(mutex_);
  return lastSent_;
}

}  // namespace wmr::pioneer
