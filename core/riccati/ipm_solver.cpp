#include "core/riccati/ipm_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wmr::riccati {

namespace {

constexpr double kHalfInf = 0.5 * TerminalIngredient::kNoBound;

Ocp onPieces(Ocp ocp, const std::shared_ptr<TerminalPieces>& pieces) {
  if (pieces) ocp.terminal = pieces;
  return ocp;
}

}  // namespace

RiccatiDims dimsOf(const Ocp& ocp) {
  RiccatiDims d;
  d.N = ocp.dims.N;
  const int m = ocp.terminal->rows();
  if (m > kMaxTerminalRows)
    throw std::invalid_argument("Riccati: the terminal ingredient has more than 6 rows");
  double lo[kMaxTerminalRows], hi[kMaxTerminalRows];
  ocp.terminal->bounds(lo, hi);
  for (int i = 0; i < m; ++i) {
    if (lo[i] == hi[i]) {
      ++d.ne;
      continue;
    }
    d.ni += (lo[i] > -kHalfInf) + (hi[i] < kHalfInf);
  }
  if (d.ni > kMaxTerminalRows)
    throw std::invalid_argument("Riccati: the terminal ingredient has more than 6 inequality sides");
  return d;
}

IpmSolver::IpmSolver(const Ocp& ocp, const RiccatiOptions& options)
    : IpmSolver(ocp, options, options.regularPieces ? ocp.terminal->regularPieces() : nullptr) {}

IpmSolver::IpmSolver(const Ocp& ocp, const RiccatiOptions& options,
                     std::shared_ptr<TerminalPieces> pieces)
    : ocp_(onPieces(ocp, pieces)), d_(dimsOf(ocp_)), o_(options), fn_(ocp_), refs_(ocp.dims.N + 1),
      it_(d_), trial_(d_), ev_(d_.N), lq_(d_), solver_(d_), sol_(d_), dzl_(d_.N), dzu_(d_.N),
      ds_(d_.ni), dy_(d_.ni), dd_(d_.ni), tl_(d_.N), tu_(d_.N), ty_(d_.ni),
      pieces_(*this, std::move(pieces), d_), search_(o_) {
  const auto relaxed = [&](double b, double side) {
    return b + side * o_.boundRelaxFactor * std::max(1.0, std::abs(b));
  };
  lo_ = Vec2(relaxed(ocp_.bounds.v_min, -1), relaxed(ocp_.bounds.omega_min, -1));
  hi_ = Vec2(relaxed(ocp_.bounds.v_max, 1), relaxed(ocp_.bounds.omega_max, 1));
  const int m = ocp_.terminal->rows();
  ocp_.terminal->bounds(rowLo_, rowHi_);
  int e = 0, n = 0;
  for (int i = 0; i < m; ++i) {
    if (rowLo_[i] == rowHi_[i]) {
      eqRow_[e++] = i;
      continue;
    }
    if (rowLo_[i] > -kHalfInf) inRow_[n] = i, inSign_[n] = 1.0, inBound_[n++] = relaxed(rowLo_[i], -1);
    if (rowHi_[i] < kHalfInf) inRow_[n] = i, inSign_[n] = -1.0, inBound_[n++] = relaxed(rowHi_[i], 1);
  }
  term_.h.setZero(m);
  term_.J.setZero(m, 3);
  ds_.setZero(), dy_.setZero(), dd_.setZero(), ty_.setZero();
}

void IpmSolver::setOptions(const RiccatiOptions& o) {
  const bool pieces = o_.regularPieces;
  o_ = o;
  o_.regularPieces = pieces;
}

void IpmSolver::setProblem(const State& x0, const std::vector<ReferenceSample>& refs) {
  std::copy_n(refs.begin(), std::min(refs.size(), refs_.size()), refs_.begin());
  it_.x[0] = x0;
}

double IpmSolver::cost() const {
  double J = 0.0;
  for (int k = 0; k < d_.N; ++k) J += fn_.stageCost(it_.x[k], it_.u[k], refs_[k]);
  return J + fn_.terminalCost(it_.x[d_.N], refs_[d_.N]);
}

double IpmSolver::constraintViolation() const {
  double v = 0.0;
  for (int k = 0; k < d_.N; ++k)
    v = std::max(v, (it_.x[k + 1] - fn_.next(it_.x[k], it_.u[k])).lpNorm<Eigen::Infinity>());
  TermVec h;
  fn_.terminalRows(it_.x[d_.N], refs_[d_.N], h);
  for (int i = 0; i < h.size(); ++i) v = std::max({v, rowLo_[i] - h(i), h(i) - rowHi_[i]});
  return v;
}

