// The real-time iteration of IpmSolver (ipm_solver.hpp): Diehl's preparation and feedback
// phases on the same Newton system as a converged solve's iterations (ipm_solve.cpp).
#include <algorithm>
#include <cmath>

#include "core/riccati/ipm_solver.hpp"

namespace wmr::riccati {

void IpmSolver::setReferences(const std::vector<ReferenceSample>& refs) {
  std::copy_n(refs.begin(), std::min(refs.size(), refs_.size()), refs_.begin());
}

bool IpmSolver::prepare(double mu) {
  rtiMu_ = 0.0;
  // As a warm start: the controls pushed just inside the relaxed box (21), the multipliers
  // floored within a factor of mu / slack, the slacks of the terminal inequalities from
  // their rows (of the piece that holds the prediction's x_N).
  pieces_.select();
  initialize(true, mu);
  it_.hasDuals = true;
  if (!evaluate(it_, true)) return false;
  buildLq(it_, mu);
  if (!factorRegularised(mu)) return false;
  solver_.backward(lq_);
  rtiMu_ = mu;
  return true;
}

IpmResult IpmSolver::feedback(const State& x0) {
  IpmResult res;
  res.iterations = 1;
  res.mu = rtiMu_;
  if (!(rtiMu_ > 0.0) || !x0.allFinite()) {
    res.status = IpmStatus::NumericalError;
    res.message = "real-time iteration: no prepared step";
    return res;
  }
  const double mu = rtiMu_;
  rtiMu_ = 0.0;  // one feedback per preparation
  // The heading on the branch of the prediction: a measurement wrapped by 2 pi is the same pose.
  Vec3 dx0 = x0 - it_.x[0];
  dx0(2) = std::remainder(dx0(2), 2.0 * M_PI);
  solver_.forward(lq_, sol_, dx0);
  it_.x[0] += dx0;
  recoverSteps(it_);
  double aP = 1.0, aD = 1.0;
  stepLengths(std::max(o_.tauMin, 1.0 - mu), aP, aD);
  for (int k = 0; k < d_.N; ++k) {
    trial_.u[k] = it_.u[k] + aP * sol_.du[k];
    trial_.x[k + 1] = it_.x[k + 1] + aP * sol_.dx[k + 1];
  }
  trial_.x[0] = it_.x[0];
  trial_.s = it_.s + aP * ds_;
  takeStep(aP, aD, mu);
  for (Vec2& u : it_.u) u = ocp_.bounds.clamp(u);
  bool finite = true;
  for (int k = 0; k < d_.N && finite; ++k) finite = it_.u[k].allFinite() && it_.x[k + 1].allFinite();
  res.status = finite ? IpmStatus::Solved : IpmStatus::NumericalError;
  res.message = finite ? "real-time iteration: one Newton step from the shifted plan (not converged)"
                       : "real-time iteration: the step is not finite";
  if (delta_ > 0.0) res.regularisations = 1;
  return res;
}

}  // namespace wmr::riccati
