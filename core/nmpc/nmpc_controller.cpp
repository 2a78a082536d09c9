#include "core/nmpc/nmpc_controller.hpp"

#include <stdexcept>

#include "core/nmpc/ipopt_ocp_solver.hpp"

namespace wmr {

NmpcController::NmpcController(const OcpSettings& settings, const SolverOptions& options,
                               const IpoptSettings& ipopt)
    : NmpcController(makeOcp(settings), options, ipopt) {}

NmpcController::NmpcController(Ocp ocp, const SolverOptions& options, const IpoptSettings& ipopt)
    : MpcController(std::move(ocp), options,
                    [&](const Ocp& o) {
                      if (!isLinearSolver(ipopt.linearSolver))
                        throw std::invalid_argument("NMPC: the KKT solver must be ldl or mumps, not \"" +
                                                    ipopt.linearSolver + "\"");
                      return std::make_unique<nmpc::IpoptOcpSolver>(
                          o, options, ipopt, options.wallClockLimit(o.model.dt));
                    }),
      ipopt_(ipopt) {}

}  // namespace wmr