// The derivatives at `it`: per stage the cost's gradient (and Hessian), the dynamics'
// linearisation A_k, B_k (and curvature); at x_N the rows, their Jacobian, the terminal
// cost's gradient and the Hessian of sigma V_f + mu' h with the rows' multipliers
// mu = nu (equalities) and -sign y (inequality sides: the Lagrangian has -y' d).
bool IpmSolver::evaluate(const Iterate& it, bool second) {
  for (int k = 0; k < d_.N; ++k) fn_.stage(it.x[k], it.u[k], refs_[k], second, ev_[k]);
  const State& xN = it.x[d_.N];
  const ReferenceSample& rN = refs_[d_.N];
  term_.cost = fn_.terminalCost(xN, rN);
  fn_.terminalGradient(xN, rN, term_.grad);
  fn_.terminalRows(xN, rN, term_.h);
  bool ok = fn_.terminalJacobian(xN, rN, term_.J);
  if (second) {
    TermVec mu = TermVec::Zero(fn_.terminalRows());
    if (o_.hessian == HessianKind::Exact) {
      for (int j = 0; j < d_.ne; ++j) mu(eqRow_[j]) += it.nu(j);
      for (int j = 0; j < d_.ni; ++j) mu(inRow_[j]) -= inSign_[j] * it.y(j);
    }
    ok = fn_.terminalHessian(xN, rN, 1.0, mu, term_.W) && ok;
  }
  // Every value finite: then so is their sum (NaN and Inf propagate through it), unless
  // they are near the largest double (1e308), which is as wrong for this problem.
  double sum = term_.cost + term_.grad.sum() + term_.h.sum() + term_.J.sum() +
               (second ? term_.W.sum() : 0.0);
  for (int k = 0; k < d_.N; ++k) {
    const StageEval& e = ev_[k];
    sum += e.cost + e.lx.sum() + e.lu.sum() + e.inc.sum() + e.A.sum() + e.B.sum();
    if (second)
      for (double h : e.H) sum += h;
  }
  const bool finite = std::isfinite(sum);
  return ok && finite;
}

// The optimality residuals of the barrier problem (6)-(7) with (21) at `it` (from ev_):
// dual = |grad of the Lagrangian|, primal = |continuity, terminal rows, d - s|, and the
// complementarity of bounds and slacks against 0 and against mu.
IpmSolver::Residuals IpmSolver::residuals(const Iterate& it, double mu) const {
  Residuals r;
  const int N = d_.N;
  const auto complementarity = [&](double slack, double z) {
    r.compl0 = std::max(r.compl0, std::abs(slack * z));
    r.complMu = std::max(r.complMu, std::abs(slack * z - mu));
  };
  for (int k = 0; k < N; ++k) {
    const StageEval& e = ev_[k];
    const Vec3 c = it.x[k + 1] - it.x[k] - e.inc;
    r.primal = std::max(r.primal, c.lpNorm<Eigen::Infinity>());
    r.l1 += c.lpNorm<1>();
    const Vec2 ru = e.lu - e.B.transpose() * it.lambda[k] - it.zl[k] + it.zu[k];
    r.dual = std::max(r.dual, ru.lpNorm<Eigen::Infinity>());
    if (k > 0) {
      const Vec3 rx = e.lx + it.lambda[k - 1] - e.A.transpose() * it.lambda[k];
      r.dual = std::max(r.dual, rx.lpNorm<Eigen::Infinity>());
    }
    for (int i = 0; i < 2; ++i) {
      complementarity(it.u[k](i) - lo_(i), it.zl[k](i));
      complementarity(hi_(i) - it.u[k](i), it.zu[k](i));
    }
  }
  Vec3 rxN = term_.grad + it.lambda[N - 1];
  for (int j = 0; j < d_.ne; ++j) {
    const int i = eqRow_[j];
    const double e = term_.h(i) - rowLo_[i];
    r.primal = std::max(r.primal, std::abs(e));
    r.l1 += std::abs(e);
    rxN += term_.J.row(i).transpose() * it.nu(j);
  }
  for (int j = 0; j < d_.ni; ++j) {
    const int i = inRow_[j];
    const double dres = inSign_[j] * (term_.h(i) - inBound_[j]) - it.s(j);
    r.primal = std::max(r.primal, std::abs(dres));
    r.l1 += std::abs(dres);
    rxN -= inSign_[j] * term_.J.row(i).transpose() * it.y(j);
    complementarity(it.s(j), it.y(j));
  }
  r.dual = std::max(r.dual, rxN.lpNorm<Eigen::Infinity>());
  double sumY = it.nu.lpNorm<1>() + it.y.lpNorm<1>(), sumZ = it.y.lpNorm<1>();
  for (int k = 0; k < N; ++k) {
    sumY += it.lambda[k].lpNorm<1>();
    sumZ += it.zl[k].lpNorm<1>() + it.zu[k].lpNorm<1>();
  }
  const double nz = 4.0 * N + d_.ni, ny = 3.0 * N + d_.ne + d_.ni;
  r.sd = std::max(o_.sMax, (sumY + sumZ) / (ny + nz)) / o_.sMax;
  r.sc = std::max(o_.sMax, sumZ / nz) / o_.sMax;
  return r;
}

