#pragma once
// The stabilizing NMPC: one optimal control problem per step, solved by Ipopt, with a
// warm start from the previous plan and a safe fallback when a solve fails.
#include <memory>

#include "core/control/controller.hpp"
#include "core/ocp/ocp.hpp"
#include "core/nmpc/solver_options.hpp"

namespace wmr {

class NmpcController final : public Controller {
 public:
  NmpcController(const OcpSettings& settings, const SolverOptions& options = {});
  // Any problem, a terminal ingredient of the caller's own included.
  NmpcController(Ocp ocp, const SolverOptions& options = {});
  ~NmpcController() override;
  NmpcController(const NmpcController&) = delete;
  NmpcController& operator=(const NmpcController&) = delete;

  // Solves the problem for measured state x at time t and returns the control to apply
  // (always finite and inside (21)) with the whole plan and the solver's statistics. Never
  // throws: whatever is thrown fails the step, with its message, and the fallback applies.
  StepResult solve(const State& x, double t, const Reference& ref) override;

  // Forgets the previous plan: the next solve starts cold.
  void reset() override;
  std::string describe() const override;

  const Ocp& ocp() const;
  const SolverOptions& options() const;

 private:
  StepResult solveStep(const State& x, double t, const Reference& ref);
  struct Memory;
  std::unique_ptr<Memory> m_;
};

}  // namespace wmr
