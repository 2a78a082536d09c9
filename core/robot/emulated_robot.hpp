#pragma once
// The robot inside pioneer-emu: the embedded simulator behind ARCOS-like firmware rules.
// It keeps odometry from its own origin (SETO), executes VEL/RVEL only with the motors
// enabled, stops on its watchdog as a real P3-AT does (§6: AMRISim only warns), and
// describes itself as SIP and CONFIG packets (§4, §2.4). Not thread-safe: the emulator
// calls it from its io thread only.
#include <chrono>
#include <cstdint>
#include <deque>
#include <string>

#include "core/robot/commands.hpp"
#include "core/robot/conversion.hpp"
#include "core/robot/robot_info.hpp"
#include "core/robot/sip.hpp"
#include "core/simulation/simulator.hpp"

namespace wmr::pioneer {

struct EmulatedRobotOptions {
  SimulatorOptions simulator;
  ConversionFactors factors;  // how SIPs are encoded; must match the subclass reported
  // SIP cycle, also the simulator's step. Microseconds: robots and simulators keep periods
  // such as AMRISim's 100.72 ms, which drift against a controller's 100 ms grid.
  std::chrono::microseconds cycle{100000};
  std::chrono::milliseconds watchdog{2000};  // 0: no watchdog
  // Report pose rounded to whole mm and degrees and velocities to whole mm/s and deg/s,
  // as AMRISim does (§4); otherwise to the resolution of the SIP fields.
  bool reportQuantized = false;
  // The heading reported in steps of this many rad (0: the SIP field's own resolution), as
  // a robot whose odometry counts ticks reports it (e.g. 0.018 rad).
  double headingStep = 0.0;
  // A VEL/RVEL takes effect this many SIP cycles after it arrives (0: at the next cycle),
  // as a robot's firmware and motor controllers apply it (2-3 cycles seen on AMRISim).
  int commandLatencyCycles = 0;
  int sonarCount = 16;                // AMRISim's p3at: 16 readings of 5000 (§8)
  int transVelMax = 1200, rotVelMax = 300;  // p3at.p MaxVelocity, MaxRVelocity (§3)
};

class EmulatedRobot {
 public:
  using Clock = std::chrono::steady_clock;
  explicit EmulatedRobot(EmulatedRobotOptions options);

  // One SIP cycle: watchdog, then the simulator advances by `cycle`.
  void tick(Clock::time_point now);
  // Any valid command packet feeds the watchdog (§2.6).
  void commandReceived(Clock::time_point now);

  // VEL / RVEL: false (and nothing changes) while the motors are disabled (§2.5).
  bool setVelocity(int mmPerSecond);
  bool setRotVelocity(int degPerSecond);
  void setEnabled(bool on);
  void setVelMax(int mmPerSecond);
  void setRotVelMax(int degPerSecond);
  void stopMotion();  // at once, whatever the latency: a stop is not queued
  void resetOdometry();  // SETO: the odometry origin moves to where the robot stands
  // §6: when a client leaves, the robot is stopped, its motors disabled and its
  // odometry reset for the next connection; it stays where it is in the world.
  void endSession();

  Sip sip() const;
  RobotConfig config(const std::string& name, const std::string& subclass) const;

  const State& truePose() const { return sim_.truePose(); }
  Control trueVelocity() const { return sim_.trueVelocity(); }
  VelocityCommand command() const { return command_; }
  // The command the wheels execute now: command() once the latency has passed.
  VelocityCommand applied() const { return applied_; }
  bool enabled() const { return enabled_; }
  double time() const { return time_; }
  std::uint64_t watchdogStops() const { return watchdogStops_; }

 private:
  void queueCommand();  // command_ as it stands, for the tick the latency says

  EmulatedRobotOptions opt_;
  Simulator sim_;
  Measurement measured_;  // the simulator's last (possibly noisy) measurement
  State origin_ = State::Zero();  // world pose of the odometry origin
  VelocityCommand command_;  // what the firmware holds as the latest command
  // Commands not yet in effect, each with the tick at which it is; empty without latency.
  std::deque<std::pair<std::uint64_t, VelocityCommand>> pending_;
  VelocityCommand applied_;  // what the wheels execute now
  std::uint64_t ticks_ = 0;
  bool enabled_ = false;
  int velMax_, rotVelMax_;
  Clock::time_point lastCommand_;
  bool watchdogTripped_ = false;
  std::uint64_t watchdogStops_ = 0;
  double time_ = 0.0;
};

}  // namespace wmr::pioneer