// The Newton step of the primal-dual barrier KKT conditions as an LQ problem (docs/theory.md
// (B1)-(B4)): the bound multipliers condensed into R as Sigma = z / slack, the barrier's
// gradient into r, the inequality slacks condensed into Q_N and q_N; the QP's multipliers
// are the new lambda and nu.
void IpmSolver::buildLq(const Iterate& it, double mu) {
  const int N = d_.N;
  const bool exact = o_.hessian == HessianKind::Exact;
  for (int k = 0; k < N; ++k) {
    const StageEval& e = ev_[k];
    LqStage& s = lq_.stage[k];
    Eigen::Matrix<double, 5, 5> H = Eigen::Map<const Eigen::Matrix<double, 5, 5, Eigen::RowMajor>>(e.H);
    if (exact) {  // -lambda' d2 F over (theta, v, omega): the curvature of the continuity rows
      const Vec3& l = it.lambda[k];
      H.bottomRightCorner<3, 3>() -= l(0) * e.d2x + l(1) * e.d2y;
    }
    s.Q = H.topLeftCorner<3, 3>();
    s.S = H.bottomLeftCorner<2, 3>();
    s.R = H.bottomRightCorner<2, 2>();
    s.q = e.lx;
    for (int i = 0; i < 2; ++i) {
      const double sl = it.u[k](i) - lo_(i), su = hi_(i) - it.u[k](i);
      s.R(i, i) += it.zl[k](i) / sl + it.zu[k](i) / su;  // (21) through the barrier
    }
    tl_[k].setConstant(mu);
    tu_[k].setConstant(mu);
    s.A = e.A;
    s.B = e.B;
    s.b = it.x[k] + e.inc - it.x[k + 1];
  }
  lq_.QN = term_.W;
  for (int j = 0; j < d_.ne; ++j) {
    const int i = eqRow_[j];
    lq_.E.row(j) = term_.J.row(i);
    lq_.e(j) = term_.h(i) - rowLo_[i];
  }
  for (int j = 0; j < d_.ni; ++j) {
    const int i = inRow_[j];
    const Vec3 Jd = inSign_[j] * term_.J.row(i).transpose();
    dd_(j) = inSign_[j] * (term_.h(i) - inBound_[j]) - it.s(j);
    lq_.QN += it.y(j) / it.s(j) * Jd * Jd.transpose();
  }
  ty_.setConstant(mu);
  barrierRhs(it);
}

// The barrier's gradient with each pair's target t in place of mu: -t / slack in r_k, and
// the condensed slack rows in q_N.
void IpmSolver::barrierRhs(const Iterate& it) {
  for (int k = 0; k < d_.N; ++k) {
    LqStage& s = lq_.stage[k];
    s.r = ev_[k].lu;
    for (int i = 0; i < 2; ++i)
      s.r(i) += -tl_[k](i) / (it.u[k](i) - lo_(i)) + tu_[k](i) / (hi_(i) - it.u[k](i));
  }
  lq_.qN = term_.grad;
  for (int j = 0; j < d_.ni; ++j) {
    const Vec3 Jd = inSign_[j] * term_.J.row(inRow_[j]).transpose();
    lq_.qN -= Jd * (ty_(j) / it.s(j) - it.y(j) / it.s(j) * dd_(j));
  }
}

// Inertia control (Ipopt's rule): the smallest delta, first deltaFirst or a fraction of the
// last one, then up by perturbIncFact (perturbIncFactFirst without history), for which the
// KKT matrix has the inertia of a minimum; the terminal multiplier's Schur block gets a
// small dual regularisation deltaC only when the rows are (numerically) dependent, where the
// constraint qualification fails.
bool IpmSolver::factorRegularised(double mu) {
  delta_ = 0.0;
  deltaC_ = 0.0;
  LqSolver::Factor f = solver_.factor(lq_, 0.0, 0.0);
  if (f == LqSolver::Factor::Ok) return true;
  const double deltaC = o_.deltaC * std::pow(std::max(mu, 1e-20), o_.deltaCExponent);
  if (f == LqSolver::Factor::SchurSingular || f == LqSolver::Factor::Singular) {
    deltaC_ = deltaC;
    if ((f = solver_.factor(lq_, 0.0, deltaC_)) == LqSolver::Factor::Ok) return true;
  }
  delta_ = lastGoodDelta_ > 0.0 ? std::max(o_.deltaMin, lastGoodDelta_ / o_.perturbDecrease)
                                : o_.deltaFirst;
  const double grow = lastGoodDelta_ > 0.0 ? o_.perturbIncFact : o_.perturbIncFactFirst;
  while (delta_ <= o_.deltaMax) {
    f = solver_.factor(lq_, delta_, deltaC_);
    if (f == LqSolver::Factor::Ok) {
      lastGoodDelta_ = delta_;
      return true;
    }
    if (f == LqSolver::Factor::SchurSingular) deltaC_ = deltaC;
    delta_ *= grow;
  }
  return false;
}

