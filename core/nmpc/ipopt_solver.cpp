#include "core/nmpc/ipopt_solver.hpp"

#include <IpException.hpp>
#include <IpSolveStatistics.hpp>
#include <stdexcept>

namespace wmr::nmpc {

namespace {

// Ipopt's console is standard error, never standard output: standard output carries the
// program's results (`run --json`), which a solver's iterations would break. Ipopt gives the
// journal named "console" the print level at Initialize(), as it does its own console.
Ipopt::SmartPtr<Ipopt::IpoptApplication> newApplication(bool console) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false, false);
  if (console) app->Jnlst()->AddFileJournal("console", "stderr", Ipopt::J_ITERSUMMARY);
  return app;
}

// Statuses after which Ipopt may not have built its algorithm objects (a linear solver
// that would not load, an option refused at build time, an exception): the next solve
// must build them again, as ReOptimizeTNLP then throws INVALID_WARMSTART.
bool mayLackAlgorithm(Ipopt::ApplicationReturnStatus st) {
  using A = Ipopt::ApplicationReturnStatus;
  return st == A::Invalid_Option || st == A::Not_Enough_Degrees_Of_Freedom ||
         st == A::Invalid_Problem_Definition || st == A::Unrecoverable_Exception ||
         st == A::NonIpopt_Exception_Thrown || st == A::Insufficient_Memory || st == A::Internal_Error;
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
  Ipopt::ApplicationReturnStatus st = Ipopt::Internal_Error;
  try {
    st = app.Initialize(std::string());
  } catch (const Ipopt::IpoptException& e) {
    throw std::runtime_error("Ipopt failed to initialise: " + e.Message());
  }
  if (st != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
}

}  // namespace

IpoptSolver::IpoptSolver(const SolverOptions& options, const IpoptSettings& ipopt)
    : app_(newApplication(true)) {
  if (!isLinearSolver(ipopt.linearSolver))
    throw std::invalid_argument("the KKT solver must be ldl or mumps, not \"" +
                                ipopt.linearSolver + "\"");
  const bool ldl = ipopt.linearSolver == "ldl";
  route_ = std::make_unique<KktRoute>(ldl);
  applyOptions(*app_, commonOptions(options, ipopt), "core's Ipopt options");
  applyOptions(*app_, route_->options(), "core's Ipopt options");
  if (!ldl) applyOptions(*app_, {{"linear_solver", ipopt.linearSolver}}, "core's Ipopt options");
  if (!ipopt.optionsFile.empty()) {
    user_ = readUserOptions(ipopt.optionsFile);
    applyOptions(*app_, user_, ipopt.optionsFile);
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
  // Every exception stops here: Ipopt's own are no std::exception, and one that escaped a
  // step would end the program with the robot connected (ReOptimizeTNLP's INVALID_WARMSTART
  // after a first solve that could not load its linear solver did).
  error_.clear();
  Ipopt::ApplicationReturnStatus st = Ipopt::Internal_Error;
  try {
    st = route_->optimize(*app_, nlp, rebuild || !built_);
  } catch (const Ipopt::IpoptException& e) {
    error_ = "Ipopt threw: " + e.Message();
    st = Ipopt::Unrecoverable_Exception;
  } catch (const std::exception& e) {
    error_ = std::string("Ipopt threw: ") + e.what();
    st = Ipopt::NonIpopt_Exception_Thrown;
  } catch (...) {
    error_ = "Ipopt threw an exception of unknown type";
    st = Ipopt::NonIpopt_Exception_Thrown;
  }
  built_ = !mayLackAlgorithm(st);
  return st;
}

int IpoptSolver::iterations() const {
  try {
    auto stats = app_->Statistics();
    return Ipopt::IsValid(stats) ? stats->IterationCount() : 0;
  } catch (...) {
    return 0;
  }
}

void checkIpoptOptionsFile(const std::string& path) { (void)readUserOptions(path); }

std::string ipoptOptionsContent(const std::string& path) {
  try {
    return describeOptions(readUserOptions(path));
  } catch (const std::exception& e) {
    return std::string("not read: ") + e.what();
  }
}

}  // namespace wmr::nmpc

// Declared with IpoptSettings (ipopt_settings.hpp, which stays free of Ipopt's headers);
// defined here, where the KKT route is known.
bool wmr::IpoptSettings::solvesInParallel() const {
  return linearSolver != "mumps" || nmpc::KktRoute::ipoptSerializesMumps();
}
