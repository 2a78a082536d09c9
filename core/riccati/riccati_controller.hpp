#pragma once
// The stabilizing NMPC on the structured interior point solver of core/riccati: the MPC
// wrapper (core/control/mpc_controller.hpp) over RiccatiOcpSolver, which keeps what is this
// solver's own: its iterate as warm start, the seed problem without the terminal ingredient,
// the roll-out, and the real-time iteration.
#include "core/control/mpc_controller.hpp"
#include "core/riccati/dims.hpp"
#include "core/riccati/riccati_settings.hpp"

namespace wmr {

class RiccatiController final : public MpcController {
 public:
  RiccatiController(const OcpSettings& settings, const SolverOptions& options = {},
                    const RiccatiSettings& own = {});
  RiccatiController(Ocp ocp, const SolverOptions& options = {}, const RiccatiSettings& own = {});

  // The solver's own knobs (derived from SolverOptions; tests and benchmarks may tune them).
  const riccati::RiccatiOptions& riccatiOptions() const;
  void setRiccatiOptions(const riccati::RiccatiOptions& o);
};

// SolverOptions' tolerance and iteration limit as the structured solver's options.
riccati::RiccatiOptions toRiccatiOptions(const SolverOptions& o);

}  // namespace wmr
