#include "core/nmpc/ipopt_solver.hpp"

#include <IpSolveStatistics.hpp>
#include <stdexcept>

namespace wmr::nmpc {

namespace {

Ipopt::SmartPtr<Ipopt::IpoptApplication> newApplication(bool console) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(console, false);
  return app;
}

// A user's file, read and checked by an application without a console: Ipopt's own
// complaint about a refused value would otherwise go to stdout, beside core's error.
IpoptOptions readUserOptions(const std::string& path) {
  auto quiet = newApplication(false);
  return readOptionsFile(path, *quiet);
}

void initialize(Ipopt::IpoptApplication& app) {
  // An empty file name: Ipopt reads no options file at all. Initialize() would read
  // ./ipopt.opt from whatever directory the program was started in, and values from that
  // file cannot be overwritten afterwards.
  if (app.Initialize(std::string()) != Ipopt::Solve_Succeeded)
    throw std::runtime_error("Ipopt failed to initialise");
}

}  // namespace

IpoptSolver::IpoptSolver(const SolverOptions& options) : app_(newApplication(true)) {
  if (!isLinearSolver(options.linearSolver))
    throw std::invalid_argument("the KKT solver must be ldl or mumps, not \"" +
                                options.linearSolver + "\"");
  const bool ldl = options.linearSolver == "ldl";
  route_ = std::make_unique<KktRoute>(ldl);
  applyOptions(*app_, commonOptions(options), "core's Ipopt options");
  applyOptions(*app_, route_->options(), "core's Ipopt options");
  if (!ldl) applyOptions(*app_, {{"linear_solver", options.linearSolver}}, "core's Ipopt options");
  if (!options.ipoptOptionsFile.empty()) {
    user_ = readUserOptions(options.ipoptOptionsFile);
    applyOptions(*app_, user_, options.ipoptOptionsFile);
  }
  std::string solver;
  app_->Options()->GetStringValue("linear_solver", solver, "");
  usesMumps_ = solver == "mumps";
  initialize(*app_);
}

IpoptSolver::~IpoptSolver() = default;

void IpoptSolver::set(const IpoptOptions& options) {
  applyOptions(*app_, options, "core's Ipopt options");
  applyOptions(*app_, user_, "the Ipopt options file");
}

void IpoptSolver::setTimeLimit(double seconds) { set(route_->timeLimit(seconds)); }

Ipopt::ApplicationReturnStatus IpoptSolver::optimize(const Ipopt::SmartPtr<Ipopt::TNLP>& nlp,
                                                     bool rebuild) {
  return route_->optimize(*app_, nlp, rebuild);
}

int IpoptSolver::iterations() const {
  auto stats = app_->Statistics();
  return Ipopt::IsValid(stats) ? stats->IterationCount() : 0;
}

void checkIpoptOptionsFile(const std::string& path) { (void)readUserOptions(path); }

}  // namespace wmr::nmpc

// Declared with SolverOptions (solver_options.hpp, which stays free of Ipopt's headers);
// defined here, where the KKT route is known.
bool wmr::SolverOptions::solvesInParallel() const {
  return linearSolver != "mumps" || nmpc::KktRoute::ipoptSerializesMumps();
}
