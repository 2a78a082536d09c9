#include "app/gui/plant_factory.hpp"

#include "core/simulation/simulator.hpp"

namespace wmr::gui {

std::unique_ptr<Plant> makePlant(const PlantSpec& spec) {
  return std::make_unique<Simulator>(spec.simulator);
}

}  // namespace wmr::gui
