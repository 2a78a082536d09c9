#pragma once
// The plant a closed loop drives: the embedded simulator or a connected robot. The runner
// hands it one control per sample time and reads back the measured state.
#include <string>

#include "core/model/types.hpp"

namespace wmr {

// What a plant reports at the end of a step (or after a reset).
struct Measurement {
  double t = 0.0;             // plant time since reset, s
  State x = State::Zero();    // measured pose (x, y, theta), theta continuous (not wrapped)
  Control velocity = Control::Zero();  // measured (v, omega) when the plant knows it
  // How old the pose is when the plant hands it over: since the robot's packet that
  // carried it arrived (0 for the simulator, whose pose is of the instant it returns).
  double age = 0.0;           // s
  // The plant's own measurement period and the jitter of its arrivals as estimated online
  // (0: unknown, or a simulator's exact grid).
  double period = 0.0, jitter = 0.0;  // s
  bool ok = true;             // false: the plant failed (fault, lost link); see `error`
  std::string error;
};

class Plant {
 public:
  virtual ~Plant() = default;
  virtual std::string name() const = 0;

  // Puts the plant at the start of a run and returns the first measurement. A simulator
  // places the robot at `start`; a robot resets its odometry and reports poses in a frame
  // in which it stands at `start`.
  virtual Measurement reset(const Pose& start) = 0;

  // Applies `u` for one sample time `dt` and returns the measurement at its end. The
  // caller guarantees u is finite and inside the bounds (21); a plant that talks to
  // hardware checks again, because a command must never leave them.
  virtual Measurement step(const Control& u, double dt) = 0;

  // Brings the robot to a standstill (zero velocities). Safe to call at any time, from
  // any thread, any number of times.
  virtual void stop() noexcept = 0;

  // The last thing a program does with the plant before it exits at once (a second Ctrl-C):
  // stop(), and for a robot the rest of the close sequence, returning once the stop commands
  // have left (a process that exits first takes them with it). Any thread.
  virtual void shutdown() noexcept { stop(); }

  // True when step() itself takes dt of wall-clock time (a real robot): the runner must
  // not pace the loop a second time.
  virtual bool realTime() const { return false; }

  // The expected time from sending a command to the plant moving by it, s, when nobody
  // measured it (docs/robot.md, "Timing of the link"): what the prediction through the
  // delay uses by default. 0: commands act at once.
  virtual double defaultCommandDelay(double dt) const {
    (void)dt;
    return 0.0;
  }
};

}  // namespace wmr
