#include "core/nmpc/ipopt_options.hpp"

#include <IpUtils.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>

#include "core/nmpc/ipopt_clock.hpp"
#include "core/nmpc/ma27_adapter.hpp"

// Ipopt 3.11 times every task of every iteration with CpuTime() and SysTime(), each a
// getrusage system call: about 350 per iteration, 0.3 us each on this machine, 14-18 % of
// the median solve (docs/performance.md; callgrind does not see it: it counts no kernel
// time). Ipopt 3.12 added `timing_statistics no`; 3.11 has no switch, so
// core defines the two functions: libipopt calls them through its PLT, and the executable's
// definitions take their place. Ipopt uses them for its timing statistics and for
// max_cpu_time, which core leaves unset (its deadline is wall-clock, ocp_nlp.hpp): "CPU
// time" becomes the monotonic wall-clock time since the first call, system time 0.
namespace {
std::atomic<std::uint64_t> clockCalls{0};
}  // namespace

namespace Ipopt {

Number CpuTime() {
  static const auto origin = std::chrono::steady_clock::now();
  clockCalls.fetch_add(1, std::memory_order_relaxed);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - origin).count();
}

Number SysTime() { return 0.0; }

}  // namespace Ipopt

namespace wmr::nmpc {

std::uint64_t ipoptClockCalls() { return clockCalls.load(std::memory_order_relaxed); }

void applyCommonOptions(Ipopt::IpoptApplication& app, const SolverOptions& options) {
  auto o = app.Options();
  o->SetIntegerValue("print_level", std::clamp(options.printLevel, 0, 12));
  o->SetStringValue("sb", "yes");  // no banner
  if (options.linearSolver == "ldl") {
    registerKktLdlAsMa27();
    o->SetStringValue("linear_solver", "ma27");
    // The factorisation does not pivot, so a higher pivot tolerance cannot buy accuracy:
    // with pivtolmax = pivtol Ipopt goes straight to regularisation instead of asking for
    // the same factor again.
    o->SetNumericValue("ma27_pivtol", 1e-8);
    o->SetNumericValue("ma27_pivtolmax", 1e-8);
    o->SetNumericValue("ma27_la_init_factor", 1.0);  // the analysis asks for the exact size
    o->SetNumericValue("ma27_liw_init_factor", 1.0);
    o->SetStringValue("linear_system_scaling", "none");  // MC19 would need HSL
  } else {
    o->SetStringValue("linear_solver", options.linearSolver);
  }
  o->SetStringValue("hessian_approximation", "exact");
  o->SetStringValue("mu_strategy", "adaptive");
  o->SetStringValue("nlp_scaling_method", "none");  // the problem is well scaled in SI units
  o->SetStringValue("check_derivatives_for_naninf", "no");  // eval_* report NaN themselves
  o->SetNumericValue("tol", options.tolerance);
  o->SetNumericValue("acceptable_tol", std::max(options.tolerance * 100.0, 1e-6));
  o->SetIntegerValue("max_iter", options.maxIterations);
  // MUMPS's MC64 permutation and scaling cost more than they help on this small KKT
  // system in SI units: without them the analysis phase, which Ipopt redoes on every
  // call, takes half the time (0.28 -> 0.14 ms per call, measured with an LD_PRELOAD
  // counter around dmumps_c; docs/performance.md).
  o->SetIntegerValue("mumps_permuting_scaling", 0);
  o->SetIntegerValue("mumps_scaling", 0);
}

}  // namespace wmr::nmpc
