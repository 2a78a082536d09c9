#include "core/nmpc/ipopt_ocp_solver.hpp"

#include <algorithm>
#include <mutex>

#include "core/nmpc/warm_start.hpp"

namespace wmr::nmpc {

namespace {

// Debian's Ipopt links the sequential MUMPS, which keeps global state: two solves at once on
// two threads abort the process ("DMUMPS_LOAD_INIT ... DEALLOCATE unallocated"). Ipopt 3.14
// serializes its MUMPS calls itself (a mutex in its MUMPS interface, present in Debian 13's
// build); on 3.11 every use of an Ipopt application that factors with MUMPS goes through
// this lock, so any number of controllers may run on any threads. The KKT factorisation of
// kkt_ldl keeps its state per solver object and thread, and Ipopt keeps its only global,
// the change counter of its cached quantities, per thread (IpTaggedObject.hpp), so kkt_ldl
// controllers run in parallel on both versions.
std::mutex& mumpsMutex() {
  static std::mutex m;
  return m;
}

std::unique_lock<std::mutex> lockFor(bool usesMumps) {
  if (!usesMumps || nmpc::KktRoute::ipoptSerializesMumps()) return {};
  return std::unique_lock(mumpsMutex());
}

// Whether the options could make this controller use MUMPS, before its solver exists: the
// KKT setting, or a user's options file (read by the solver, which knows for sure).
bool mayUseMumps(const IpoptSettings& o) { return o.linearSolver == "mumps" || !o.optionsFile.empty(); }

SolveStatus mapStatus(Ipopt::ApplicationReturnStatus st) {
  using A = Ipopt::ApplicationReturnStatus;
  if (nmpc::KktRoute::isTimeLimit(st)) return SolveStatus::TimeLimit;
  switch (st) {
    case A::Solve_Succeeded: return SolveStatus::Solved;
    case A::Solved_To_Acceptable_Level: return SolveStatus::SolvedAcceptable;
    case A::Infeasible_Problem_Detected: return SolveStatus::Infeasible;
    case A::Maximum_Iterations_Exceeded: return SolveStatus::IterationLimit;
    case A::Invalid_Problem_Definition:
    case A::Invalid_Option:
    case A::Invalid_Number_Detected: return SolveStatus::InvalidProblem;
    default: return SolveStatus::NumericalError;
  }
}

const char* describeIpopt(Ipopt::ApplicationReturnStatus st) {
  using A = Ipopt::ApplicationReturnStatus;
  switch (st) {
    case A::Solve_Succeeded: return "Ipopt: optimal solution found";
    case A::Solved_To_Acceptable_Level: return "Ipopt: solved to acceptable level";
    case A::Infeasible_Problem_Detected: return "Ipopt: converged to a point of local infeasibility";
    case A::Search_Direction_Becomes_Too_Small: return "Ipopt: search direction too small";
    case A::Diverging_Iterates: return "Ipopt: iterates diverging";
    case A::User_Requested_Stop: return "Ipopt: stopped by the user";
    case A::Feasible_Point_Found: return "Ipopt: feasible point found";
    case A::Maximum_Iterations_Exceeded: return "Ipopt: maximum number of iterations exceeded";
    case A::Restoration_Failed: return "Ipopt: restoration phase failed";
    case A::Error_In_Step_Computation: return "Ipopt: error in step computation";
    case A::Maximum_CpuTime_Exceeded: return "Ipopt: maximum CPU time exceeded";
    case A::Not_Enough_Degrees_Of_Freedom: return "Ipopt: not enough degrees of freedom";
    case A::Invalid_Problem_Definition: return "Ipopt: invalid problem definition";
    case A::Invalid_Option: return "Ipopt: invalid option";
    case A::Invalid_Number_Detected: return "Ipopt: NaN or Inf in a function or derivative";
    default:
      return nmpc::KktRoute::isTimeLimit(st) ? "Ipopt: time limit reached" : "Ipopt: internal error";
  }
}

}  // namespace

IpoptOcpSolver::IpoptOcpSolver(const Ocp& ocp, const SolverOptions& options,
                               const IpoptSettings& ipopt, double timeLimit)
    : ocp_(ocp), ipopt_(ipopt) {
  const auto lock = lockFor(usesMumps());
  for (const bool w : {false, true}) {
    StartSolver& k = w ? warm_ : cold_;
    k.solver = std::make_unique<IpoptSolver>(options, ipopt_);
    k.solver->set(startOptions(w));
    k.solver->setTimeLimit(timeLimit);
  }
  nlp_ = new OcpNlp(ocp_);
  if (ocp_.terminal->rows() > 0) seed_.emplace(ocp_, options, ipopt_);
}

IpoptOcpSolver::~IpoptOcpSolver() {
  const auto lock = lockFor(usesMumps());
  // Ipopt and MUMPS free their state under the lock too.
  seed_.reset();
  cold_.solver.reset();
  warm_.solver.reset();
  nlp_ = nullptr;
}

bool IpoptOcpSolver::usesMumps() const {
  if (!cold_.solver || !warm_.solver) return mayUseMumps(ipopt_);
  return cold_.solver->usesMumps() || warm_.solver->usesMumps();
}

std::unique_lock<std::mutex> IpoptOcpSolver::exclusive() { return lockFor(usesMumps()); }

void IpoptOcpSolver::setProblem(const State& x, const std::vector<ReferenceSample>& refs,
                                Clock::time_point deadline) {
  x_ = x;
  refs_ = &refs;
  deadline_ = deadline;
  nlp_->setProblem(x, refs);
  nlp_->setDeadline(deadline);
  roll_.reset();
  seeded_.reset();
  seedTried_ = false;
  status_ = Ipopt::Internal_Error;
  error_.clear();
  iterations_ = 0;
}

// The seed's plan from the roll-out, solved once per step when a start asks for it.
const std::optional<PrimalDual>& IpoptOcpSolver::seeded() {
  if (!seedTried_ && seed_) {
    if (!roll_) roll_ = coldStart(ocp_, x_, *refs_);
    seeded_ = seed_->solve(x_, *refs_, *roll_);
  }
  seedTried_ = true;
  return seeded_;
}

Attempt IpoptOcpSolver::attempt(Start start) {
  const bool warm = start == Start::Warm;
  switch (start) {
    case Start::Warm: nlp_->setStart(shifted(ocp_, previous_, *refs_)); break;
    case Start::Seeded:
      if (!seeded()) return Attempt::Unavailable;
      nlp_->setStart(*seeded_);
      break;
    case Start::RollOut:
      if (!roll_) roll_ = coldStart(ocp_, x_, *refs_);
      nlp_->setStart(*roll_);
      break;
    case Start::SeededPrimal: return Attempt::Unavailable;  // Seeded is primal already
  }
  StartSolver& k = warm ? warm_ : cold_;
  // optimize() catches whatever Ipopt throws: the step then fails with its message and the
  // fallback drives, inside (21).
  status_ = k.solver->optimize(nlp_, !k.optimizedOnce);
  k.optimizedOnce = true;
  error_ = k.solver->error();
  iterations_ += k.solver->iterations();
  const bool ended = status_ == Ipopt::Solve_Succeeded ||
                     status_ == Ipopt::Solved_To_Acceptable_Level || nlp_->deadlineHit();
  return ended ? Attempt::Ended : Attempt::Failed;
}

SolveReport IpoptOcpSolver::report() const {
  SolveReport r{mapStatus(status_), error_.empty() ? describeIpopt(status_) : error_, iterations_};
  if (status_ == Ipopt::User_Requested_Stop && nlp_->deadlineHit()) {
    r.status = SolveStatus::TimeLimit;
    r.message = "time limit of the step reached";
  }
  return r;
}

// The plan as Ipopt left it (the solution, or its last iterate on failure).
bool IpoptOcpSolver::plan(StepResult& r) const {
  const int N = ocp_.dims.N;
  const Layout L = nlp_->layout();
  const PrimalDual& sol = nlp_->solution();
  if (static_cast<int>(sol.z.size()) != L.variables()) return false;
  r.predictedStates.reserve(N + 1);
  r.predictedControls.reserve(N);
  r.predictedStates.push_back(x_);
  for (int k = 0; k < N; ++k) {
    r.predictedControls.emplace_back(sol.z[L.u(k)], sol.z[L.u(k) + 1]);
    r.predictedStates.emplace_back(sol.z[L.x(k + 1)], sol.z[L.x(k + 1) + 1], sol.z[L.x(k + 1) + 2]);
  }
  r.cost = nlp_->cost(sol.z.data());
  std::vector<double> g(L.constraints()), gl(g.size()), gu(g.size());
  nlp_->constraints(sol.z.data(), g.data());
  nlp_->constraintBounds(gl.data(), gu.data());
  for (std::size_t i = 0; i < g.size(); ++i)
    r.constraintViolation = std::max({r.constraintViolation, gl[i] - g[i], g[i] - gu[i]});
  return true;
}

void IpoptOcpSolver::accept() {
  previous_ = nlp_->solution();
  havePrevious_ = true;
}

// Keeps the warm start aligned with time: the stored plan is shifted at the next solve.
void IpoptOcpSolver::reject(const std::vector<ReferenceSample>& refs) {
  if (havePrevious_) previous_ = shifted(ocp_, previous_, refs);
}

}  // namespace wmr::nmpc
