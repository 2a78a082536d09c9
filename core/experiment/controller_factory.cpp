#include "core/experiment/controller_factory.hpp"

#include <stdexcept>

#include "core/nmpc/nmpc_controller.hpp"
#include "core/riccati/riccati_controller.hpp"

namespace wmr {

OcpSettings ocpSettings(const Scenario& s, int substeps) {
  OcpSettings o;
  o.design = s.design;
  o.dt = s.dt;
  o.dims.N = s.N;
  o.substeps = substeps;
  o.weights = s.weights;
  o.bounds = s.bounds;
  o.parameters = s.extra;
  return o;
}

std::unique_ptr<Controller> makeController(const Scenario& s, const SolverSettings& settings,
                                           int substeps) {
  switch (settings.solver) {
    case SolverKind::Riccati:
      return std::make_unique<RiccatiController>(ocpSettings(s, substeps), settings, settings.riccati);
    case SolverKind::Ipopt:
      return std::make_unique<NmpcController>(ocpSettings(s, substeps), settings, settings.ipopt);
  }
  throw std::logic_error("makeController: a solver kind without a controller");
}

}  // namespace wmr
