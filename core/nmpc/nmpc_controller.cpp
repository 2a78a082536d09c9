#include "core/nmpc/nmpc_controller.hpp"

#include <stdexcept>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>

#include "core/control/fallback_plan.hpp"
#include "core/model/unicycle.hpp"
#include "core/nmpc/ipopt_solver.hpp"
#include "core/nmpc/ocp_nlp.hpp"
#include "core/nmpc/region_seed.hpp"
#include "core/nmpc/warm_start.hpp"

namespace wmr {

using nmpc::PrimalDual;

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
bool mayUseMumps(const SolverOptions& o) { return o.linearSolver == "mumps" || !o.ipoptOptionsFile.empty(); }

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

// One Ipopt application per kind of start, each with its options set once: a
// re-optimisation reuses the algorithm objects that the application's first solve built
// (the iterate initializer, cold or warm, is one of them), so a cold solve between warm ones
// rebuilds nothing and no option is set again per step.
struct StartSolver {
  std::unique_ptr<nmpc::IpoptSolver> solver;
  bool optimizedOnce = false;
};

struct NmpcController::Memory {
  Ocp ocp;
  SolverOptions options;
  double timeLimit = 0.0;  // s per solve
  StartSolver cold, warm;
  Ipopt::SmartPtr<nmpc::OcpNlp> nlp;
  // The last successful solution, shifted once per step since (the warm start), and the
  // controls of that plan still ahead of us (the fallback).
  PrimalDual previous;
  bool havePrevious = false;
  FallbackPlan fallback;
  // The problem without the terminal ingredient, whose plan seeds a cold start: first where
  // the ingredient asks for it (the region), after the roll-out has failed for any other
  // ingredient with rows (the equality), as the structured solver's chain does.
  std::optional<nmpc::RegionSeed> seed;
  bool seedFirst = false;

  bool usesMumps() const {
    if (!cold.solver || !warm.solver) return mayUseMumps(options);
    return cold.solver->usesMumps() || warm.solver->usesMumps();
  }

  void init() {
    // Capped at kLongestTimeLimit: a larger limit means "none", and the conversion to the
    // clock's nanoseconds in solve() must not overflow (1e10 s made the deadline negative).
    timeLimit = options.wallClockLimit(ocp.model.dt);
    for (const bool w : {false, true}) {
      StartSolver& k = w ? warm : cold;
      k.solver = std::make_unique<nmpc::IpoptSolver>(options);
      k.solver->set(nmpc::startOptions(w));
      k.solver->setTimeLimit(timeLimit);
    }
    nlp = new nmpc::OcpNlp(ocp);
    seedFirst = ocp.terminal->seedsColdStart();
    if (ocp.terminal->rows() > 0) seed.emplace(ocp, options);
  }
};

NmpcController::NmpcController(const OcpSettings& settings, const SolverOptions& options)
    : NmpcController(makeOcp(settings), options) {}

NmpcController::NmpcController(Ocp ocp, const SolverOptions& options)
    : m_(std::make_unique<Memory>()) {
  m_->ocp = std::move(ocp);
  m_->ocp.model.substeps = std::max(1, m_->ocp.model.substeps);
  m_->options = options;
  if (m_->ocp.dims.N < 1) throw std::invalid_argument("NMPC: N must be at least 1");
  if (!m_->ocp.terminal) throw std::invalid_argument("NMPC: the problem has no terminal ingredient");
  if (!isLinearSolver(options.linearSolver))
    throw std::invalid_argument("NMPC: the KKT solver must be ldl or mumps, not \"" +
                                options.linearSolver + "\"");
  if (!(m_->ocp.model.dt > 0.0) || !std::isfinite(m_->ocp.model.dt))
    throw std::invalid_argument("NMPC: dt must be a positive finite number");
  const auto lock = lockFor(m_->usesMumps());
  m_->init();
}

NmpcController::~NmpcController() {
  const auto lock = lockFor(m_->usesMumps());
  m_.reset();  // Ipopt and MUMPS free their state under the lock too
}

void NmpcController::reset() {
  m_->havePrevious = false;
  m_->fallback.clear();
}

std::string NmpcController::describe() const {
  return "NMPC, " + std::string(wmr::describe(m_->ocp.terminal->design())) + ", Ipopt/" +
         m_->options.linearSolver;
}

const Ocp& NmpcController::ocp() const { return m_->ocp; }
const SolverOptions& NmpcController::options() const { return m_->options; }

StepResult NmpcController::solve(const State& x, double t, const Reference& ref) {
  // Ipopt's calls catch their own exceptions (IpoptSolver::optimize); this is for the rest
  // of the step (memory, the seed's set-up), so that no exception reaches the loop that
  // drives the robot.
  std::string what;
  try {
    return solveStep(x, t, ref);
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
    what = "an exception of unknown type";
  }
  StepResult r;
  r.status = SolveStatus::NumericalError;
  r.message = "the step threw: " + what;
  m_->havePrevious = false;  // the plan may be half written: the next solve starts cold
  m_->fallback.apply(m_->ocp.bounds, r);
  return r;
}

StepResult NmpcController::solveStep(const State& x, double t, const Reference& ref) {
  Memory& m = *m_;
  const Ocp& s = m.ocp;
  const int N = s.dims.N;
  StepResult r;

  // The fallback of every failure: the next control of the last good plan, else a stop.
  const auto fallBack = [&](StepResult& res) { m.fallback.apply(s.bounds, res); };

  if (const char* refused = refusalOf(s, x)) {
    r.status = SolveStatus::InvalidProblem;
    r.message = refused;
    fallBack(r);
    return r;
  }

  // The reference over the horizon, its heading unwrapped to the robot's so that theta_e
  // is smooth along the plan (the reference itself is continuous in t).
  std::vector<ReferenceSample> refs(N + 1);
  sampleHorizon(ref, t, s.model.dt, x, refs);
  m.nlp->setProblem(x, refs);

  // Waiting for another controller's solve is not part of this one's solve time; the
  // seed of a cold solve is.
  auto ipoptLock = lockFor(m.usesMumps());
  const auto t0 = std::chrono::steady_clock::now();
  const auto deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(m.timeLimit));
  m.nlp->setDeadline(deadline);

