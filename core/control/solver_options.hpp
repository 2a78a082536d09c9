#pragma once
// How a step's optimal control problem is solved, as every solver reads it: which solver,
// its tolerance and iteration limit, the time limit and the warm start. Each solver's own
// settings sit in its folder (core/nmpc/ipopt_settings.hpp, core/riccati/
// riccati_settings.hpp); core/settings/solver_settings.hpp holds all three for a run.
#include <algorithm>
#include <array>
#include <optional>
#include <string_view>

namespace wmr {

// The solvers core offers. The default is the structured solver: from 2000 random cold
// starts of the region design it fails 1 step in 1 loop where Ipopt fails 1005 in 15, and it
// is 20-50 times faster; on the equality design it fails 9 of 400 starts where Ipopt parks,
// Ipopt none where it parks (docs/performance.md, "The default solver"). Ipopt is the
// reference.
enum class SolverKind {
  Riccati,  // core/riccati: the structured interior point method, a Riccati recursion per Newton step
  Ipopt,    // core/nmpc: the same problem through Ipopt
};

// The one table of the solvers' names, as files, logs, flags and the GUI spell them; the
// default first.
inline constexpr std::array<std::pair<SolverKind, std::string_view>, 2> kSolverNames = {{
    {SolverKind::Riccati, "riccati"},
    {SolverKind::Ipopt, "ipopt"},
}};

// The names alone, in the table's order, for lists, menus and messages.
inline constexpr std::array<std::string_view, kSolverNames.size()> kSolverNameList = [] {
  std::array<std::string_view, kSolverNames.size()> names{};
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = kSolverNames[i].second;
  return names;
}();

constexpr std::string_view toString(SolverKind k) {
  for (const auto& [kind, name] : kSolverNames)
    if (kind == k) return name;
  return "?";
}

constexpr std::optional<SolverKind> solverKind(std::string_view name) {
  for (const auto& [kind, n] : kSolverNames)
    if (n == name) return kind;
  return std::nullopt;
}

struct SolverOptions {
  SolverKind solver = SolverKind::Riccati;
  double tolerance = 1e-6;  // on the dual residual and the complementarity (Ipopt's `tol`)
  int maxIterations = 100;  // per solve from one start (Ipopt's `max_iter`)
  // Time limit per solve (wall clock, checked every iteration), s. > 0: that limit in every
  // run, so the results depend on the machine's speed and load. <= 0 (the default): in a run
  // that keeps a real-time schedule (`realTime`) 80 % of dt, so that a step never overruns
  // its deadline; otherwise none, and the iteration limit alone ends a solve, so that the
  // same run gives the same control on every machine (docs/theory.md).
  double timeLimit = 0.0;
  // The run keeps a real-time schedule: a robot (the runner sets it for a real-time plant)
  // or a run paced to the wall clock (`run --paced`).
  bool realTime = false;
  bool warmStart = true;  // from the previous plan shifted by one step, primal and dual

  // The longest limit that still means one: longer means none (an hour; also the top of the
  // scenario files' and the fields' range, limits::kTimeLimit). Capping keeps the conversion
  // to the clock's nanoseconds from overflowing (1e10 s made the deadline negative).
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
};

}  // namespace wmr
