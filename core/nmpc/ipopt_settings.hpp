#pragma once
// What a user may choose of Ipopt beyond the options every solver reads (core/control/
// solver_options.hpp): the KKT solver, an options file of the user's, the console's output.
// Plain data: the files, the CLI and the GUI hold it without Ipopt's headers.
#include <algorithm>
#include <array>
#include <string>
#include <string_view>

namespace wmr {

// The KKT solvers core offers, the default first: "ldl", the stage-ordered LDL^T of
// core/nmpc/kkt_ldl.hpp (handed to Ipopt by core/nmpc/kkt_route.hpp), or "mumps", Debian's
// sequential MUMPS (docs/performance.md compares them).
inline constexpr std::array<std::string_view, 2> kLinearSolvers = {"ldl", "mumps"};
inline bool isLinearSolver(std::string_view name) {
  return std::find(kLinearSolvers.begin(), kLinearSolvers.end(), name) != kLinearSolvers.end();
}

struct IpoptSettings {
  std::string linearSolver = "ldl";  // one of kLinearSolvers
  // A user's Ipopt options file ("name value" per line), applied over core's options;
  // empty: none. The working directory's ipopt.opt is never read.
  std::string optionsFile;
  int printLevel = 0;  // Ipopt's console output, 0..12, on standard error

  // Whether solves of different controllers may overlap in time. Debian's sequential MUMPS
  // keeps global state: on Ipopt 3.11 core serializes its solves with a lock; Ipopt 3.14
  // serializes its MUMPS calls itself, and ldl's solves never share state. (A user's
  // options file may still choose MUMPS: core's lock follows the solver in use.)
  bool solvesInParallel() const;
};

namespace nmpc {
// Checks a user's Ipopt options file (IpoptSettings::optionsFile) without solving: throws
// std::invalid_argument naming the file, the line and the option, so that a run is refused
// before its first step.
void checkIpoptOptionsFile(const std::string& path);
// The options of that file as a log records them ("tol=1e-07; max_iter=50"), or "not read: "
// and the reason.
std::string ipoptOptionsContent(const std::string& path);
}  // namespace nmpc

}  // namespace wmr
