#pragma once
// The one place where the plant of a run is made. Every lane of a run (two in compare mode)
// gets its own plant from makePlant(), so that the designs never share state. A robot
// connection (PioneerPlant in core/robot) becomes a second kind of PlantSpec here; nothing
// else in the app needs to change for it.
#include <memory>

#include "core/simulation/plant.hpp"
#include "core/simulation/simulator_options.hpp"

namespace wmr::gui {

struct PlantSpec {
  SimulatorOptions simulator;  // the Simulator panel's settings
};

std::unique_ptr<Plant> makePlant(const PlantSpec& spec);

}  // namespace wmr::gui
