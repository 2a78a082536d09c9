#include "core/riccati/riccati_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/control/fallback_plan.hpp"
#include "core/model/unicycle.hpp"
#include "core/riccati/cold_start.hpp"
#include "core/riccati/ipm_solver.hpp"

namespace wmr {

using riccati::Iterate;
using riccati::IpmSolver;
using riccati::IpmStatus;

riccati::RiccatiOptions toRiccatiOptions(const SolverOptions& o) {
  riccati::RiccatiOptions r;
  r.tolerance = o.tolerance;
  r.maxIterations = o.maxIterations;
  return r;
}

namespace {

SolveStatus mapStatus(IpmStatus s) {
  switch (s) {
    case IpmStatus::Solved: return SolveStatus::Solved;
    case IpmStatus::SolvedAcceptable: return SolveStatus::SolvedAcceptable;
    case IpmStatus::IterationLimit: return SolveStatus::IterationLimit;
    case IpmStatus::TimeLimit: return SolveStatus::TimeLimit;
    case IpmStatus::Infeasible: return SolveStatus::Infeasible;
    case IpmStatus::NumericalError: break;
  }
  return SolveStatus::NumericalError;
}

}  // namespace

struct RiccatiController::Memory {
  Ocp ocp;
  SolverOptions options;
  double timeLimit = 0.0;
  std::optional<IpmSolver> solver;  // rebuilt when regularPieces changes (the rows with it)
  // The problem without the terminal ingredient, whose plan seeds a cold start: first, where
  // the ingredient asks for it (the region's cone (18) and its vertex), as
  // core/nmpc/region_seed.hpp does; after the cold roll-out has failed, for any other
  // ingredient with rows (the terminal equality from starts where that solve runs into the
  // iteration limit).
  std::optional<IpmSolver> seed;
  bool seedFirst = false;
  std::vector<ReferenceSample> refs;
  Iterate previous;  // the last good solution, shifted once per step since
  bool havePrevious = false;
  // Real-time iteration: a Newton step prepared for time preparedT of preparedRef.
  bool prepared = false;
  double preparedT = 0.0;
  const Reference* preparedRef = nullptr;
  FallbackPlan fallback;

  Memory(Ocp o, const SolverOptions& opt)
      : ocp(std::move(o)), options(opt), solver(std::in_place, ocp, toRiccatiOptions(opt)),
        refs(ocp.dims.N + 1), previous(solver->dims()) {
    timeLimit = options.wallClockLimit(ocp.model.dt);
    seedFirst = ocp.terminal->seedsColdStart();
    if (ocp.terminal->rows() > 0) seed.emplace(ocp.with(TerminalDesign::None), toRiccatiOptions(opt));
  }
};

namespace {

Ocp checked(Ocp ocp) {
  ocp.model.substeps = std::max(1, ocp.model.substeps);
  if (ocp.dims.N < 1) throw std::invalid_argument("NMPC: N must be at least 1");
  if (!ocp.terminal) throw std::invalid_argument("NMPC: the problem has no terminal ingredient");
  if (!(ocp.model.dt > 0.0) || !std::isfinite(ocp.model.dt))
    throw std::invalid_argument("NMPC: dt must be a positive finite number");
  return ocp;
}

}  // namespace

RiccatiController::RiccatiController(const OcpSettings& settings, const SolverOptions& options)
    : RiccatiController(makeOcp(settings), options) {}

RiccatiController::RiccatiController(Ocp ocp, const SolverOptions& options)
    : m_(std::make_unique<Memory>(checked(std::move(ocp)), options)) {}

RiccatiController::~RiccatiController() = default;

void RiccatiController::reset() {
  m_->havePrevious = false;
  m_->prepared = false;
  m_->fallback.clear();
}

std::string RiccatiController::describe() const {
  return "NMPC, " + std::string(wmr::describe(m_->ocp.terminal->design())) +
         (m_->options.realTimeIteration ? ", Riccati RTI" : ", Riccati IPM");
}

const Ocp& RiccatiController::ocp() const { return m_->ocp; }
const SolverOptions& RiccatiController::options() const { return m_->options; }
const riccati::RiccatiOptions& RiccatiController::riccatiOptions() const { return m_->solver->options(); }
void RiccatiController::setRiccatiOptions(const riccati::RiccatiOptions& o) {
  Memory& m = *m_;
  if (o.regularPieces != m.solver->options().regularPieces) {
    m.solver.emplace(m.ocp, o);
    m.previous = Iterate(m.solver->dims());
    m.havePrevious = false;
    m.prepared = false;
  }
  m.solver->setOptions(o);
  if (m_->seed) m_->seed->setOptions(o);
}

// A converged solve. Its starts, in turn while the deadline allows, until one solves:
//  1. the shifted plan (warm), when there is one;
//  2. the roll-out seeded by the problem without the terminal ingredient, primal and dual,
//     the barrier restarted small (where the ingredient asks: the region's cone (18));
//  3. the roll-out itself (a cold start);
//  4. the seeded start of 2, where the ingredient did not ask for it first;
//  5. the seed's plan with the barrier's cold multipliers (Ipopt's seeded start).
// A start from which the line search fails even after the roll-out restoration
// (IpmSolver::restore) can succeed from another one; one that fails the same way every
// step holds the robot still.
riccati::IpmResult RiccatiController::converged(const State& x, std::chrono::steady_clock::time_point t0) {
  Memory& m = *m_;
  const Ocp& s = m.ocp;
  const auto deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(m.timeLimit));
  Iterate& it = m.solver->iterate();
  riccati::IpmResult res;
  int iterations = 0;  // of every attempt (the seed's not counted, as on the Ipopt path)
  const auto attempt = [&](bool warm, double muStart) {
    m.solver->setProblem(x, m.refs);
    res = m.solver->solve(warm, deadline, muStart);
    res.iterations = iterations += res.iterations;
    return solved(res.status) || res.status == IpmStatus::TimeLimit ||
           std::chrono::steady_clock::now() >= deadline;
  };
  if (m.options.warmStart && m.havePrevious) {
    it = m.previous;
    riccati::shiftForWarmStart(s, m.refs, it);
    if (attempt(true, 0.0)) return res;
  }
  // The seed's solve, once per step, when a start needs it.
  bool seedSolved = false, seedTried = false;
  const auto solveSeed = [&] {
    if (!seedTried && m.seed) {
      seedTried = true;
      riccati::coldStart(s, x, m.refs, m.seed->iterate());
      m.seed->setProblem(x, m.refs);
      seedSolved = solved(m.seed->solve(false, deadline).status);
    }
    return seedSolved;
  };
  // The seed's plan and the multipliers of the rows both problems share (continuity, (21));
  // the terminal rows' multipliers, and with `duals` false all of them, are the barrier's
  // cold start (coldStart() zeroes them).
  const auto fromSeed = [&](bool duals) {
    riccati::coldStart(s, x, m.refs, it);
    const Iterate& seed = m.seed->iterate();
    it.u = seed.u, it.x = seed.x;
    if (!duals) return;
    it.lambda = seed.lambda, it.zl = seed.zl, it.zu = seed.zu;
    it.hasDuals = true;
  };
  // A barrier restarted small (muInitSeeded), not at a cold start's 0.1, keeps the seed's
  // plan: from 0.1 the first steps left it and some solves ended at the vertex of (18).
  const auto seeded = [&] {
    fromSeed(true);
    return attempt(true, m.solver->options().muInitSeeded);
  };
  if (m.seedFirst && solveSeed() && seeded()) return res;
  riccati::coldStart(s, x, m.refs, it);
  if (attempt(false, 0.0)) return res;
  if (!m.seedFirst && solveSeed() && seeded()) return res;
  if (seedSolved) {
    fromSeed(false);
    attempt(false, 0.0);
  }
  return res;
}

