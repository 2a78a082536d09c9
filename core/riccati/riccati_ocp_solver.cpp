#include "core/riccati/riccati_ocp_solver.hpp"

#include <cmath>

#include "core/control/fallback_plan.hpp"
#include "core/riccati/cold_start.hpp"

namespace wmr::riccati {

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

RiccatiOcpSolver::RiccatiOcpSolver(const Ocp& ocp, const RiccatiOptions& options,
                                   const RiccatiSettings& own)
    : ocp_(ocp), own_(own), solver_(std::in_place, ocp, options), previous_(solver_->dims()) {
  if (ocp.terminal->rows() > 0) seed_.emplace(ocp.withoutTerminal(), options);
}

std::string RiccatiOcpSolver::name() const {
  return own_.realTimeIteration ? "Riccati RTI" : "Riccati IPM";
}

void RiccatiOcpSolver::setOptions(const RiccatiOptions& o) {
  if (o.regularPieces != solver_->options().regularPieces) {
    solver_.emplace(ocp_, o);
    previous_ = Iterate(solver_->dims());
    havePrevious_ = false;
  }
  solver_->setOptions(o);
  if (seed_) seed_->setOptions(o);
}

void RiccatiOcpSolver::setProblem(const State& x, const std::vector<ReferenceSample>& refs,
                                  Clock::time_point deadline) {
  x_ = x;
  refs_ = &refs;
  deadline_ = deadline;
  seedTried_ = seedSolved_ = false;
  res_ = {};
  iterations_ = 0;
}

bool RiccatiOcpSolver::solveSeed() {
  if (!seedTried_ && seed_) {
    seedTried_ = true;
    coldStart(ocp_, x_, *refs_, seed_->iterate());
    seed_->setProblem(x_, *refs_);
    seedSolved_ = solved(seed_->solve(false, deadline_).status);
  }
  return seedSolved_;
}

// The seed's plan and the multipliers of the rows both problems share (continuity, (21));
// the terminal rows' multipliers, and with `duals` false all of them, are the barrier's cold
// start (coldStart() zeroes them).
void RiccatiOcpSolver::fromSeed(bool duals) {
  Iterate& it = solver_->iterate();
  coldStart(ocp_, x_, *refs_, it);
  const Iterate& seed = seed_->iterate();
  it.u = seed.u, it.x = seed.x;
  if (!duals) return;
  it.lambda = seed.lambda, it.zl = seed.zl, it.zu = seed.zu;
  it.hasDuals = true;
}

Attempt RiccatiOcpSolver::attempt(Start start) {
  Iterate& it = solver_->iterate();
  bool warm = false;
  double muStart = 0.0;
  switch (start) {
    case Start::Warm:
      it = previous_;
      shiftForWarmStart(ocp_, *refs_, it);
      warm = true;
      break;
    case Start::Seeded:
      if (!solveSeed()) return Attempt::Unavailable;
      fromSeed(true);
      // A barrier restarted small (muInitSeeded), not at a cold start's 0.1, keeps the
      // seed's plan: from 0.1 the first steps left it and some solves ended at the vertex
      // of (18).
      warm = true;
      muStart = solver_->options().muInitSeeded;
      break;
    case Start::RollOut:
      coldStart(ocp_, x_, *refs_, it);
      break;
    case Start::SeededPrimal:
      if (!solveSeed()) return Attempt::Unavailable;
      fromSeed(false);
      break;
  }
  solver_->setProblem(x_, *refs_);
  res_ = solver_->solve(warm, deadline_, muStart);
  res_.iterations = iterations_ += res_.iterations;
  return solved(res_.status) || res_.status == IpmStatus::TimeLimit ? Attempt::Ended : Attempt::Failed;
}

SolveReport RiccatiOcpSolver::report() const {
  return {mapStatus(res_.status), res_.message, res_.iterations};
}

bool RiccatiOcpSolver::plan(StepResult& r) const {
  const Iterate& it = solver_->iterate();
  const int N = ocp_.dims.N;
  r.predictedStates.assign(it.x.begin(), it.x.begin() + N + 1);
  r.predictedControls.assign(it.u.begin(), it.u.begin() + N);
  r.cost = solver_->cost();
  r.constraintViolation = solver_->constraintViolation();
  return true;
}

void RiccatiOcpSolver::accept() {
  previous_ = solver_->iterate();
  havePrevious_ = true;
}

void RiccatiOcpSolver::reject(const std::vector<ReferenceSample>& refs) {
  if (havePrevious_) shiftForWarmStart(ocp_, refs, previous_);
}

// The plan just accepted shifted by one step, its x_1 standing in for the next measurement,
// the reference at t + dt unwrapped to it, and the Newton system built and factored there.
bool RiccatiOcpSolver::prepareNext(double t, const Reference& ref, std::vector<ReferenceSample>& refs) {
  Iterate& it = solver_->iterate();
  const double dt = ocp_.model.dt;
  sampleHorizon(ref, t + dt, dt, it.x[1], refs);
  shiftForWarmStart(ocp_, refs, it);
  solver_->setReferences(refs);
  return solver_->prepare(solver_->options().muRti);
}

void RiccatiOcpSolver::feedback(const State& x) {
  iterations_ = 0;
  res_ = solver_->feedback(x);
}

}  // namespace wmr::riccati
