#pragma once
// Ipopt's options as data: core's choices in one table per purpose, applied by IpoptSolver,
// and a user's options file read and checked against the options Ipopt registers.
#include <string>
#include <variant>
#include <vector>

#include "core/control/solver_options.hpp"
#include "core/nmpc/ipopt_settings.hpp"

namespace Ipopt {
class IpoptApplication;
}

namespace wmr::nmpc {

struct IpoptOption {
  std::string name;
  std::variant<std::string, int, double> value;
};
using IpoptOptions = std::vector<IpoptOption>;

// What every solve of core uses, whatever the start (the KKT route's own options apart).
IpoptOptions commonOptions(const SolverOptions& options, const IpoptSettings& ipopt);
// What differs between a cold and a warm start (the shifted previous plan).
IpoptOptions startOptions(bool warm);

// Sets each option on the application; throws std::invalid_argument naming the first one
// that Ipopt does not know or whose value it refuses (`origin` says where it came from).
void applyOptions(Ipopt::IpoptApplication& app, const IpoptOptions& options,
                  const std::string& origin);

// Reads an options file in Ipopt's own format (one "name value" pair per line, '#' starts
// a comment). The value's type is Ipopt's registered type of that option, so `app` is asked;
// throws std::invalid_argument with the file, the line and the option for anything wrong,
// and for an option that a file may not set (ipopt_option_policy.hpp).
IpoptOptions readOptionsFile(const std::string& path, Ipopt::IpoptApplication& app);

// "value" as a file would say it (numbers in their shortest exact form), and the options as
// "name=value; name=value" (what a log's metadata records).
std::string valueText(const IpoptOption& option);
std::string describeOptions(const IpoptOptions& options);

}  // namespace wmr::nmpc
