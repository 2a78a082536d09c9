#pragma once
// A Pioneer 3-AT as a Plant: step() sends the control through a PioneerClient, waits out
// the sample time in wall-clock time and returns the newest odometry. Any fault stops
// the robot, disables its motors and closes the link; the plant then reports ok = false.
// Threads: reset() and step() on the run's thread; stop() and shutdown() from any thread
// (an atomic halt that step() reads, the fault under a mutex, the client's own lock).
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string_view>

#include "core/problem/input_bounds.hpp"
#include "core/robot/client.hpp"
#include "core/simulation/plant.hpp"

namespace wmr::pioneer {

// When step() returns (docs/robot.md, "Timing of the link"): after dt of wall-clock time
// since the previous step (the pose handed over is then 0 to one SIP period old, and a step
// sees one packet more or less whenever the robot's period drifts against dt), or right
// after the k-th new SIP, k = round(dt / period), so that every step sees k new packets and
// a pose a few ms old.
enum class ControlGrid { WallClock, Packets };
const char* toString(ControlGrid g);

struct PioneerPlantOptions {
  ControlGrid grid = ControlGrid::WallClock;
  // No SIP for this long is a lost connection (the client is told too, so the robot is
  // stopped even while nobody is inside step()).
  milliseconds lostTimeout{500};
  // reset(): the robot must stand still (|v|, |omega| below these) within settleTimeout
  // of the stop command before odometry is reset.
  milliseconds settleTimeout{3000};
  double restSpeed = 0.005;     // m/s
  double restTurnRate = 0.01;   // rad/s
  // reset(): the SIP must show the motors enabled within this long of ENABLE 1.
  milliseconds enableTimeout{1000};
  bool resetOdometry = true;  // SETO in reset(); off for robots that lack it
  bool stallIsFault = true;   // a stalled motor means the robot is blocked
};

class PioneerPlant final : public Plant {
 public:
  // Drives an existing client, which stays its owner's: reset() connects it again to its last
  // endpoint if needed, and the destructor stops the robot but leaves the link open.
  PioneerPlant(PioneerClient& client, InputBounds bounds, PioneerPlantOptions options = {});
  // Owns its client; the first reset() connects to `endpoint`.
  PioneerPlant(const RobotEndpoint& endpoint, InputBounds bounds, PioneerPlantOptions options = {},
               PioneerClientOptions clientOptions = {});
  // Stops the robot and disables its motors; closes the link if the plant owns the client.
  ~PioneerPlant() override;

  std::string name() const override;
  // Connects if needed, commands zero, waits for the robot to stand still, resets its
  // odometry (SETO) and from then on reports poses in the frame where it stands at
  // `start`.
  Measurement reset(const Pose& start) override;
  // Clamps u into the bounds again, quantises it inside them, sends it, and returns the
  // newest pose once dt has passed since the previous step returned.
  Measurement step(const Control& u, double dt) override;
  // Zero velocities, then ENABLE 0. Later steps report ok = false until reset().
  void stop() noexcept override;
  // stop(), then the client's close sequence (VEL 0, RVEL 0, ENABLE 0, CLOSE), returning
  // once the bytes are out, whether or not the plant owns its client.
  void shutdown() noexcept override;
  bool realTime() const override { return true; }
  // The delay of the peer the handshake named (docs/robot.md): pioneer-emu 0 (a command
  // acts from the SIP cycle it arrived in), MobileSim and AMRISim 0.15 s (a command shows
  // in the SIPs 2-3 cycles after it is sent), a robot 0.1 s.
  double defaultCommandDelay(double dt) const override;
  // Measures the delay at rest, before a run (the plant reset, not stepping): a step of
  // `speed` m/s is commanded, the time until a SIP shows the robot moving is taken, less
  // one SIP period (the motion a SIP shows began within the cycle before it), and the
  // robot is stopped again and left to settle; `tries` times, the median returned, s.
  // Throws PioneerError when the robot does not respond within 2 s.
  double measureCommandDelay(double speed = 0.1, int tries = 3);
  const PioneerPlantOptions& options() const { return opt_; }

  PioneerClient& client() { return *client_; }
  const InputBounds& bounds() const { return bounds_; }
  // The last command step() sent, in SI units as the robot executes it (zero after a
  // fault or stop()).
  Control lastCommand() const;
  // Why the plant failed; empty while it works.
  std::string fault() const;

 private:
  Measurement measure(const RobotSnapshot& s) const;
  Measurement fail(const std::string& why);
  Measurement stopped();
  std::string check(const RobotSnapshot& s) const;

  std::unique_ptr<PioneerClient> owned_;
  PioneerClient* client_;
  std::optional<RobotEndpoint> endpoint_;
  InputBounds bounds_;
  PioneerPlantOptions opt_;

  // runner thread
  Pose start_;
  Clock::time_point resetAt_, lastStepEnd_;
  std::uint64_t lastStepSequence_ = 0;  // the SIP the previous step returned
  bool running_ = false;
  RobotSnapshot last_;

  std::atomic<bool> halted_{false};
  mutable std::mutex mutex_;
  std::string fault_;
  VelocityCommand lastCommand_;
};

// The delay a peer is known for, by the name its SYNC2 reply gives (empty: not known yet),
// s: PioneerPlant::defaultCommandDelay.
double peerCommandDelay(const std::string& name);

// A plant for "tcp:HOST[:PORT]" or "serial:DEVICE[:BAUD]"; throws EndpointError with a
// message for the user when the string is malformed. Does not connect yet.
std::unique_ptr<PioneerPlant> makePioneerPlant(std::string_view address, InputBounds bounds,
                                               PioneerPlantOptions options = {},
                                               PioneerClientOptions clientOptions = {});

}  // namespace wmr::pioneer
