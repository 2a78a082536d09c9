#include "core/riccati/riccati_controller.hpp"

#include "core/riccati/riccati_ocp_solver.hpp"

namespace wmr {

riccati::RiccatiOptions toRiccatiOptions(const SolverOptions& o) {
  riccati::RiccatiOptions r;
  r.tolerance = o.tolerance;
  r.maxIterations = o.maxIterations;
  return r;
}

RiccatiController::RiccatiController(const OcpSettings& settings, const SolverOptions& options,
                                     const RiccatiSettings& own)
    : RiccatiController(makeOcp(settings), options, own) {}

RiccatiController::RiccatiController(Ocp ocp, const SolverOptions& options, const RiccatiSettings& own)
    : MpcController(std::move(ocp), options, [&](const Ocp& o) {
        return std::make_unique<riccati::RiccatiOcpSolver>(o, toRiccatiOptions(options), own);
      }) {}

const riccati::RiccatiOptions& RiccatiController::riccatiOptions() const {
  return static_cast<const riccati::RiccatiOcpSolver&>(solver()).options();
}

void RiccatiController::setRiccatiOptions(const riccati::RiccatiOptions& o) {
  auto& s = static_cast<riccati::RiccatiOcpSolver&>(solver());
  const bool rebuilt = o.regularPieces != s.options().regularPieces;
  s.setOptions(o);
  if (rebuilt) forgetPlan();
}

}  // namespace wmr
