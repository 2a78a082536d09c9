#include "core/control/mpc_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/model/unicycle.hpp"
#include "core/problem/region_membership.hpp"

namespace wmr {

namespace {

using Clock = OcpSolver::Clock;

Ocp checked(Ocp ocp) {
  ocp.model.substeps = std::max(1, ocp.model.substeps);
  if (ocp.dims.N < 1) throw std::invalid_argument("NMPC: N must be at least 1");
  if (!ocp.terminal) throw std::invalid_argument("NMPC: the problem has no terminal ingredient");
  if (!(ocp.model.dt > 0.0) || !std::isfinite(ocp.model.dt))
    throw std::invalid_argument("NMPC: dt must be a positive finite number");
  return ocp;
}

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

MpcController::MpcController(Ocp ocp, const SolverOptions& options, const SolverMaker& makeSolver)
    : ocp_(checked(std::move(ocp))), options_(options),
      timeLimit_(options.wallClockLimit(ocp_.model.dt)), solver_(makeSolver(ocp_)),
      refs_(ocp_.dims.N + 1) {}

MpcController::~MpcController() = default;

void MpcController::reset() {
  solver_->forget();
  prepared_ = false;
  fallback_.clear();
}

void MpcController::forgetPlan() {
  solver_->forget();
  prepared_ = false;
}

std::string MpcController::describe() const {
  return "NMPC, " + std::string(wmr::describe(ocp_.design)) + ", " + solver_->name();
}

StepResult MpcController::solve(const State& x, double t, const Reference& ref) {
  // Solvers catch their own libraries' exceptions; this is for the rest of the step (memory,
  // a seed's set-up), so that no exception reaches the loop that drives the robot.
  std::string what;
  try {
    return step(x, t, ref);
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
    what = "an exception of unknown type";
  }
  StepResult r;
  r.status = SolveStatus::NumericalError;
  r.message = "the step threw: " + what;
  forgetPlan();  // the plan may be half written: the next solve starts cold
  fallback_.apply(ocp_.bounds, r);
  return r;
}

// A converged solve. Its starts, in turn while the deadline allows, until one ends the step:
//  1. the shifted plan (warm), when there is one;
//  2. the roll-out seeded by the problem without the terminal ingredient, primal and dual
//     (where the ingredient asks for it first: the region's cone (18) and its vertex);
//  3. the roll-out itself (a cold start);
//  4. the seeded start of 2, where the ingredient did not ask for it first (the terminal
//     equality from starts where the roll-out runs into the iteration limit);
//  5. the seed's plan with the barrier's cold multipliers.
// A start that fails can succeed from another one; one that fails the same way every step
// holds the robot still.
void MpcController::converge(Clock::time_point deadline) {
  const auto ends = [&](Start s) {
    const Attempt a = solver_->attempt(s);
    return a != Attempt::Unavailable && (a == Attempt::Ended || Clock::now() >= deadline);
  };
  if (options_.warmStart && solver_->hasWarmStart() && ends(Start::Warm)) return;
  const bool seedFirst = ocp_.terminal->seedsColdStart();
  if (seedFirst && ends(Start::Seeded)) return;
  if (ends(Start::RollOut)) return;
  if (!seedFirst && ends(Start::Seeded)) return;
  ends(Start::SeededPrimal);
}

StepResult MpcController::step(const State& x, double t, const Reference& ref) {
  const int N = ocp_.dims.N;
  StepResult r;

  if (const char* refused = refusalOf(ocp_, x)) {
    r.status = SolveStatus::InvalidProblem;
    r.message = refused;
    fallback_.apply(ocp_.bounds, r);
    return r;
  }

  // The real-time iteration's feedback when the step prepared is this one (same time, same
  // reference; only a solver with a real-time iteration prepares one); otherwise a converged
  // solve.
  const bool feedback = prepared_ && preparedRef_ == &ref &&
                        std::abs(t - preparedT_) <= 1e-9 * std::max(1.0, std::abs(t));
  prepared_ = false;
  // The reference over the horizon, its heading unwrapped to the robot's so that theta_e of
  // (3) is smooth along the plan; a prepared step has its own, unwrapped to the state it
  // predicted.
  if (!feedback) sampleHorizon(ref, t, ocp_.model.dt, x, refs_);

  // Waiting for another controller's solve is not part of this one's time.
  const auto lock = solver_->exclusive();
  const auto t0 = Clock::now();
  if (feedback) {
    solver_->feedback(x);
  } else {
    const auto deadline =
        t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeLimit_));
    solver_->setProblem(x, refs_, deadline);
    converge(deadline);
  }
  r.solveMs = msSince(t0);
  SolveReport report = solver_->report();
  r.status = report.status;
  r.message = std::move(report.message);
  r.iterations = report.iterations;

  const bool havePlan = solver_->plan(r);
  if (havePlan) {
    r.predictedErrors.reserve(N + 1);
    r.referenceStates.reserve(N + 1);
    for (int k = 0; k <= N; ++k) {
      r.predictedErrors.push_back(errorStateUnwrapped(r.predictedStates[k], refs_[k].pose()));
      r.referenceStates.emplace_back(refs_[k].x, refs_[k].y, refs_[k].theta);
    }
    r.terminalRegion = terminalRegionMembership(r.predictedErrors.back());  // (18) at x_e(t+T)
  }

  const bool good = r.success() && havePlan && r.predictedControls.front().allFinite() &&
                    r.cost && std::isfinite(*r.cost);
  if (good) {
    r.u = ocp_.bounds.clamp(r.predictedControls.front());
    solver_->accept();
    fallback_.remember(r.predictedControls);
    if (solver_->realTimeIteration()) {
      const auto p0 = Clock::now();
      prepared_ = solver_->prepareNext(t, ref, refs_);
      preparedT_ = t + ocp_.model.dt;
      preparedRef_ = &ref;
      r.prepareMs = msSince(p0);
    }
  } else {
    if (r.success()) {  // converged but unusable (NaN in the plan)
      r.status = SolveStatus::NumericalError;
      r.message = "the solution contains non-finite values";
    }
    fallback_.apply(ocp_.bounds, r);
    solver_->reject(refs_);
  }
  return r;
}

}  // namespace wmr
