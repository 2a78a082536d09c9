#include "core/nmpc/ipopt_options.hpp"

#include <IpIpoptApplication.hpp>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/nmpc/ipopt_option_policy.hpp"
#include "core/util/regular_file.hpp"

namespace wmr::nmpc {

IpoptOptions commonOptions(const SolverOptions& options, const IpoptSettings& ipopt) {
  return {
      {"print_level", std::clamp(ipopt.printLevel, 0, 12)},
      {"sb", std::string("yes")},  // no banner
      {"hessian_approximation", std::string("exact")},
      {"mu_strategy", std::string("adaptive")},
      {"nlp_scaling_method", std::string("none")},  // the problem is well scaled in SI units
      {"check_derivatives_for_naninf", std::string("no")},  // eval_* report NaN themselves
      {"tol", options.tolerance},
      {"acceptable_tol", std::max(options.tolerance * 100.0, 1e-6)},
      {"max_iter", options.maxIterations},
      // MUMPS's MC64 permutation and scaling cost more than they help on this small KKT
      // system in SI units: without them its analysis phase, which Ipopt redoes on every
      // call, takes half the time (docs/performance.md).
      {"mumps_permuting_scaling", 0},
      {"mumps_scaling", 0},
  };
}

IpoptOptions startOptions(bool warm) {
  IpoptOptions o{
      {"warm_start_init_point", std::string(warm ? "yes" : "no")},
      // Profiled (callgrind, docs/performance.md): the default quality-function oracle makes
      // extra solves and evaluations per iteration, LOQO's rule none. Measured with the ldl
      // KKT solver: quality-function saves region iterations (2.74 -> 2.09 per step on
      // forward-90) but costs more per iteration (median 0.47 -> 0.65 ms). Cold solves keep
      // the default, the more robust far from a solution (with LOQO the region design's cold
      // start on parallel-270 did not converge).
      {"mu_oracle", std::string(warm ? "loqo" : "quality-function")},
      // Near the solution one refinement solve less per iteration is safe.
      {"min_refinement_steps", warm ? 0 : 1},
      {"mu_init", warm ? 1e-4 : 0.1},
  };
  if (warm) {
    // Trust the shifted point: pushing it away from the bounds would undo the warm start.
    for (const char* name : {"warm_start_bound_push", "warm_start_bound_frac",
                             "warm_start_slack_bound_push", "warm_start_slack_bound_frac",
                             "warm_start_mult_bound_push"})
      o.push_back({name, 1e-9});
  }
  return o;
}

std::string valueText(const IpoptOption& o) {
  if (const double* d = std::get_if<double>(&o.value)) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, *d);  // shortest, read back exactly
    return std::string(buf, r.ptr);
  }
  std::ostringstream s;
  std::visit([&](const auto& v) { s << v; }, o.value);
  return s.str();
}

std::string describeOptions(const IpoptOptions& options) {
  std::string out;
  for (const IpoptOption& o : options) out += (out.empty() ? "" : "; ") + o.name + "=" + valueText(o);
  return out;
}

void applyOptions(Ipopt::IpoptApplication& app, const IpoptOptions& options,
                  const std::string& origin) {
  auto list = app.Options();
  auto registered = app.RegOptions();
  for (const IpoptOption& o : options) {
    if (!Ipopt::IsValid(registered->GetOption(o.name)))
      throw std::invalid_argument(origin + ": Ipopt has no option \"" + o.name + "\"");
    // Quietly: a refused value is reported here, with its origin, not on Ipopt's console.
    const bool ok = std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::string>)
            return list->SetStringValue(o.name, v, true, true);
          else if constexpr (std::is_same_v<T, int>)
            return list->SetIntegerValue(o.name, v, true, true);
          else
            return list->SetNumericValue(o.name, v, true, true);
        },
        o.value);
    if (!ok)
      throw std::invalid_argument(origin + ": Ipopt refuses the value \"" + valueText(o) +
                                  "\" for option \"" + o.name + "\"");
  }
}

IpoptOptions readOptionsFile(const std::string& path, Ipopt::IpoptApplication& app) {
  if (const std::string why = notARegularFile(path); !why.empty())
    throw std::invalid_argument("the Ipopt options file: " + why);
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read the Ipopt options file " + path);
  auto registered = app.RegOptions();
  IpoptOptions out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string name, value, extra;
    if (!(words >> name)) continue;
    const std::string where = path + ":" + std::to_string(number);
    if (!(words >> value)) throw std::invalid_argument(where + ": option \"" + name + "\" has no value");
    if (words >> extra)
      throw std::invalid_argument(where + ": option \"" + name + "\" has more than one value");
    const auto option = registered->GetOption(name);
    if (!Ipopt::IsValid(option)) throw std::invalid_argument(where + ": Ipopt has no option \"" + name + "\"");
    const auto bad = [&](const char* what) {
      return std::invalid_argument(where + ": option \"" + name + "\" needs " + what + ", not \"" + value + "\"");
    };
    errno = 0;
    char* end = nullptr;
    switch (option->Type()) {
      case Ipopt::OT_Integer: {
        const long v = std::strtol(value.c_str(), &end, 10);
        if (*end != '\0' || errno == ERANGE || v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) throw bad("an integer");
        out.push_back({name, static_cast<int>(v)});
        break;
      }
      case Ipopt::OT_Number: {
        const double v = std::strtod(value.c_str(), &end);
        if (*end != '\0' || errno == ERANGE || !std::isfinite(v)) throw bad("a finite number");
        out.push_back({name, v});
        break;
      }
      default: out.push_back({name, value}); break;
    }
    if (const auto why = refusalOf(out.back()))
      throw std::invalid_argument(where + ": option \"" + name + "\" is refused: " + *why +
                                  " (docs/cli.md lists what an options file may not set)");
    // Ranges and the allowed strings: Ipopt's own check, reported with the line.
    try {
      applyOptions(app, {out.back()}, where);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument(where + ": Ipopt refuses the value \"" + value + "\" for option \"" + name + "\"");
    }
  }
  return out;
}

}  // namespace wmr::nmpc