// The preparation phase of the next step's real-time iteration: the plan just accepted
// shifted by one step, its x_1 standing in for the next measurement, the reference at t + dt
// unwrapped to it, and the Newton system built and factored there. Its time, ms.
double RiccatiController::prepareNext(double t, const Reference& ref) {
  Memory& m = *m_;
  const auto t0 = std::chrono::steady_clock::now();
  Iterate& it = m.solver->iterate();
  const double dt = m.ocp.model.dt;
  sampleHorizon(ref, t + dt, dt, it.x[1], m.refs);
  riccati::shiftForWarmStart(m.ocp, m.refs, it);
  m.solver->setReferences(m.refs);
  m.prepared = m.solver->prepare(m.solver->options().muRti);
  m.preparedT = t + dt;
  m.preparedRef = &ref;
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

StepResult RiccatiController::solve(const State& x, double t, const Reference& ref) {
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

  const auto t0 = std::chrono::steady_clock::now();
  // The real-time iteration's feedback when the step prepared is this one (same time, same
  // reference); otherwise a converged solve.
  const bool feedback = m.options.realTimeIteration && m.prepared && m.preparedRef == &ref &&
                        std::abs(t - m.preparedT) <= 1e-9 * std::max(1.0, std::abs(t));
  m.prepared = false;
  // The reference over the horizon with its heading unwrapped to the robot's (theta_e
  // smooth along the plan), exactly as NmpcController samples it; a prepared step has its
  // own, unwrapped to the state it predicted.
  if (!feedback) sampleHorizon(ref, t, s.model.dt, x, m.refs);
  Iterate& it = m.solver->iterate();
  riccati::IpmResult res;
  if (feedback) {
    res = m.solver->feedback(x);
  } else {
    res = converged(x, t0);
  }
  r.solveMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.status = mapStatus(res.status);
  r.message = res.message;
  r.iterations = res.iterations;

  r.predictedStates.reserve(N + 1);
  r.predictedControls.reserve(N);
  for (int k = 0; k <= N; ++k) r.predictedStates.push_back(it.x[k]);
  for (int k = 0; k < N; ++k) r.predictedControls.push_back(it.u[k]);
  r.predictedErrors.reserve(N + 1);
  r.referenceStates.reserve(N + 1);
  for (int k = 0; k <= N; ++k) {
    r.predictedErrors.push_back(errorStateUnwrapped(r.predictedStates[k], m.refs[k].pose()));
    r.referenceStates.emplace_back(m.refs[k].x, m.refs[k].y, m.refs[k].theta);
  }
  r.terminalRegion = terminalRegionMembership(r.predictedErrors.back());
  r.cost = m.solver->cost();
  r.constraintViolation = m.solver->constraintViolation();

  const bool good = r.success() && r.predictedControls.front().allFinite() && std::isfinite(*r.cost);
  if (good) {
    r.u = s.bounds.clamp(r.predictedControls.front());
    m.previous = it;
    m.havePrevious = true;
    m.fallback.remember(r.predictedControls);
    if (m.options.realTimeIteration) r.prepareMs = prepareNext(t, ref);
  } else {
    if (r.success()) {
      r.status = SolveStatus::NumericalError;
      r.message = "the solution contains non-finite values";
    }
    fallBack(r);
    if (m.havePrevious) riccati::shiftForWarmStart(s, m.refs, m.previous);
  }
  return r;
}

}  // namespace wmr
