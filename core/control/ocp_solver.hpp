#pragma once
// What the MPC wrapper (core/control/mpc_controller.hpp) asks of a solver of the optimal
// control problem (6)-(7): take the problem of one step, solve it from one kind of start,
// hand back the plan, keep or shift its warm start. The checks, the deadline, the order of
// the starts, the fallback and the StepResult are the wrapper's, written once for every
// solver (as OCS2's MPC_BASE sits over its SolverBase).
// Threads: called only by the controller that owns it, on that controller's thread.
#include <chrono>
#include <mutex>
#include <string>
#include <vector>

#include "core/control/step_result.hpp"
#include "core/ocp/ocp.hpp"

namespace wmr {

// The starts a converged solve may try, in the wrapper's order (MpcController::converge).
enum class Start {
  Warm,          // the previous plan shifted by one step, primal and dual
  Seeded,        // the plan of the problem without terminal ingredient, with its multipliers
  RollOut,       // the controls' roll-out toward the reference, the barrier's cold start
  SeededPrimal,  // the seed's plan with the barrier's cold multipliers
};

// How one attempt ended.
enum class Attempt {
  Ended,        // solved, or out of time: the step tries no other start
  Failed,       // the next start may succeed
  Unavailable,  // there is no such start (no seed, or the seed's own solve failed)
};

// The step's outcome so far, over all of its attempts.
struct SolveReport {
  SolveStatus status = SolveStatus::NumericalError;
  std::string message;
  int iterations = 0;
};

class OcpSolver {
 public:
  using Clock = std::chrono::steady_clock;
  virtual ~OcpSolver() = default;

  // The solver in the words of Controller::describe() ("Ipopt/ldl", "Riccati IPM").
  virtual std::string name() const = 0;

  // The problem of one step: measured state x, the reference of the horizon (N + 1 samples,
  // headings unwrapped to the robot's), the deadline of the step. Clears the step's report.
  virtual void setProblem(const State& x, const std::vector<ReferenceSample>& refs,
                          Clock::time_point deadline) = 0;
  // One solve from `start`; its iterations add to the step's.
  virtual Attempt attempt(Start start) = 0;
  virtual bool hasWarmStart() const = 0;
  virtual SolveReport report() const = 0;
  // The plan of the last attempt into r: N + 1 states from x, N controls in the world
  // frame, its cost J (7) (+ (12)) and its largest constraint violation; false when the
  // attempt left no plan to read.
  virtual bool plan(StepResult& r) const = 0;

  // The plan read is the step's solution: the next step's warm start.
  virtual void accept() = 0;
  // The step failed: the stored warm start is shifted along the step's reference, so that it
  // stays aligned with time.
  virtual void reject(const std::vector<ReferenceSample>& refs) = 0;
  // The next step starts cold.
  virtual void forget() = 0;

  // Held over a whole step, waiting not counted in its time (Debian's sequential MUMPS on
  // Ipopt 3.11, which keeps global state); by default nothing.
  virtual std::unique_lock<std::mutex> exclusive() { return {}; }

  // The real-time iteration, for a solver that offers one: after an accepted step, the
  // Newton system of the next one is prepared from the shifted plan, whose x_1 stands in for
  // the next measurement, with the reference at t + dt written into refs; the next step's
  // feedback(x) then finishes it with the measurement.
  virtual bool realTimeIteration() const { return false; }
  // Whether a step was prepared (false when the plan could not be factored).
  virtual bool prepareNext(double t, const Reference& ref, std::vector<ReferenceSample>& refs) {
    (void)t, (void)ref, (void)refs;
    return false;
  }
  virtual void feedback(const State& x) { (void)x; }
};

}  // namespace wmr
