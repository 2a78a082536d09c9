#include "core/nmpc/ipopt_option_policy.hpp"

#include <array>
#include <string_view>

// The rules go by name first (so that they cover the options of either Ipopt version, 3.11's
// and 3.14's, without a list of each: files and output, the linear solvers this build
// lacks), then by option and value: the problem, the stopping test, core's own choices.

namespace wmr::nmpc {

namespace {

bool contains(std::string_view s, std::string_view part) { return s.find(part) != std::string_view::npos; }
bool startsWith(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
bool endsWith(std::string_view s, std::string_view p) {
  return s.size() >= p.size() && s.substr(s.size() - p.size()) == p;
}

const std::string* text(const IpoptOption& o) { return std::get_if<std::string>(&o.value); }
double number(const IpoptOption& o) {
  if (const double* d = std::get_if<double>(&o.value)) return *d;
  if (const int* i = std::get_if<int>(&o.value)) return *i;
  return 0.0;
}

// Files, libraries and output: output_file, file_print_level, file_append, option_file_name,
// print_level and every print_*, ma77_file_size (MA77 works out of core, in files),
// hsllib and pardisolib (3.14: a library to load), wsmp_write_matrix, pardiso_msglvl,
// inf_pr_output, suppress_all_output.
std::optional<std::string> outputRule(std::string_view name) {
  if (name == "print_level")
    return "Ipopt's output is --ipopt-print N in the CLI, written to standard error, never from a file";
  for (std::string_view part : {"file", "print", "output", "write", "msglvl"})
    if (contains(name, part)) return "it writes a file or changes where Ipopt's output goes";
  if (endsWith(name, "lib")) return "it names a library for Ipopt to load";
  return std::nullopt;
}

// Debian's Ipopt (3.11 and 3.14) is built with MUMPS and none of HSL, Pardiso, WSMP or
// SPRAL; naming one makes Ipopt look for a library at the first solve, fail there, and (on
// 3.11) throw INVALID_WARMSTART from the next one. On 3.11 core's ldl stands in for MA27
// (kkt_route_ipopt311.cpp) with its own ma27_* settings.
constexpr std::array<std::string_view, 10> kAbsentSolvers = {
    "ma27", "ma28", "ma57", "ma77", "ma86", "ma97", "mc19", "pardiso", "wsmp", "spral"};

std::optional<std::string> linearSolverRule(const IpoptOption& o) {
  const std::string_view name = o.name;
  if (name == "linear_solver") {
    const std::string value = text(o) ? *text(o) : std::string();
    if (value == "mumps") return std::nullopt;
    return "this Ipopt has no linear solver \"" + value +
           "\" (it has mumps; core's own is --linear-solver ldl, or \"KKT solver\" in the app)";
  }
  if (name == "linear_system_scaling" && text(o) && *text(o) == "mc19")
    return "MC19 is HSL's, which this Ipopt does not have";
  for (std::string_view s : kAbsentSolvers)
    if (startsWith(name, std::string(s) + "_"))
      return s == "ma27" ? "core's ldl takes MA27's place on Ipopt 3.11 and sets the ma27_ options itself"
                         : "it tunes " + std::string(s) + ", a linear solver this Ipopt does not have";
  return std::nullopt;
}

// The problem is core's to state (the cost (13), the model, the bounds (21), the terminal
// ingredient): options that relax, drop or reinterpret any of it would let Ipopt solve
// another problem and report it solved.
std::optional<std::string> problemRule(const IpoptOption& o) {
  const std::string_view name = o.name;
  const std::string* s = text(o);
  if (name == "obj_scaling_factor" && !(number(o) >= 1e-3 && number(o) <= 1e3))
    return number(o) <= 0.0 ? "a factor <= 0 maximises the cost instead of minimising it"
                            : "outside [1e-3, 1e3] it scales the stopping test out of meaning";
  if (name == "bound_relax_factor" && number(o) > 1e-6)
    return "above 1e-6 it relaxes the bounds (21) and the terminal constraints";
  if (name == "honor_original_bounds" && s && *s == "no")
    return "the solution could leave the bounds (21)";
  if (name == "fixed_variable_treatment" && s && *s == "relax_bounds")
    return "it relaxes the measured state x_0, which the problem fixes";
  if (endsWith(name, "_constant") && s && *s == "yes")  // hessian_, jac_c_, jac_d_, grad_f_
    return "the problem is nonlinear: its derivatives are not constant";
  if (name == "nlp_lower_bound_inf" || name == "nlp_upper_bound_inf" || name == "replace_bounds")
    return "it changes which of the problem's bounds count";
  if (name == "num_linear_variables") return "no variable of the problem enters it linearly";
  if (name == "mu_target" && number(o) != 0.0)
    return "it solves a barrier problem instead of the optimal control problem";
  if (name == "skip_finalize_solution_call") return "core reads the solution from that call";
  return std::nullopt;
}

// The stopping test: "solved" must keep meaning a solution.
std::optional<std::string> stoppingRule(const IpoptOption& o) {
  const std::string_view name = o.name;
  for (std::string_view t : {"tol", "acceptable_tol", "constr_viol_tol", "acceptable_constr_viol_tol",
                             "compl_inf_tol", "acceptable_compl_inf_tol"})
    if (name == t && number(o) > kLoosestFileTolerance)
      return "above 1e-2 \"solved\" would not mean a solution";
  if (name == "dual_inf_tol" && number(o) > 1.0) return "above 1 (Ipopt's default) \"solved\" would not mean a solution";
  if (name == "s_max" && number(o) > 100.0) return "above 100 (Ipopt's default) it scales the stopping test down";
  // The clock is --time-limit's, which the log records, so that the log can say whether a
  // run depends on the machine.
  if (name == "max_cpu_time" || name == "max_wall_time")
    return "the time limit is --time-limit (\"time limit\" in the app), which the log records";
  return std::nullopt;
}

// Choices core makes per solve (ipopt_options.cpp, startOptions) or for every solve.
std::optional<std::string> coreRule(const IpoptOption& o) {
  const std::string_view name = o.name;
  if (name == "warm_start_init_point" || name == "warm_start_entire_iterate" ||
      name == "warm_start_same_structure")
    return "core chooses the start of every solve (cold, or the shifted previous plan)";
  if (name == "sb") return "core's: Ipopt prints no banner";
  if (name == "derivative_test" && text(o) && *text(o) != "none")
    return "the derivatives are checked by tests/test_ocp_derivatives.cpp, not on every solve";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> refusalOf(const IpoptOption& option) {
  if (auto why = outputRule(option.name)) return why;
  for (auto rule : {linearSolverRule, problemRule, stoppingRule, coreRule})
    if (auto why = rule(option)) return why;
  return std::nullopt;
}

}  // namespace wmr::nmpc
