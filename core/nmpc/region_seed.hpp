#pragma once
// A cold start for a terminal ingredient that asks for one (TerminalIngredient::
// seedsColdStart(): the terminal region). Rolled out toward the goal, a cold start
// ends at the vertex of the cone (18), where both region constraints are active with
// vanishing gradients; Ipopt then often fails to converge (parallel-270, parallel-0 at
// N = 60). Solving the same problem without terminal ingredients first gives a start whose
// terminal state lies off the vertex. Used only for cold solves: warm solves do not need it.
// The wrapper also tries it after a failed cold roll-out of the terminal equality
// (core/control/mpc_controller.cpp).
#include <optional>

#include "core/nmpc/ipopt_solver.hpp"
#include "core/nmpc/ocp_nlp.hpp"
#include "core/control/solver_options.hpp"
#include "core/nmpc/ipopt_settings.hpp"

namespace wmr::nmpc {

class RegionSeed {
 public:
  RegionSeed(const Ocp& ocp, const SolverOptions& options, const IpoptSettings& ipopt);
  // The primal solution of the no-terminal problem from `start`, or nothing when that
  // solve failed too. The caller holds the MUMPS lock where one is needed.
  std::optional<PrimalDual> solve(const State& x0, const std::vector<ReferenceSample>& refs,
                                  const PrimalDual& start);

 private:
  IpoptSolver solver_;
  Ipopt::SmartPtr<OcpNlp> nlp_;
};

}  // namespace wmr::nmpc
