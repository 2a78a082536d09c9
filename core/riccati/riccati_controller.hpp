#pragma once
// The stabilizing NMPC on the structured interior point solver of core/riccati: the same
// contract as NmpcController (core/nmpc/nmpc_controller.hpp): the reference unwrapped to
// the robot's heading, a warm start from the shifted plan (primal and dual), a cold start
// from the same roll-out (seeded without the terminal ingredient where it asks), the
// deadline of SolverOptions::wallClockLimit(dt), failures as SolveStatus with the previous
// plan (else a stop) as fallback, and every field of StepResult filled.
#include <chrono>
#include <memory>

#include "core/control/controller.hpp"
#include "core/nmpc/solver_options.hpp"
#include "core/ocp/ocp.hpp"
#include "core/riccati/dims.hpp"

namespace wmr::riccati {
struct IpmResult;
}

namespace wmr {

class RiccatiController final : public Controller {
 public:
  RiccatiController(const OcpSettings& settings, const SolverOptions& options = {});
  RiccatiController(Ocp ocp, const SolverOptions& options = {});
  ~RiccatiController() override;
  RiccatiController(const RiccatiController&) = delete;
  RiccatiController& operator=(const RiccatiController&) = delete;

  StepResult solve(const State& x, double t, const Reference& ref) override;
  void reset() override;
  std::string describe() const override;

  const Ocp& ocp() const;
  const SolverOptions& options() const;
  // The solver's own knobs (derived from SolverOptions; tests and benchmarks may tune them).
  const riccati::RiccatiOptions& riccatiOptions() const;
  void setRiccatiOptions(const riccati::RiccatiOptions& o);

 private:
  riccati::IpmResult converged(const State& x, std::chrono::steady_clock::time_point t0);
  double prepareNext(double t, const Reference& ref);
  struct Memory;
  std::unique_ptr<Memory> m_;
};

// SolverOptions' tolerance and iteration limit as the structured solver's options.
riccati::RiccatiOptions toRiccatiOptions(const SolverOptions& o);

}  // namespace wmr
