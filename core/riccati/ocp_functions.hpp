#pragma once
// The optimal control problem's functions stage by stage, as the Riccati recursion wants
// them: the stage cost (7) with its gradient and Hessian, the continuity rows' linearisation
// A_k, B_k and curvature, the terminal ingredient's rows, cost (12) and derivatives. The same
// functions as the Ipopt NLP reads (core/nmpc/ocp_nlp.cpp): StageCost, DiscreteModel, and
// TerminalIngredient through a TripletSink whose pattern is recorded once, so no evaluation
// allocates. The stage cost's and the model's derivatives are written out in closed form,
// and their sines and cosines come from the model's kernel (unicycle::KernelTrig), which
// the Ipopt path, the reference, does not use.
#include <vector>

#include "core/ocp/ocp.hpp"
#include "core/riccati/lq_solver.hpp"

namespace wmr::riccati {

// One stage's values and derivatives at (x_k, u_k).
struct StageEval {
  double cost = 0.0;          // dt l
  Vec3 lx = Vec3::Zero();     // dt dl/dx
  Vec2 lu = Vec2::Zero();     // dt dl/du
  double H[25] = {};          // dt d2l over (x, y, theta, v, omega)
  Vec3 inc = Vec3::Zero();    // the RK4 increment: x_{k+1} = x_k + inc
  Mat3 A = Mat3::Identity();  // d(x_k + inc)/dx_k
  Mat32 B = Mat32::Zero();    // d inc/du_k
  Mat3 d2x = Mat3::Zero(), d2y = Mat3::Zero();  // Hessians of inc_x, inc_y over (theta, v, omega)
};

class OcpFunctions {
 public:
  explicit OcpFunctions(const Ocp& ocp);
  const Ocp& ocp() const { return ocp_; }
  int terminalRows() const { return rows_; }

  // Values only (the line search).
  double stageCost(const State& x, const Control& u, const ReferenceSample& r) const;
  Vec3 next(const State& x, const Control& u) const;  // F(x_k, u_k)
  // Values, first and (when `second`) second derivatives.
  void stage(const State& x, const Control& u, const ReferenceSample& r, bool second,
             StageEval& out) const;

  double terminalCost(const State& xN, const ReferenceSample& r) const;
  void terminalRows(const State& xN, const ReferenceSample& r, TermVec& h) const;
  void terminalGradient(const State& xN, const ReferenceSample& r, Vec3& g) const;
  // dh/dx_N (rows x 3); false when the ingredient's entries left their recorded pattern.
  bool terminalJacobian(const State& xN, const ReferenceSample& r, TermJac& J);
  // sigma d2 V_f + sum_i mu_i d2 h_i, full 3 x 3.
  bool terminalHessian(const State& xN, const ReferenceSample& r, double sigma,
                       const TermVec& mu, Mat3& W);

 private:
  Ocp ocp_;
  int rows_;
  std::vector<int> jacRow_, jacCol_, hesRow_, hesCol_;
  std::vector<double> jacVal_, hesVal_, mu_;
};

}  // namespace wmr::riccati
