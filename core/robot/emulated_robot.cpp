#include "core/robot/emulated_robot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/model/angle.hpp"
#include "core/robot/frame.hpp"

namespace wmr::pioneer {

namespace {

std::int16_t toS16(double v) {
  const double r = std::round(v);
  return static_cast<std::int16_t>(std::clamp(r, double(std::numeric_limits<std::int16_t>::min()),
                                              double(std::numeric_limits<std::int16_t>::max())));
}

// §4: AMRISim sends the 16-bit truncation of the position in units; so do we.
std::uint16_t toU16Wrapped(double units) {
  return static_cast<std::uint16_t>(static_cast<long long>(std::llround(units)) & 0xFFFF);
}

}  // namespace

EmulatedRobot::EmulatedRobot(EmulatedRobotOptions options)
    : opt_(options),
      sim_(options.simulator),
      velMax_(options.transVelMax),
      rotVelMax_(options.rotVelMax) {
  measured_ = sim_.reset(Pose{});
}

void EmulatedRobot::commandReceived(Clock::time_point now) {
  lastCommand_ = now;
  watchdogTripped_ = false;
}

void EmulatedRobot::tick(Clock::time_point now) {
  if (opt_.watchdog.count() > 0 && !watchdogTripped_ && now - lastCommand_ > opt_.watchdog &&
      !command_.isZero()) {
    stopMotion();
    watchdogTripped_ = true;
    ++watchdogStops_;
  }
  // The latency counts cycles from the tick after arrival, so 0 keeps the old behaviour.
  if (opt_.commandLatencyCycles <= 0) {
    applied_ = command_;
  } else {
    while (!pending_.empty() && pending_.front().first <= ticks_) {
      applied_ = pending_.front().second;
      pending_.pop_front();
    }
  }
  ++ticks_;
  const Control u = enabled_ ? applied_.toControl() : Control::Zero();
  const double dt = std::chrono::duration<double>(opt_.cycle).count();
  measured_ = sim_.step(u, dt);
  time_ += dt;
}

bool EmulatedRobot::setVelocity(int mmPerSecond) {
  if (!enabled_) return false;
  command_.mmPerSecond = std::clamp(mmPerSecond, -velMax_, velMax_);
  queueCommand();
  return true;
}

bool EmulatedRobot::setRotVelocity(int degPerSecond) {
  if (!enabled_) return false;
  command_.degPerSecond = std::clamp(degPerSecond, -rotVelMax_, rotVelMax_);
  queueCommand();
  return true;
}

void EmulatedRobot::queueCommand() {
  if (opt_.commandLatencyCycles <= 0) return;
  // Effective at the tick `latency` cycles after the next one.
  const std::uint64_t at = ticks_ + std::uint64_t(opt_.commandLatencyCycles);
  if (!pending_.empty() && pending_.back().first == at) pending_.back().second = command_;
  else pending_.emplace_back(at, command_);
}

void EmulatedRobot::setEnabled(bool on) {
  enabled_ = on;
  if (!on) stopMotion();
}

void EmulatedRobot::setVelMax(int mmPerSecond) { velMax_ = std::abs(mmPerSecond); }
void EmulatedRobot::setRotVelMax(int degPerSecond) { rotVelMax_ = std::abs(degPerSecond); }

void EmulatedRobot::stopMotion() {
  command_ = applied_ = VelocityCommand{};
  pending_.clear();
}

void EmulatedRobot::resetOdometry() {
  origin_ = sim_.truePose();
  // The next SIP must already count from the new origin, not wait for a tick.
  measured_.x = origin_;
}

void EmulatedRobot::endSession() {
  setEnabled(false);
  resetOdometry();
  velMax_ = opt_.transVelMax;
  rotVelMax_ = opt_.rotVelMax;
}

Sip EmulatedRobot::sip() const {
  const ConversionFactors& f = opt_.factors;
  // The measured pose seen from the odometry origin.
  const State odo = relativePose(origin_, measured_.x);
  double xMm = odo(0) * 1000.0;
  double yMm = odo(1) * 1000.0;
  double th = wrapAngle(odo(2));
  double vMm = measured_.velocity(0) * 1000.0;
  double omega = measured_.velocity(1);
  if (opt_.reportQuantized) {
    xMm = std::round(xMm);
    yMm = std::round(yMm);
    th = degToRad(std::round(radToDeg(th)));
    vMm = std::round(vMm);
    omega = degToRad(std::round(radToDeg(omega)));
  }
  if (opt_.headingStep > 0.0) th = wrapAngle(opt_.headingStep * std::round(th / opt_.headingStep));
  Sip p;
  const bool moving = std::abs(vMm) >= 0.5 || std::abs(omega) >= 1e-4;
  p.type = moving ? kSipMoving : kSipStopped;
  p.xpos = toU16Wrapped(xMm / f.distConv);
  p.ypos = toU16Wrapped(yMm / f.distConv);
  p.thpos = toS16(th / f.angleConv);
  // (right - left)/2 x DiffConv = omega and (left + right)/2 = v (§4).
  const double half = omega / f.diffConv;
  p.leftVel = toS16((vMm - half) / f.velConv);
  p.rightVel = toS16((vMm + half) / f.velConv);
  p.battery = 130;  // 13.0 V
  p.flags = enabled_ ? 0x0001 : 0x0000;
  if (opt_.sonarCount > 0) p.flags |= 0x001E;  // sonar arrays on, as AMRISim reports
  for (int i = 0; i < std::clamp(opt_.sonarCount, 0, 32); ++i)
    p.sonar.push_back({static_cast<std::uint8_t>(i), static_cast<std::uint16_t>(5000 / f.rangeConv)});
  // The tail AMRISim sends (§8), up to the state of charge.
  p.tailLength = 16;
  p.digin = p.digout = 0xFF;
  p.batteryX10 = 130;
  p.rotVel = toS16(radToDeg(omega) * 10.0);
  p.temperature = -127;
  return p;
}

RobotConfig EmulatedRobot::config(const std::string& name, const std::string& subclass) const {
  // AMRISim's values (§2.4) where they describe a simulator, ours where they matter.
  RobotConfig c;
  c.robotClass = "Pioneer";
  c.subclass = subclass;
  c.serialNumber = "EMU";
  c.rotVelTop = c.transVelTop = c.rotAccTop = c.transAccTop = 9999;
  c.pwmMax = 400;
  c.name = name;
  const auto cycleMs = std::chrono::round<std::chrono::milliseconds>(opt_.cycle).count();
  c.sipCycleMs = static_cast<std::uint8_t>(std::clamp<long long>(cycleMs, 1, 255));
  c.frontSonar = opt_.sonarCount > 0 ? 1 : 0;
  c.watchdogMs = static_cast<std::uint16_t>(std::clamp<long long>(opt_.watchdog.count(), 0, 65535));
  c.rotVelMax = static_cast<std::uint16_t>(rotVelMax_);
  c.transVelMax = static_cast<std::uint16_t>(velMax_);
  const auto& s = opt_.simulator;
  const auto rotAcc = static_cast<std::uint16_t>(std::lround(radToDeg(s.maxAngularAcceleration)));
  const auto transAcc = static_cast<std::uint16_t>(std::lround(s.maxLinearAcceleration * 1000.0));
  c.rotAccel = c.rotDecel = rotAcc;
  c.transAccel = c.transDecel = transAcc;
  c.autobaud = 2;
  c.ticksPerMm = 0;
  c.firmwareVersion = "pioneer-emu";
  c.fieldsAfterWatchdog = RobotConfig::kOptionalFields;
  return c;
}

}  // namespace wmr::pioneer
