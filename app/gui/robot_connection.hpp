#pragma once
// One connection of the app to a robot: the PioneerClient that the status line reads and
// the PioneerPlants that runs drive through it. The plants borrow the client (destroying one
// stops the robot but leaves the link open) and live here, one per input box (21), for as
// long as the connection, so that stopRobot() reaches the one a run drives: a run ending (or
// Reset) leaves the robot connected for the next run.
// Qt-free; the app's threads call connect() and close(), the GUI thread only reads.
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "core/robot/client.hpp"
#include "core/robot/endpoint.hpp"
#include "core/robot/pioneer_plant.hpp"

namespace wmr::gui {

// What the robot dialog sets for the runs on a connection (docs/robot.md, "Timing of the
// link"): the control grid, and the delay the prediction runs through.
struct RobotTiming {
  bool packetGrid = true;  // step on the k-th new SIP; false: every dt of wall clock
  enum class Delay { Peer, Fixed, Measured };
  Delay delay = Delay::Peer;  // the peer's default, `fixedDelay`, or measured at connect
  double fixedDelay = 0.2;    // s
};

class RobotConnection : public std::enable_shared_from_this<RobotConnection> {
 public:
  explicit RobotConnection(pioneer::RobotEndpoint endpoint, RobotTiming timing = {});
  // Stops the robot and closes the link (blocks for the close sequence, ~100 ms).
  ~RobotConnection();
  RobotConnection(const RobotConnection&) = delete;
  RobotConnection& operator=(const RobotConnection&) = delete;

  // Blocks until connected (up to seconds), and with RobotTiming::Delay::Measured until the
  // delay is measured (a step command at rest, PioneerPlant::measureCommandDelay); throws
  // pioneer::PioneerError with the reason.
  void connect();
  const RobotTiming& timing() const { return timing_; }
  // The delay measured at connect; none before, or when not asked for.
  std::optional<double> measuredDelay() const;
  // LinkOptions::delay for a run: the fixed or measured delay, s; negative: the peer's.
  double delayForRuns() const;
  // Stops the robot, closes the link, and refuses later runs and reconnects. Blocks;
  // idempotent.
  void close() noexcept;
  bool closed() const;

  // Zero velocities now on every plant; any thread, never blocks for I/O.
  void stopRobot() noexcept;

  // The plant for a run with these bounds. The pointer keeps the connection alive, so a
  // lane that outlives the window's link still has a client under its plant.
  std::shared_ptr<pioneer::PioneerPlant> plantFor(const InputBounds& bounds);
  // Serialises a plant's reset() (which may reconnect) against connect() and close(): the
  // client forbids connect() and close() to race.
  std::mutex& lifecycle() { return lifecycle_; }

  const pioneer::RobotEndpoint& endpoint() const { return endpoint_; }
  const pioneer::PioneerClient& client() const { return client_; }

 private:
  const pioneer::RobotEndpoint endpoint_;
  const RobotTiming timing_;
  pioneer::PioneerClient client_;  // before the plants: destroyed after them
  std::mutex lifecycle_;
  mutable std::mutex m_;
  bool closed_ = false;
  std::optional<double> measured_;
  std::vector<std::unique_ptr<pioneer::PioneerPlant>> plants_;
};

}  // namespace wmr::gui
