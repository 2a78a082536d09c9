#include "core/riccati/lq_solver.hpp"

namespace wmr::riccati {

LqProblem::LqProblem(const RiccatiDims& d) : stage(d.N), E(d.ne, 3), e(d.ne) {
  E.setZero();
  e.setZero();
}

LqSolution::LqSolution(const RiccatiDims& d)
    : dx(d.N + 1, Vec3::Zero()), du(d.N, Vec2::Zero()), lambda(d.N, Vec3::Zero()), nu(d.ne) {
  nu.setZero();
}

LqSolver::LqSolver(const RiccatiDims& d) : d_(d), st_(d.N + 1), schur_(d.ne, d.ne) {
  for (Stage& s : st_) {
    s.P.setZero();
    s.K.setZero();
    s.AplusBK.setIdentity();
    s.kff.setZero();
    s.p.setZero();
    s.Pi.resize(3, d.ne);
    s.Pi.setZero();
  }
  schur_.setZero();
  schurLdlt_.compute(TermMat::Identity(d.ne, d.ne));  // sizes its storage once
}

namespace {

// The inertia of a symmetric 2 x 2 matrix from its determinant and trace; false when it is
// singular to rounding.
bool inertia2(const Mat2& M, int& negative) {
  const double det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
  const double scale = M.cwiseAbs().maxCoeff();
  if (!(std::abs(det) > 1e-13 * scale * scale)) return false;
  negative = det < 0.0 ? 1 : (M(0, 0) + M(1, 1) < 0.0 ? 2 : 0);
  return true;
}

}  // namespace

// (R1)-(R4) of docs/theory.md: P_N = Q_N, then per stage the reduced Hessian
// R + B'PB, the feedback K and the cost-to-go Hessian P_k. The sensitivities Pi_k of the
// cost-to-go gradient to the terminal multiplier and nu's Schur block (R5) depend on the
// matrices alone, so they are built here, and the inertia is counted (R8).
LqSolver::Factor LqSolver::factor(const LqProblem& p, double delta, double deltaC) {
  delta_ = delta;
  deltaC_ = deltaC;
  const int N = d_.N, ne = d_.ne;
  st_[N].P = p.QN + delta * Mat3::Identity();
  st_[N].Pi = p.E.transpose();
  schur_.setZero();
  int negative = 0;
  for (int k = N - 1; k >= 0; --k) {
    const LqStage& s = p.stage[k];
    Stage& f = st_[k];
    const Stage& n = st_[k + 1];
    const Mat32 PB = n.P * s.B;
    Mat2 Quu = s.R + delta * Mat2::Identity() + s.B.transpose() * PB;
    Quu(0, 1) = Quu(1, 0) = 0.5 * (Quu(0, 1) + Quu(1, 0));
    int neg = 0;
    if (!inertia2(Quu, neg)) return Factor::Singular;
    negative += neg;
    if (negative > ne) return Factor::WrongInertia;  // more than the rows can rule out
    const double det = Quu(0, 0) * Quu(1, 1) - Quu(0, 1) * Quu(1, 0);
    f.quuInv << Quu(1, 1) / det, -Quu(0, 1) / det, -Quu(1, 0) / det, Quu(0, 0) / det;
    const Mat23 Qux = s.S + PB.transpose() * s.A;
    f.K = -f.quuInv * Qux;
    const Mat3 Qxx = s.Q + delta * Mat3::Identity() + s.A.transpose() * n.P * s.A;
    const Mat3 P = Qxx + Qux.transpose() * f.K;
    f.P = 0.5 * (P + P.transpose());
    f.AplusBK = s.A + s.B * f.K;
    if (ne > 0) {
      const Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxTerminalRows> BtPi =
          s.B.transpose() * n.Pi;
      schur_.noalias() -= BtPi.transpose() * (f.quuInv * BtPi);
      f.Pi.noalias() = f.AplusBK.transpose() * n.Pi;
    }
  }
  if (ne > 0) {
    schur_ -= deltaC * TermMat::Identity(ne, ne);
    schur_ = 0.5 * (schur_ + schur_.transpose()).eval();
    schurLdlt_.compute(schur_);
    if (schurLdlt_.info() != Eigen::Success) return Factor::SchurSingular;
    const double scale = std::max(1e-300, schur_.cwiseAbs().maxCoeff());
    int positive = 0;
    for (int i = 0; i < ne; ++i) {
      const double di = schurLdlt_.vectorD()(i);
      if (!(std::abs(di) > 1e-13 * scale)) return Factor::SchurSingular;
      positive += di > 0.0;
    }
    if (positive != negative) return Factor::WrongInertia;
  } else if (negative > 0) {
    return Factor::WrongInertia;
  }
  return Factor::Ok;
}

void LqSolver::solve(const LqProblem& p, LqSolution& s) {
  backward(p);
  forward(p, s, Vec3::Zero());
}

// (R6): the backward pass of the gradients, without nu's share.
void LqSolver::backward(const LqProblem& p) {
  const int N = d_.N;
  st_[N].p = p.qN;
  for (int k = N - 1; k >= 0; --k) {
    const LqStage& q = p.stage[k];
    Stage& f = st_[k];
    const Stage& n = st_[k + 1];
    const Vec3 g = n.P * q.b + n.p;
    const Vec2 qu = q.r + q.B.transpose() * g;
    f.kff = -f.quuInv * qu;
    f.p = q.q + q.A.transpose() * g + f.K.transpose() * qu;
  }
}

// (R7): a forward roll-out from dx_0, nu from the terminal rows through the Schur block, then
// the roll-out again with nu's share of the feedforward.
void LqSolver::forward(const LqProblem& p, LqSolution& s, const Vec3& dx0) {
  const int N = d_.N, ne = d_.ne;
  const auto rollOut = [&]() {
    s.dx[0] = dx0;
    for (int k = 0; k < N; ++k) {
      const LqStage& q = p.stage[k];
      s.du[k] = st_[k].K * s.dx[k] + st_[k].kff;
      s.dx[k + 1] = q.A * s.dx[k] + q.B * s.du[k] + q.b;
    }
  };
  rollOut();
  if (ne > 0) {
    // E dx_N(nu) + e = deltaC nu with dx_N(nu) = dx_N^0 + Gamma nu: (E Gamma - deltaC I) nu
    // = -(E dx_N^0 + e), (R7).
    const TermVec rhs = -(p.E * s.dx[N] + p.e);
    s.nu = schurLdlt_.solve(rhs);
    for (int k = N - 1; k >= 0; --k) {
      const Stage& n = st_[k + 1];
      st_[k].kff -= st_[k].quuInv * (p.stage[k].B.transpose() * (n.Pi * s.nu));
    }
    for (int k = 0; k <= N; ++k) st_[k].p += st_[k].Pi * s.nu;
    rollOut();
  }
  for (int k = 0; k < N; ++k) s.lambda[k] = -(st_[k + 1].P * s.dx[k + 1] + st_[k + 1].p);
}

double LqSolver::curvature(const LqProblem& p, const LqSolution& s) const {
  double c = 0.0;
  for (int k = 0; k < d_.N; ++k) {
    const LqStage& q = p.stage[k];
    const Vec3& dx = s.dx[k];
    const Vec2& du = s.du[k];
    c += du.dot(q.R * du) + delta_ * du.squaredNorm();
    if (k > 0) c += dx.dot(q.Q * dx) + 2.0 * du.dot(q.S * dx) + delta_ * dx.squaredNorm();
  }
  const Vec3& xN = s.dx[d_.N];
  return c + xN.dot(p.QN * xN) + delta_ * xN.squaredNorm();
}

}  // namespace wmr::riccati