bool IpmSolver::newtonStep(double mu) {
  if (!evaluate(it_, true)) return false;
  buildLq(it_, mu);
  if (!factorRegularised(mu)) return false;
  solver_.solve(lq_, sol_);
  return true;
}

// The steps of what the LQ problem condensed away (docs/theory.md (B5)), toward each
// pair's target.
void IpmSolver::recoverSteps(const Iterate& it) {
  for (int k = 0; k < d_.N; ++k)
    for (int i = 0; i < 2; ++i) {
      const double sl = it.u[k](i) - lo_(i), su = hi_(i) - it.u[k](i);
      const double du = sol_.du[k](i);
      dzl_[k](i) = tl_[k](i) / sl - it.zl[k](i) - it.zl[k](i) / sl * du;
      dzu_[k](i) = tu_[k](i) / su - it.zu[k](i) + it.zu[k](i) / su * du;
    }
  const Vec3& dxN = sol_.dx[d_.N];
  for (int j = 0; j < d_.ni; ++j) {
    const Vec3 Jd = inSign_[j] * term_.J.row(inRow_[j]).transpose();
    ds_(j) = Jd.dot(dxN) + dd_(j);
    dy_(j) = ty_(j) / it.s(j) - it.y(j) - it.y(j) / it.s(j) * ds_(j);
  }
}

// The mean of slack times multiplier over the bounds (21) of every u_k and the terminal
// inequality sides.
double IpmSolver::meanComplementarity(const Iterate& it) const {
  double sum = 0.0;
  for (int k = 0; k < d_.N; ++k)
    for (int i = 0; i < 2; ++i)
      sum += (it.u[k](i) - lo_(i)) * it.zl[k](i) + (hi_(i) - it.u[k](i)) * it.zu[k](i);
  for (int j = 0; j < d_.ni; ++j) sum += it.s(j) * it.y(j);
  return sum / (4 * d_.N + d_.ni);
}

// Mehrotra (1992), as HPIPM and Nocedal & Wright 14.2 (Algorithm 14.3) use it, on the
// nonlinear problem's Newton system: the matrices do not depend on the barrier, so both
// steps are vector passes over one factorisation.
double IpmSolver::predictorCorrector(const Iterate& it) {
  std::fill(tl_.begin(), tl_.end(), Vec2::Zero());
  std::fill(tu_.begin(), tu_.end(), Vec2::Zero());
  ty_.setZero();
  barrierRhs(it);
  solver_.solve(lq_, sol_);
  recoverSteps(it);
  double aP = 1.0, aD = 1.0;
  stepLengths(1.0, aP, aD);
  // The mean complementarity now and after the affine step.
  const double now = meanComplementarity(it);
  double aff = 0.0;
  for (int k = 0; k < d_.N; ++k)
    for (int i = 0; i < 2; ++i) {
      const double sl = it.u[k](i) - lo_(i), su = hi_(i) - it.u[k](i), du = sol_.du[k](i);
      aff += (sl + aP * du) * (it.zl[k](i) + aD * dzl_[k](i)) +
             (su - aP * du) * (it.zu[k](i) + aD * dzu_[k](i));
    }
  for (int j = 0; j < d_.ni; ++j) aff += (it.s(j) + aP * ds_(j)) * (it.y(j) + aD * dy_(j));
  aff = std::max(0.0, aff / (4 * d_.N + d_.ni));
  const double ratio = std::min(1.0, aff / now);
  const double mu = std::max(o_.muMin, ratio * ratio * ratio * now);
  // The corrector: the affine step's second-order products taken off each target (the
  // upper bound's slack moves by -du).
  for (int k = 0; k < d_.N; ++k)
    for (int i = 0; i < 2; ++i) {
      const double du = sol_.du[k](i);
      tl_[k](i) = mu - du * dzl_[k](i);
      tu_[k](i) = mu + du * dzu_[k](i);
    }
  for (int j = 0; j < d_.ni; ++j) ty_(j) = mu - ds_(j) * dy_(j);
  barrierRhs(it);
  solver_.solve(lq_, sol_);
  recoverSteps(it);
  return mu;
}

}  // namespace wmr::riccati
