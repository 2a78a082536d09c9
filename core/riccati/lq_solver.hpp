#pragma once
// One Newton step of the interior point method is the equality-constrained LQ problem
//   min  sum_k 1/2 [dx;du]' [Q S'; S R] [dx;du] + q'dx + r'du  +  1/2 dx_N' Q_N dx_N + q_N' dx_N
//   s.t. dx_{k+1} = A_k dx_k + B_k du_k + b_k,  dx_0 = 0,  E dx_N + e = 0,
// with the barrier's curvature already condensed into R and Q_N (ipm_solver.cpp). It is
// solved by a backward Riccati recursion over the stages with fixed-size blocks and a
// terminal multiplier nu for the rows E (docs/theory.md, (R1)-(R7)). All storage is sized at
// construction; factor() and solve() never allocate.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

#include "core/riccati/dims.hpp"

namespace wmr::riccati {

using Mat3 = Eigen::Matrix3d;
using Mat2 = Eigen::Matrix2d;
using Mat23 = Eigen::Matrix<double, 2, 3>;
using Mat32 = Eigen::Matrix<double, 3, 2>;
using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

// The data of stage k (x_k, u_k) -> x_{k+1}. For k = 0 the state blocks are unused: x_0 is
// the measurement.
struct LqStage {
  Mat3 Q = Mat3::Zero();
  Mat23 S = Mat23::Zero();  // d2/du dx
  Mat2 R = Mat2::Zero();
  Vec3 q = Vec3::Zero();
  Vec2 r = Vec2::Zero();
  Mat3 A = Mat3::Identity();
  Mat32 B = Mat32::Zero();
  Vec3 b = Vec3::Zero();
};

struct LqProblem {
  std::vector<LqStage> stage;  // N
  Mat3 QN = Mat3::Zero();
  Vec3 qN = Vec3::Zero();
  TermJac E;  // ne x 3
  TermVec e;  // ne
  explicit LqProblem(const RiccatiDims& d);
};

// dx_k, du_k, the multipliers lambda_k of the dynamics rows (the sign of the Lagrangian
// f + lambda' (x_{k+1} - F(x_k, u_k))) and nu of the terminal rows.
struct LqSolution {
  std::vector<Vec3> dx;  // N + 1, dx[0] = 0
  std::vector<Vec2> du;  // N
  std::vector<Vec3> lambda;  // N
  TermVec nu;
  explicit LqSolution(const RiccatiDims& d);
};

class LqSolver {
 public:
  explicit LqSolver(const RiccatiDims& d);

  enum class Factor { Ok, WrongInertia, Singular, SchurSingular };
  // Backward Riccati recursion with delta I added to every stage's Hessian (the x and u
  // blocks, Q_N included) and -deltaC I to the terminal multiplier's block. Ok when the KKT
  // matrix has the inertia of a minimum (n positive, m negative eigenvalues): by Sylvester's
  // law, counted from the reduced Hessians R + B'PB and nu's Schur block (docs/theory.md
  // (R8)): every negative eigenvalue of a reduced Hessian must be matched by a positive one
  // of the Schur block, i.e. be a direction the terminal rows rule out.
  Factor factor(const LqProblem& p, double delta, double deltaC);
  // After factor() == Ok: the vector passes for the right-hand sides in p, with dx_0 = 0.
  void solve(const LqProblem& p, LqSolution& s);
  // The same in two halves, for the real-time iteration (ipm_solver.hpp): backward() needs
  // only the problem; forward() then takes dx_0 = x_0 - the x_0 the problem was built at
  // (the initial-value embedding), so that a new measurement costs two forward sweeps and
  // nu's small solve. One forward() per backward().
  void backward(const LqProblem& p);
  void forward(const LqProblem& p, LqSolution& s, const Vec3& dx0);

  // The quadratic form of the (regularised) Hessian along a solution, for the merit
  // function's penalty update.
  double curvature(const LqProblem& p, const LqSolution& s) const;

 private:
  RiccatiDims d_;
  double delta_ = 0.0, deltaC_ = 0.0;
  struct Stage {
    Mat3 P;  // cost-to-go Hessian at x_k (P_N = Q_N + delta I)
    Mat2 quuInv;  // (R + B'PB + delta I)^-1, a 2 x 2 inverse: cheaper than a factor
    Mat23 K;  // feedback: du = K dx + k
    Mat3 AplusBK;
    Vec2 kff;  // feedforward of the right-hand side without nu
    Vec3 p;    // cost-to-go gradient without nu
    TermPi Pi;  // d p_k / d nu (3 x ne)
  };
  std::vector<Stage> st_;  // N + 1
  TermMat schur_;          // E Gamma - deltaC I: nu's block after the elimination of the rest
  Eigen::LDLT<TermMat> schurLdlt_;
};

}  // namespace wmr::riccati
