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
  return o;
}

std::unique_ptr<Controller> makeController(const Scenario& s, const SolverOptions& options,
                                           int substeps) {
  if (!isSolver(options.solver)) {
    std::string names;
    for (const std::string_view n : kSolvers) names += (names.empty() ? "" : " or ") + std::string(n);
    throw std::invalid_argument("NMPC: the solver must be " + names + ", not \"" + options.solver + "\"");
  }
  if (options.solver == "riccati")
    return std::make_unique<RiccatiController>(ocpSettings(s, substeps), options);
  return std::make_unique<NmpcController>(ocpSettings(s, substeps), options);
}

}  // namespace wmr
