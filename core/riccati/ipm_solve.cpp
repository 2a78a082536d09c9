// The iteration of IpmSolver: start, barrier rule, Newton step, fraction to the boundary,
// merit line search, multiplier update. The pieces live in ipm_solver.cpp.
#include <algorithm>
#include <cmath>

#include "core/riccati/ipm_solver.hpp"

namespace wmr::riccati {

namespace {

constexpr double kKappaSigma = 1e10;
constexpr double kKappaEps = 10.0;

// How far a slack may be pushed into the interior (Ipopt's bound_push / bound_frac).
double push(double bound, double range, double kappa) {
  return std::min(kappa * std::max(1.0, std::abs(bound)), 0.5 * kappa * range);
}

// Largest alpha in (0, 1] keeping v + alpha dv >= (1 - tau) v for v > 0.
double toBoundary(double v, double dv, double tau, double alpha) {
  return dv < 0.0 ? std::min(alpha, -tau * v / dv) : alpha;
}

}  // namespace

// A cold start: the roll-out's controls pushed into (21), bound multipliers mu / slack, the
// slacks of the terminal inequalities from their rows (pushed positive), y = mu / s, lambda
// and nu zero. A warm start keeps the shifted multipliers (floored, so that no product
// z slack starts at zero) and pushes only by 1e-9, like Ipopt's warm start options.
void IpmSolver::initialize(bool warm, double mu) {
  const double kappa = warm ? 1e-9 : 1e-2;
  const bool keep = warm && it_.hasDuals;
  // A kept multiplier within a factor kKappaSigma of mu / slack; a missing one (not
  // positive: a row the previous solve did not have) mu / slack.
  const auto startDual = [&](double z, double slack) {
    return keep && z > 0.0 ? std::clamp(z, mu / (kKappaSigma * slack), kKappaSigma * mu / slack)
                           : mu / slack;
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
// kKappaSigma of mu / slack.
void IpmSolver::takeStep(double alpha, double aD, double mu) {
  for (int k = 0; k < d_.N; ++k) {
    it_.u[k] = trial_.u[k];
    it_.x[k + 1] = trial_.x[k + 1];
    it_.lambda[k] += alpha * (sol_.lambda[k] - it_.lambda[k]);
    for (int i = 0; i < 2; ++i) {
      const double sl = it_.u[k](i) - lo_(i), su = hi_(i) - it_.u[k](i);
      it_.zl[k](i) = std::clamp(it_.zl[k](i) + aD * dzl_[k](i), mu / (kKappaSigma * sl),
                                kKappaSigma * mu / sl);
      it_.zu[k](i) = std::clamp(it_.zu[k](i) + aD * dzu_[k](i), mu / (kKappaSigma * su),
                                kKappaSigma * mu / su);
    }
  }
  it_.nu += alpha * (sol_.nu - it_.nu);
  it_.s = trial_.s;
  for (int j = 0; j < d_.ni; ++j)
    it_.y(j) = std::clamp(it_.y(j) + aD * dy_(j), mu / (kKappaSigma * it_.s(j)),
                          kKappaSigma * mu / it_.s(j));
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
  const bool moved = selectPiece();  // the roll-out's x_N may lie on another piece
  TermVec h;
  fn_.terminalRows(it_.x[d_.N], refs_[d_.N], h);
  for (int j = 0; j < d_.ni; ++j) {
    it_.s(j) = std::max(inSign_[j] * (h(inRow_[j]) - inBound_[j]), 1e-2 * std::max(mu, 1e-4));
    it_.y(j) = moved ? mu / it_.s(j)
                     : std::clamp(it_.y(j), mu / (kKappaSigma * it_.s(j)), kKappaSigma * mu / it_.s(j));
  }
  return true;
}

IpmResult IpmSolver::solve(bool warm, std::chrono::steady_clock::time_point deadline,
                           double muStart) {
  selectPiece();
  if (pieces_) kept_ = it_;  // the start, for the other pieces
  IpmResult res = iterate(warm, deadline, muStart);
  if (pieces_) res = moveAcrossPieces(otherPieces(res, warm, deadline, muStart), deadline);
  // As Ipopt's honor_original_bounds: the plan inside the unrelaxed box (21).
  for (Vec2& u : it_.u) u = ocp_.bounds.clamp(u);
  return res;
}

IpmResult IpmSolver::iterate(bool warm, std::chrono::steady_clock::time_point deadline,
                             double muStart) {
  IpmResult res;
  const int N = d_.N;
  double mu = muStart > 0.0 ? muStart : warm ? o_.muInitWarm : o_.muInitCold;
  initialize(warm, mu);
  if (warm && it_.hasDuals && !(muStart > 0.0)) {
    // A shifted optimum is nearly centred already: restart the barrier where its
    // complementarity is (at most muInitWarm), not higher, or the first steps undo it.
    mu = std::clamp(meanComplementarity(it_), o_.muMin, o_.muInitWarm);
  }
  it_.hasDuals = true;
  lastGoodDelta_ = 0.0;
  double rho = 0.0;  // the l1 merit's penalty
  double filterMu = -1.0, thetaMax = 0.0;
  double stallRef = -1.0;  // the primal infeasibility stallIterations ago
  int stallCount = 0;
  int acceptableCount = 0;
  bool corrector = o_.predictorCorrector && (warm || o_.predictorCorrectorCold);

  for (int iter = 0;; ++iter) {
    res.iterations = iter;
    res.mu = mu;
    if (!evaluate(it_, true)) {
      res.status = IpmStatus::NumericalError;
      res.message = "NaN or Inf in a function or derivative";
      return res;
    }
    Residuals r = residuals(it_, mu);
    res.primal = r.primal, res.dual = r.dual, res.compl_ = r.compl0;
    if (r.primal <= o_.feasTolerance && r.dual <= o_.tolerance * r.sd &&
        r.compl0 <= o_.tolerance * r.sc) {
      res.status = IpmStatus::Solved;
      res.message = "Riccati IPM: optimal solution found";
      return res;
    }
    // Ipopt's acceptable level: where a degenerate point (at rest the linearised unicycle
    // cannot move sideways and the terminal rows' Schur block is singular) keeps the
    // residuals just above tolerance, several iterations in a row within 100 times it.
    const bool acceptable = r.primal <= std::max(1e-6, 100.0 * o_.feasTolerance) &&
                            r.dual <= o_.acceptableTolerance() * r.sd &&
                            r.compl0 <= o_.acceptableTolerance() * r.sc;
    acceptableCount = acceptable ? acceptableCount + 1 : 0;
    if (acceptableCount > o_.acceptableIterations || (acceptable && iter >= o_.maxIterations)) {
      res.status = IpmStatus::SolvedAcceptable;
      res.message = "Riccati IPM: solved to acceptable level";
      return res;
    }
    if (iter >= o_.maxIterations) {
      res.status = IpmStatus::IterationLimit;
      res.message = "Riccati IPM: maximum number of iterations exceeded";
      return res;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      res.status = IpmStatus::TimeLimit;
      res.message = "time limit of the step reached";
      return res;
    }
    // A monotone barrier rule (Fiacco-McCormick, as Ipopt's monotone mode): once the barrier
    // problem is solved to kKappaEps mu, mu falls superlinearly, possibly several times at
    // one iterate.
    // With the predictor-corrector the barrier follows the iterate's complementarity each
    // step instead (predictorCorrector()).
    while (!corrector && mu > o_.muMin &&
           std::max({r.primal, r.dual / r.sd, r.complMu / r.sc}) <= kKappaEps * mu) {
      mu = std::max(o_.muMin, std::min(0.2 * mu, std::pow(mu, 1.5)));
      r = residuals(it_, mu);
    }

    buildLq(it_, mu);
    if (!factorRegularised(mu)) {
      res.status = IpmStatus::NumericalError;
      res.message = "Riccati IPM: no regularisation made the reduced Hessians positive definite";
      return res;
    }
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

    const double slope0 = barrierSlopeAndGradient(it_, mu);
    double phi0 = 0.0, theta0 = 0.0;
    meritPartsEvaluated(it_, mu, phi0, theta0);
    if (mu != filterMu) {  // a new barrier problem: a new filter (Ipopt resets it too)
      filter_.clear();
      filterMu = mu;
      thetaMax = 1e4 * std::max(1.0, theta0);
    }
    const double thetaMin = 1e-4 * std::max(1.0, theta0);
    // The filter (or the l1 merit function); when the filter rejects every step length,
    // the l1 merit function once more, then the roll-out restoration (restore()).
    LineSearch mode = o_.lineSearch;
    double alpha = aP;
    bool accepted = false, fType = false;
    // A step below the precision of the iterate is taken whole (Ipopt's tiny step).
    double stepNorm = 0.0, pointNorm = 1.0;
    for (int k = 0; k < N; ++k) {
      stepNorm = std::max({stepNorm, sol_.du[k].lpNorm<Eigen::Infinity>(), sol_.dx[k + 1].lpNorm<Eigen::Infinity>()});
      pointNorm = std::max({pointNorm, it_.u[k].lpNorm<Eigen::Infinity>(), it_.x[k + 1].lpNorm<Eigen::Infinity>()});
    }
    const bool tiny = stepNorm <= 1e-13 * pointNorm;
    for (int attempt = 0; attempt < 2 && !accepted; ++attempt) {
      if (attempt == 1) {
        if (mode == LineSearch::L1Merit) break;
        mode = LineSearch::L1Merit;
        alpha = aP;
      }
      if (mode == LineSearch::L1Merit && r.l1 > 0.0) {
        // The penalty parameter large enough for a descent direction (Nocedal & Wright (18.36)).
        const double curv = std::max(0.0, solver_.curvature(lq_, sol_));
        const double need = (slope0 + 0.5 * curv) / ((1.0 - 0.1) * r.l1);
        if (rho < need) rho = need + 1e-6;
      }
      while (alpha >= o_.alphaMin) {
        for (int k = 0; k < N; ++k) {
          trial_.u[k] = it_.u[k] + alpha * sol_.du[k];
          trial_.x[k + 1] = it_.x[k + 1] + alpha * sol_.dx[k + 1];
        }
        trial_.x[0] = it_.x[0];
        trial_.s = it_.s + alpha * ds_;
        double phi = 0.0, theta = 0.0;
        if (!meritParts(trial_, mu, phi, theta)) {
          alpha *= 0.5;
          continue;
        }
        // Rounding: near a solution phi and theta change below their own precision, and a
        // comparison must not reject a step for that (Ipopt's Compare_le does the same).
        phi -= 1e-14 * std::max(1.0, std::abs(phi0));
        if (mode == LineSearch::L1Merit) {
          accepted = phi + rho * theta <=
                     phi0 + rho * theta0 + o_.armijo * alpha * std::min(slope0 - rho * theta0, 0.0);
        } else if (theta <= thetaMax && !filter_.rejects(theta, phi)) {
          // Waechter & Biegler: an objective (f-type) step when the violation is small and
          // the predicted decrease dominates it, Armijo on phi then; otherwise enough
          // decrease in theta or phi against the current point.
          const bool switching =
              slope0 < 0.0 && alpha * std::pow(-slope0, 2.3) > std::pow(theta0, 1.1);
          if (theta0 <= thetaMin && switching) {
            fType = accepted = phi <= phi0 + o_.armijo * alpha * slope0;
          } else {
            accepted = theta <= (1.0 - 1e-5) * theta0 || phi <= phi0 - 1e-8 * theta0;
          }
        }
        if (accepted || tiny) {
          accepted = true;
          break;
        }
        alpha *= 0.5;
      }
    }
    if (accepted && !fType && mode == LineSearch::Filter)
      filter_.add((1.0 - 1e-5) * theta0, phi0 - 1e-8 * theta0);
    // Where the line search fails, or the violation stalls (below), the roll-out restores
    // the continuity rows and the iteration goes on from there with a new filter.
    const auto restored = [&] {
      if (res.restorations >= o_.maxRestorations || !restore(mu)) return false;
      ++res.restorations;
      filterMu = -1.0;
      stallRef = -1.0;
      stallCount = 0;
      return true;
    };
    // A corrected step the line search rejects: the monotone barrier rule from here on,
    // at this iterate's barrier.
    if (!accepted && corrector) {
      corrector = false;
      continue;
    }
    if (!accepted && r.primal > o_.feasTolerance && restored()) continue;
    if (!accepted) {
      res.iterations = iter + 1;
      const bool infeasible = r.primal > 1e-4;
      res.status = infeasible ? IpmStatus::Infeasible : IpmStatus::NumericalError;
      res.message = infeasible ? "Riccati IPM: converged to a point of local infeasibility"
                               : "Riccati IPM: line search failed";
      return res;
    }

    takeStep(alpha, aD, mu);

    // Local infeasibility: the rows' violation has stopped falling while well above
    // tolerance (a terminal equality out of reach).
    if (++stallCount >= o_.stallIterations) {
      if (stallRef >= 0.0 && r.primal > 1e-4 && r.primal > 0.99 * stallRef) {
        if (restored()) continue;
        res.iterations = iter + 1;
        res.status = IpmStatus::Infeasible;
        res.message = "Riccati IPM: converged to a point of local infeasibility";
        return res;
      }
      stallRef = r.primal;
      stallCount = 0;
    }
  }
}

}  // namespace wmr::riccati