  const bool warm = m.options.warmStart && m.havePrevious;
  StartSolver& k = warm ? m.warm : m.cold;
  Ipopt::ApplicationReturnStatus st = Ipopt::Internal_Error;
  r.iterations = 0;
  // One solve from `start`; true when it ends the step (solved, or out of time).
  const auto attempt = [&](const PrimalDual& start) {
    m.nlp->setStart(start);
    // optimize() catches whatever Ipopt throws: the step then fails with its message and
    // the fallback drives, inside (21).
    st = k.solver->optimize(m.nlp, !k.optimizedOnce);
    k.optimizedOnce = true;
    r.message = k.solver->error();
    r.iterations += k.solver->iterations();
    return st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level ||
           m.nlp->deadlineHit() || std::chrono::steady_clock::now() >= deadline;
  };
  if (warm) {
    attempt(nmpc::shifted(m.ocp, m.previous, refs));
  } else {
    // A cold start, in turn while the deadline allows, until one solves: the seeded start
    // (where the ingredient asks), the roll-out, the seeded start (where it did not). From a
    // robot at rest a start that fails fails the same way every step, and the robot stays.
    const PrimalDual roll = nmpc::coldStart(m.ocp, x, refs);
    std::optional<PrimalDual> seeded;
    bool seedTried = false;
    const auto seededStart = [&]() -> const std::optional<PrimalDual>& {
      if (!seedTried && m.seed) seeded = m.seed->solve(x, refs, roll);
      seedTried = true;
      return seeded;
    };
    bool done = m.seedFirst && seededStart() && attempt(*seeded);
    if (!done) done = attempt(roll);
    if (!done && !m.seedFirst && seededStart()) attempt(*seeded);
  }
  r.solveMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.status = mapStatus(st);
  if (r.message.empty()) r.message = describeIpopt(st);
  if (st == Ipopt::User_Requested_Stop && m.nlp->deadlineHit()) {
    r.status = SolveStatus::TimeLimit;
    r.message = "time limit of the step reached";
  }

  // The plan as Ipopt left it (the solution, or its last iterate on failure).
  const Layout L = m.nlp->layout();
  const PrimalDual& sol = m.nlp->solution();
  const bool havePlan = static_cast<int>(sol.z.size()) == L.variables();
  if (havePlan) {
    r.predictedStates.reserve(N + 1);
    r.predictedStates.push_back(x);
    for (int k = 0; k < N; ++k) {
      r.predictedControls.emplace_back(sol.z[L.u(k)], sol.z[L.u(k) + 1]);
      r.predictedStates.emplace_back(sol.z[L.x(k + 1)], sol.z[L.x(k + 1) + 1], sol.z[L.x(k + 1) + 2]);
    }
    for (int k = 0; k <= N; ++k) {
      const State& xk = r.predictedStates[k];
      r.predictedErrors.push_back(errorStateUnwrapped(xk, refs[k].pose()));
      r.referenceStates.emplace_back(refs[k].x, refs[k].y, refs[k].theta);
    }
    r.terminalRegion = terminalRegionMembership(r.predictedErrors.back());
    r.cost = m.nlp->cost(sol.z.data());
    std::vector<double> g(L.constraints()), gl(g.size()), gu(g.size());
    m.nlp->constraints(sol.z.data(), g.data());
    m.nlp->constraintBounds(gl.data(), gu.data());
    for (std::size_t i = 0; i < g.size(); ++i)
      r.constraintViolation = std::max({r.constraintViolation, gl[i] - g[i], g[i] - gu[i]});
  }

  const bool good = r.success() && havePlan && r.predictedControls.front().allFinite();
  if (good) {
    r.u = s.bounds.clamp(r.predictedControls.front());
    m.previous = sol;
    m.havePrevious = true;
    m.fallback.remember(r.predictedControls);
  } else {
    if (r.success()) {  // converged but unusable (NaN in the plan)
      r.status = SolveStatus::NumericalError;
      r.message = "the solution contains non-finite values";
    }
    fallBack(r);
    // Keep the warm start aligned with time: the stored plan is shifted at the next solve.
    if (m.havePrevious) m.previous = nmpc::shifted(m.ocp, m.previous, refs);
  }
  return r;
}

}  // namespace wmr
