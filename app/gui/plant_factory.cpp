#include "app/gui/plant_factory.hpp"

#include "app/gui/robot_connection.hpp"
#include "core/robot/pioneer_plant.hpp"
#include "core/simulation/simulator.hpp"

namespace wmr::gui {

namespace {

// A run's view of the connection's PioneerPlant. Destroying it (Reset, the next run) leaves
// the plant and its link alive; only the connection closes them.
class RobotRunPlant final : public Plant {
 public:
  RobotRunPlant(std::shared_ptr<RobotConnection> robot, const InputBounds& bounds)
      : robot_(std::move(robot)), plant_(robot_->plantFor(bounds)) {}

  std::string name() const override { return plant_->name(); }

  Measurement reset(const Pose& start) override {
    // reset() reconnects after a lost link; that must not race a disconnect.
    std::lock_guard life(robot_->lifecycle());
    if (robot_->closed()) {
      Measurement m;
      m.ok = false;
      m.error = "disconnected from the robot; Robot > Connect to robot... connects again";
      return m;
    }
    return plant_->reset(start);
  }
  // A step that Stop cuts short fails ("the plant was stopped"): the runner, whose stop()
  // came first, ends the lane as stopped with the robot's last pose.
  Measurement step(const Control& u, double dt) override { return plant_->step(u, dt); }
  // No lock: a stop must reach the robot at once, whatever else is going on.
  void stop() noexcept override { plant_->stop(); }
  bool realTime() const override { return true; }
  double defaultCommandDelay(double dt) const override { return plant_->defaultCommandDelay(dt); }

 private:
  std::shared_ptr<RobotConnection> robot_;
  std::shared_ptr<pioneer::PioneerPlant> plant_;
};

}  // namespace

std::unique_ptr<Plant> makePlant(const PlantSpec& spec) {
  if (spec.robot) return std::make_unique<RobotRunPlant>(spec.robot, spec.bounds);
  return std::make_unique<Simulator>(spec.simulator);
}

}  // namespace wmr::gui
