// The merit of IpmSolver's line search (line_search.hpp) at a point: the barrier objective
// and the violation, and the barrier objective's slope along the Newton step.
#include <cmath>

#include "core/riccati/ipm_solver.hpp"
#include "core/riccati/log_sum.hpp"

namespace wmr::riccati {

// The barrier objective of the barrier problem: the cost minus mu times the logarithms of
// every slack; and theta, the l1 norm of the continuity rows, the terminal equalities and
// d - s. The filter reads both; the l1 merit is phi + rho theta (Nocedal & Wright (19.26)).
// A stage's cost and its x_{k+1} by the model come from `stageAt`, the terminal cost and rows
// from `terminalAt`.
template <class StageAt, class TerminalAt>
bool IpmSolver::merit(const Iterate& it, double mu, StageAt stageAt, TerminalAt terminalAt,
                      double& phi, double& theta) const {
  const int N = d_.N;
  double f = 0.0, l1 = 0.0;
  LogSum barrier;
  for (int k = 0; k < N; ++k) {
    double cost;
    Vec3 next;
    stageAt(k, cost, next);
    f += cost;
    l1 += (it.x[k + 1] - next).lpNorm<1>();
    for (int i = 0; i < 2; ++i)
      barrier.add((it.u[k](i) - lo_(i)) * (hi_(i) - it.u[k](i)));
  }
  TermVec h;
  double fN;
  terminalAt(fN, h);
  f += fN;
  for (int j = 0; j < d_.ne; ++j) l1 += std::abs(h(eqRow_[j]) - rowLo_[eqRow_[j]]);
  for (int j = 0; j < d_.ni; ++j) {
    l1 += std::abs(inSign_[j] * (h(inRow_[j]) - inBound_[j]) - it.s(j));
    barrier.add(it.s(j));
  }
  phi = f - mu * barrier.value();
  theta = l1;
  return std::isfinite(phi) && std::isfinite(theta);
}

bool IpmSolver::meritParts(const Iterate& it, double mu, double& phi, double& theta) const {
  const auto stageAt = [&](int k, double& cost, Vec3& next) {
    cost = fn_.stageCost(it.x[k], it.u[k], refs_[k]);
    next = fn_.next(it.x[k], it.u[k]);
  };
  const auto terminalAt = [&](double& cost, TermVec& h) {
    cost = fn_.terminalCost(it.x[d_.N], refs_[d_.N]);
    fn_.terminalRows(it.x[d_.N], refs_[d_.N], h);
  };
  return merit(it, mu, stageAt, terminalAt, phi, theta);
}

// The line search's reference point is the iterate just evaluated: its stage costs and
// increments are the roll-out's to the last bit (OcpFunctions::stage), so one roll-out per
// iteration is saved.
bool IpmSolver::meritPartsEvaluated(const Iterate& it, double mu, double& phi, double& theta) const {
  const auto stageAt = [&](int k, double& cost, Vec3& next) {
    cost = ev_[k].cost;
    next = it.x[k] + ev_[k].inc;
  };
  const auto terminalAt = [&](double& cost, TermVec& h) { cost = term_.cost, h = term_.h; };
  return merit(it, mu, stageAt, terminalAt, phi, theta);
}

// The slope of the barrier objective along the step (the merit's slope without its
// penalty term, which is -rho |c|_1 for a step that satisfies the linearised rows).
double IpmSolver::barrierSlopeAndGradient(const Iterate& it, double mu) const {
  double g = 0.0;
  for (int k = 0; k < d_.N; ++k) {
    g += ev_[k].lu.dot(sol_.du[k]);
    if (k > 0) g += ev_[k].lx.dot(sol_.dx[k]);
    for (int i = 0; i < 2; ++i)
      g -= mu * sol_.du[k](i) * (1.0 / (it.u[k](i) - lo_(i)) - 1.0 / (hi_(i) - it.u[k](i)));
  }
  g += term_.grad.dot(sol_.dx[d_.N]);
  for (int j = 0; j < d_.ni; ++j) g -= mu * ds_(j) / it.s(j);
  return g;
}

}  // namespace wmr::riccati
