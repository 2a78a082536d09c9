#pragma once
// The stabilizing NMPC on Ipopt: the MPC wrapper (core/control/mpc_controller.hpp) over
// IpoptOcpSolver, which keeps what is Ipopt's own: one application per kind of start, the
// shifted primal-dual warm start, the seed problem, and the lock Debian's MUMPS needs.
#include "core/control/mpc_controller.hpp"
#include "core/nmpc/ipopt_settings.hpp"

namespace wmr {

class NmpcController final : public MpcController {
 public:
  // Throws std::invalid_argument for a problem no solver can take, an unknown KKT solver
  // or a bad options file of the user's.
  NmpcController(const OcpSettings& settings, const SolverOptions& options = {},
                 const IpoptSettings& ipopt = {});
  // Any problem, a terminal ingredient of the caller's own included.
  NmpcController(Ocp ocp, const SolverOptions& options = {}, const IpoptSettings& ipopt = {});

  const IpoptSettings& ipoptSettings() const { return ipopt_; }

 private:
  IpoptSettings ipopt_;
};

}  // namespace wmr
