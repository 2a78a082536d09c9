#pragma once
// The stabilizing NMPC over any solver of its optimal control problem (ocp_solver.hpp): the
// one place that checks the problem, refuses what no solver can start from, samples the
// reference over the horizon, sets the step's deadline (SolverOptions::wallClockLimit),
// walks the chain of starts, falls back on the previous plan (else a stop) when a solve
// fails, and fills every field of the StepResult. NmpcController (core/nmpc) and
// RiccatiController (core/riccati) are this with their solver.
// Threads: one call at a time on any one thread; different controllers step on different
// threads at once when SolverSettings::solvesInParallel() allows (the runner's lanes).
#include <functional>
#include <memory>
#include <vector>

#include "core/control/controller.hpp"
#include "core/control/fallback_plan.hpp"
#include "core/control/ocp_solver.hpp"
#include "core/control/solver_options.hpp"
#include "core/ocp/ocp.hpp"

namespace wmr {

class MpcController : public Controller {
 public:
  using SolverMaker = std::function<std::unique_ptr<OcpSolver>(const Ocp&)>;
  // Throws std::invalid_argument for a problem no solver can take (N < 1, no terminal
  // ingredient, dt not positive and finite), before the solver is made of it.
  MpcController(Ocp ocp, const SolverOptions& options, const SolverMaker& makeSolver);
  ~MpcController() override;
  MpcController(const MpcController&) = delete;
  MpcController& operator=(const MpcController&) = delete;

  // The control for measured x at time t (finite and inside (21)) with its plan and the
  // solver's statistics. Never throws: whatever is thrown fails the step, with its message,
  // and the fallback applies.
  StepResult solve(const State& x, double t, const Reference& ref) override;
  void reset() override;
  std::string describe() const override;

  const Ocp& ocp() const { return ocp_; }
  const SolverOptions& options() const { return options_; }

 protected:
  OcpSolver& solver() { return *solver_; }
  const OcpSolver& solver() const { return *solver_; }
  // The solver's warm start and any prepared step are gone (its algorithm changed).
  void forgetPlan();

 private:
  StepResult step(const State& x, double t, const Reference& ref);
  void converge(OcpSolver::Clock::time_point deadline);

  Ocp ocp_;  // before solver_, which keeps a reference to it
  SolverOptions options_;
  double timeLimit_ = 0.0;  // s per step
  std::unique_ptr<OcpSolver> solver_;
  std::vector<ReferenceSample> refs_;  // the horizon's reference of the current step
  FallbackPlan fallback_;
  // The real-time iteration: a step prepared for time preparedT_ of preparedRef_.
  bool prepared_ = false;
  double preparedT_ = 0.0;
  const Reference* preparedRef_ = nullptr;
};

}  // namespace wmr
