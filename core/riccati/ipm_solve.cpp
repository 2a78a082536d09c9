// The iteration of IpmSolver: start, barrier rule, Newton step, fraction to the boundary,
// line search (line_search.hpp), multiplier update, restoration. The functions it calls live
// in ipm_solver.cpp, the terminal pieces in ipm_pieces.cpp.
#include <algorithm>
#include <cmath>

#include "core/riccati/ipm_solver.hpp"

namespace wmr::riccati {

namespace {

// How far a slack may be pushed into the interior (Ipopt's bound_push / bound_frac).
double push(double bound, double range, double kappa) {
  return std::min(kappa * std::max(1.0, std::abs(bound)), 0.5 * kappa * range);
}

// Largest alpha in (0, 1] keeping v + alpha dv >= (1 - tau) v for v > 0.
double toBoundary(double v, double dv, double tau, double alpha) {
  return dv < 0.0 ? std::min(alpha, -tau * v / dv) : alpha;
}

IpmResult& ended(IpmResult& res, IpmStatus status, const char* message) {
  res.status = status;
  res.message = message;
  return res;
}

}  // namespace

// A cold start: the roll-out's controls pushed into (21), bound multipliers mu / slack, the
// slacks of the terminal inequalities from their rows (pushed positive), y = mu / s, lambda
// and nu zero. A warm start keeps the shifted multipliers (floored, so that no product
// z slack starts at zero) and pushes only by warmStartBoundPush, like Ipopt's warm start
// options.
void IpmSolver::initialize(bool warm, double mu) {
  const double kappa = warm ? o_.warmStartBoundPush : o_.boundPush;
  const bool keep = warm && it_.hasDuals;
  // A kept multiplier within a factor kappaSigma of mu / slack; a missing one (not
  // positive: a row the previous solve did not have) mu / slack.
  const double kS = o_.kappaSigma;
  const auto startDual = [&](double z, double slack) {
    return keep && z > 0.0 ? std::clamp(z, mu / (kS * slack), kS * mu / slack) : mu / slack;
  };
  for (int k = 0; k < d_.N; ++k)
    for (int i = 0; i < 2; ++i) {
      const double p = push(lo_(i), hi_(i) - lo_(i), kappa), q = push(hi_(i), hi_(i) - lo_(i), kappa);
      double& u = it_.u[k](i);
      u = std::clamp(std::isfinite(u) ? u : 0.0, lo_(i) + p, hi_(i) - q);
      const double sl = u - lo_(i), su = hi_(i) - u;
      it_.zl[k](i) = startDual(it_.zl[k](i), sl);
      it_.zu[k](i) = startDual(it_.zu[k](i), su);
    }
  TermVec h;
  fn_.terminalRows(it_.x[d_.N], refs_[d_.N], h);
  for (int j = 0; j < d_.ni; ++j) {
    const double dj = inSign_[j] * (h(inRow_[j]) - inBound_[j]);
    // A restarted multiplier (a seeded start) needs its slack away from zero: y = mu / s.
    const bool kept = keep && it_.y(j) > 0.0;
    it_.s(j) = std::max(std::isfinite(dj) ? dj : 0.0, kept ? 1e-8 : 1e-2);
    it_.y(j) = startDual(it_.y(j), it_.s(j));
  }
  if (!keep) {
    for (Vec3& l : it_.lambda) l.setZero();
    it_.nu.setZero();
  }
}

void IpmSolver::stepLengths(double tau, double& aP, double& aD) const {
  aP = aD = 1.0;
  for (int k = 0; k < d_.N; ++k)
    for (int i = 0; i < 2; ++i) {
      const double du = sol_.du[k](i);
      aP = toBoundary(it_.u[k](i) - lo_(i), du, tau, aP);
      aP = toBoundary(hi_(i) - it_.u[k](i), -du, tau, aP);
      aD = toBoundary(it_.zl[k](i), dzl_[k](i), tau, aD);
      aD = toBoundary(it_.zu[k](i), dzu_[k](i), tau, aD);
    }
  for (int j = 0; j < d_.ni; ++j) {
    aP = toBoundary(it_.s(j), ds_(j), tau, aP);
    aD = toBoundary(it_.y(j), dy_(j), tau, aD);
  }
}

// The step: primal (from trial_, the point alpha along the Newton step) and the equality
// multipliers with alpha, bound multipliers with the dual step aD, then kept within a factor
// kappaSigma of mu / slack.
void IpmSolver::takeStep(double alpha, double aD, double mu) {
  const double kS = o_.kappaSigma;
  for (int k = 0; k < d_.N; ++k) {
    it_.u[k] = trial_.u[k];
    it_.x[k + 1] = trial_.x[k + 1];
    it_.lambda[k] += alpha * (sol_.lambda[k] - it_.lambda[k]);
    for (int i = 0; i < 2; ++i) {
      const double sl = it_.u[k](i) - lo_(i), su = hi_(i) - it_.u[k](i);
      it_.zl[k](i) = std::clamp(it_.zl[k](i) + aD * dzl_[k](i), mu / (kS * sl), kS * mu / sl);
      it_.zu[k](i) = std::clamp(it_.zu[k](i) + aD * dzu_[k](i), mu / (kS * su), kS * mu / su);
    }
  }
  it_.nu += alpha * (sol_.nu - it_.nu);
  it_.s = trial_.s;
  for (int j = 0; j < d_.ni; ++j)
    it_.y(j) = std::clamp(it_.y(j) + aD * dy_(j), mu / (kS * it_.s(j)), kS * mu / it_.s(j));
}

// The restoration of this problem (instead of Ipopt's restoration phase, an NLP of its
// own): the continuity rows are the only ones that can always be met, and the roll-out of
// the plan's controls from x_0 meets them exactly. The controls stay (inside (21)), the
// terminal slacks move to their rows (pushed positive), the equality multipliers restart at
// zero: their curvature terms in the exact Hessian were what made the last steps fail, and
// the next Newton step computes them afresh. False when the roll-out is not finite.
bool IpmSolver::restore(double mu) {
  for (int k = 0; k < d_.N; ++k) {
    it_.x[k + 1] = fn_.next(it_.x[k], it_.u[k]);
    if (!it_.x[k + 1].allFinite()) return false;
    it_.lambda[k].setZero();
  }
  it_.nu.setZero();
  const bool moved = pieces_.select();  // the roll-out's x_N may lie on another piece
  TermVec h;
  fn_.terminalRows(it_.x[d_.N], refs_[d_.N], h);
  const double kS = o_.kappaSigma;
  for (int j = 0; j < d_.ni; ++j) {
    it_.s(j) = std::max(inSign_[j] * (h(inRow_[j]) - inBound_[j]), 1e-2 * std::max(mu, 1e-4));
    it_.y(j) = moved ? mu / it_.s(j)
                     : std::clamp(it_.y(j), mu / (kS * it_.s(j)), kS * mu / it_.s(j));
  }
  return true;
}

IpmResult IpmSolver::solve(bool warm, std::chrono::steady_clock::time_point deadline,
                           double muStart) {
  IpmResult res = pieces_.solve(warm, deadline, muStart);
  // As Ipopt's honor_original_bounds: the plan inside the unrelaxed box (21).
  for (Vec2& u : it_.u) u = ocp_.bounds.clamp(u);
  return res;
}

IpmResult IpmSolver::iterate(bool warm, std::chrono::steady_clock::time_point deadline,
                             double muStart) {
  IpmResult res;
  double mu = start(warm, muStart);
  search_.restart();
  stall_ = {};
  int acceptableCount = 0;
  bool corrector = o_.predictorCorrector && (warm || o_.predictorCorrectorCold);
  for (int iter = 0;; ++iter) {
    res.iterations = iter;
    res.mu = mu;
    if (!evaluate(it_, true))
      return ended(res, IpmStatus::NumericalError, "NaN or Inf in a function or derivative");
    Residuals r = residuals(it_, mu);
    res.primal = r.primal, res.dual = r.dual, res.compl_ = r.compl0;
    if (stops(r, iter, deadline, acceptableCount, res)) return res;
    // With the predictor-corrector the barrier follows the iterate's complementarity each
    // step instead (predictorCorrector()).
    if (!corrector) mu = lowerBarrier(mu, r);

    buildLq(it_, mu);
    if (!factorRegularised(mu))
      return ended(res, IpmStatus::NumericalError,
                   "Riccati IPM: no regularisation made the reduced Hessians positive definite");
    if (delta_ > 0.0) ++res.regularisations;
    if (corrector) {
      mu = predictorCorrector(it_);
    } else {
      solver_.solve(lq_, sol_);
      recoverSteps(it_);
    }
    res.mu = mu;

    // Fraction to the boundary, primal (u's bounds, slacks) and dual (their multipliers).
    double aP = 1.0, aD = 1.0;
    stepLengths(std::max(o_.tauMin, 1.0 - mu), aP, aD);
    const MeritLineSearch::Step step = lineSearch(mu, r.l1, aP);
    if (!step.accepted) {
      // A corrected step the line search rejects: the monotone barrier rule from here on,
      // at this iterate's barrier.
      if (corrector) {
        corrector = false;
        continue;
      }
      if (r.primal > o_.feasTolerance && restoreOnce(mu, res)) continue;
      res.iterations = iter + 1;
      return r.primal > o_.infeasibleViolation
                 ? ended(res, IpmStatus::Infeasible,
                         "Riccati IPM: converged to a point of local infeasibility")
                 : ended(res, IpmStatus::NumericalError, "Riccati IPM: line search failed");
    }
    takeStep(step.alpha, aD, mu);

    // Local infeasibility: the rows' violation has stopped falling while well above
    // tolerance (a terminal equality out of reach).
    if (stalled(r.primal)) {
      if (restoreOnce(mu, res)) continue;
      res.iterations = iter + 1;
      return ended(res, IpmStatus::Infeasible,
                   "Riccati IPM: converged to a point of local infeasibility");
    }
  }
}

// The start and its barrier: muStart, or the warm or cold start's.
double IpmSolver::start(bool warm, double muStart) {
  double mu = muStart > 0.0 ? muStart : warm ? o_.muInitWarm : o_.muInitCold;
  initialize(warm, mu);
  if (warm && it_.hasDuals && !(muStart > 0.0)) {
    // A shifted optimum is nearly centred already: restart the barrier where its
    // complementarity is (at most muInitWarm), not higher, or the first steps undo it.
    mu = std::clamp(meanComplementarity(it_), o_.muMin, o_.muInitWarm);
  }
  it_.hasDuals = true;
  lastGoodDelta_ = 0.0;
  return mu;
}

bool IpmSolver::stops(const Residuals& r, int iter, std::chrono::steady_clock::time_point deadline,
                      int& acceptableCount, IpmResult& res) const {
  if (r.primal <= o_.feasTolerance && r.dual <= o_.tolerance * r.sd &&
      r.compl0 <= o_.tolerance * r.sc) {
    ended(res, IpmStatus::Solved, "Riccati IPM: optimal solution found");
    return true;
  }
  // Ipopt's acceptable level: where a degenerate point (at rest the linearised unicycle
  // cannot move sideways and the terminal rows' Schur block is singular) keeps the
  // residuals just above tolerance, several iterations in a row within 100 times it.
  const bool acceptable = r.primal <= o_.acceptableFeasTolerance() &&
                          r.dual <= o_.acceptableTolerance() * r.sd &&
                          r.compl0 <= o_.acceptableTolerance() * r.sc;
  acceptableCount = acceptable ? acceptableCount + 1 : 0;
  if (acceptableCount > o_.acceptableIterations || (acceptable && iter >= o_.maxIterations)) {
    ended(res, IpmStatus::SolvedAcceptable, "Riccati IPM: solved to acceptable level");
    return true;
  }
  if (iter >= o_.maxIterations) {
    ended(res, IpmStatus::IterationLimit, "Riccati IPM: maximum number of iterations exceeded");
    return true;
  }
  if (std::chrono::steady_clock::now() >= deadline) {
    ended(res, IpmStatus::TimeLimit, "time limit of the step reached");
    return true;
  }
  return false;
}

// A monotone barrier rule (Fiacco-McCormick, as Ipopt's monotone mode): once the barrier
// problem is solved to barrierTolFactor mu, mu falls superlinearly, possibly several times
// at one iterate.
double IpmSolver::lowerBarrier(double mu, Residuals& r) const {
  while (mu > o_.muMin &&
         std::max({r.primal, r.dual / r.sd, r.complMu / r.sc}) <= o_.barrierTolFactor * mu) {
    mu = std::max(o_.muMin,
                  std::min(o_.muLinearDecrease * mu, std::pow(mu, o_.muSuperlinearPower)));
    r = residuals(it_, mu);
  }
  return mu;
}

MeritLineSearch::Step IpmSolver::lineSearch(double mu, double l1, double aP) {
  MeritLineSearch::Start start;
  start.slope = barrierSlopeAndGradient(it_, mu);
  meritPartsEvaluated(it_, mu, start.phi, start.theta);
  const auto trial = [&](double alpha, double& phi, double& theta) {
    for (int k = 0; k < d_.N; ++k) {
      trial_.u[k] = it_.u[k] + alpha * sol_.du[k];
      trial_.x[k + 1] = it_.x[k + 1] + alpha * sol_.dx[k + 1];
    }
    trial_.x[0] = it_.x[0];
    trial_.s = it_.s + alpha * ds_;
    return meritParts(trial_, mu, phi, theta);
  };
  const auto curvature = [&] { return solver_.curvature(lq_, sol_); };
  return search_.search(mu, start, aP, l1, tinyStep(), trial, curvature);
}

// As Ipopt's tiny step: a step below the precision of the iterate is taken whole.
bool IpmSolver::tinyStep() const {
  double stepNorm = 0.0, pointNorm = 1.0;
  for (int k = 0; k < d_.N; ++k) {
    stepNorm = std::max({stepNorm, sol_.du[k].lpNorm<Eigen::Infinity>(),
                         sol_.dx[k + 1].lpNorm<Eigen::Infinity>()});
    pointNorm = std::max({pointNorm, it_.u[k].lpNorm<Eigen::Infinity>(),
                          it_.x[k + 1].lpNorm<Eigen::Infinity>()});
  }
  return stepNorm <= o_.tinyStep * pointNorm;
}

// Where the line search fails, or the violation stalls, the roll-out restores the continuity
// rows and the iteration goes on from there with a new filter.
bool IpmSolver::restoreOnce(double mu, IpmResult& res) {
  if (res.restorations >= o_.maxRestorations || !restore(mu)) return false;
  ++res.restorations;
  search_.forgetFilter();
  stall_ = {};
  return true;
}

bool IpmSolver::stalled(double primal) {
  if (++stall_.count < o_.stallIterations) return false;
  if (stall_.ref >= 0.0 && primal > o_.infeasibleViolation && primal > o_.stallRatio * stall_.ref)
    return true;
  stall_.ref = primal;
  stall_.count = 0;
  return false;
}

}  // namespace wmr::riccati
