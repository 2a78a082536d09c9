#pragma once
// How the NMPC's optimal control problem is solved: Ipopt's knobs that a user may turn.
#include <algorithm>
#include <array>
#include <string>
#include <string_view>

namespace wmr {

struct SolverOptions {
  double tolerance = 1e-6;   // Ipopt `tol`
  int maxIterations = 100;   // Ipopt `max_iter`
  // Time limit per solve (wall clock, checked every iteration), s. > 0: that limit in every
  // run, so the results depend on the machine's speed and load. <= 0 (the default): in a run
  // that keeps a real-time schedule (`realTime`) 80 % of dt, so that a step never overruns
  // its deadline; otherwise none, and the iteration limit alone ends a solve, so that the
  // same run gives the same control on every machine (docs/theory.md).
  double timeLimit = 0.0;
  // The run keeps a real-time schedule: a robot (the runner sets it for a real-time plant)
  // or a run paced to the wall clock (`run --paced`).
  bool realTime = false;
  // The longest limit that still means one: longer means none (an hour; also the top of the
  // scenario files' and the fields' range, limits::kTimeLimit, which a test holds equal).
  // Capping keeps the conversion to the clock's nanoseconds from overflowing.
  static constexpr double kLongestTimeLimit = 3600.0;
  // The wall-clock limit of one solve of a problem sampled at dt, in s; kLongestTimeLimit
  // when there is none.
  double wallClockLimit(double dt) const {
    const double wanted = timeLimit > 0.0 ? timeLimit : realTime ? 0.8 * dt : kLongestTimeLimit;
    return std::min(wanted, kLongestTimeLimit);
  }
  // Whether a solve may be cut short by the clock, so that a run's control (not only its
  // measured times) can differ from one machine or one run to the next.
  bool dependsOnMachine() const { return timeLimit > 0.0 || realTime; }
  bool warmStart = true;     // shifted primal and dual start from the previous solve
  int printLevel = 0;        // Ipopt console output, 0..12
  // The KKT solver: "ldl", the stage-ordered LDL^T of core/nmpc/kkt_ldl.hpp (handed to
  // Ipopt by core/nmpc/kkt_route.hpp), or "mumps", Debian's sequential MUMPS (docs/performance.md compares them).
  std::string linearSolver = "ldl";
  // A user's Ipopt options file ("name value" per line), applied over core's options;
  // empty: none. The working directory's ipopt.opt is never read.
  std::string ipoptOptionsFile;
  // Which solver: "ipopt" (core/nmpc, through Ipopt) or "riccati" (core/riccati, the
  // structured interior point method with a Riccati recursion per Newton step; it reads
  // tolerance, maxIterations, timeLimit and warmStart, not the Ipopt-only fields above).
  // The default is the structured solver: from 2000 random cold starts it fails no step of
  // the region design where Ipopt fails 1444, fails as often on the equality design, and is
  // 20-50 times faster (docs/performance.md, "The default solver"). Ipopt is the reference.
  std::string solver = "riccati";
  // Riccati only: the real-time iteration (Diehl's RTI), one Newton step per sample from the
  // shifted plan, prepared after the previous control and finished by the measurement,
  // instead of a converged solve: a bounded time per step for a plan that is not converged
  // (docs/theory.md). The first step and the step after a failure are converged solves.
  bool realTimeIteration = false;

  // Whether solves of different controllers may overlap in time. Debian's sequential MUMPS
  // keeps global state: on Ipopt 3.11 core serializes its solves with a lock; Ipopt 3.14
  // serializes its MUMPS calls itself, and ldl's solves never share state. (A user's
  // options file may still choose MUMPS: core's lock follows the solver in use.)
  bool solvesInParallel() const;
};

namespace nmpc {
// Checks a user's Ipopt options file (SolverOptions::ipoptOptionsFile) without solving:
// throws std::invalid_argument naming the file, the line and the option, so that a run is
// refused before its first step.
void checkIpoptOptionsFile(const std::string& path);
// The options of that file as a log records them ("tol=1e-07; max_iter=50"), or "not read: "
// and the reason.
std::string ipoptOptionsContent(const std::string& path);
}  // namespace nmpc

// The solvers core offers (SolverOptions::solver), the default first.
inline constexpr std::array<std::string_view, 2> kSolvers = {"riccati", "ipopt"};
inline bool isSolver(std::string_view name) {
  return std::find(kSolvers.begin(), kSolvers.end(), name) != kSolvers.end();
}

// The KKT solvers core offers (SolverOptions::linearSolver), the default first.
inline constexpr std::array<std::string_view, 2> kLinearSolvers = {"ldl", "mumps"};
inline bool isLinearSolver(std::string_view name) {
  return std::find(kLinearSolvers.begin(), kLinearSolvers.end(), name) != kLinearSolvers.end();
}

}  // namespace wmr
