#pragma once
// The one place where the plant of a run is made. Every lane of a run (two in compare mode)
// gets its own plant from makePlant(), so that the designs never share state. With a robot
// connection in the spec the plant is that robot's PioneerPlant (one lane only: a robot
// cannot run two designs at once); without, the embedded simulator.
#include <memory>

#include "core/scenario/scenario.hpp"
#include "core/simulation/plant.hpp"
#include "core/simulation/simulator_options.hpp"

namespace wmr::gui {

class RobotConnection;

struct PlantSpec {
  SimulatorOptions simulator;  // the Simulator panel's settings
  // Set: the run drives this robot. `bounds` are the run's (21); the robot's plant clamps
  // and rounds every command inside them once more.
  std::shared_ptr<RobotConnection> robot;
  InputBounds bounds;
};

std::unique_ptr<Plant> makePlant(const PlantSpec& spec);

}  // namespace wmr::gui
