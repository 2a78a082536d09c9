#pragma once
// The optimal control problem (core/ocp/ocp.hpp) as an Ipopt TNLP: direct multiple shooting
// with exact sparse first and second derivatives. It reads the problem as data (the layout,
// the stage cost, the model and the terminal ingredient) and never asks for the design.
// This is the solver's workspace; only core/nmpc/*.cpp include it, so Ipopt's headers stay
// out of the rest of the code.
#include <IpTNLP.hpp>
#include <chrono>
#include <vector>

#include "core/ocp/ocp.hpp"
#include "core/ocp/triplets.hpp"

namespace wmr::nmpc {

// A primal-dual point of the NLP: the warm start going in, the solution coming out.
struct PrimalDual {
  std::vector<double> z, zL, zU, lambda;
  bool hasDuals = false;
};

class OcpNlp final : public Ipopt::TNLP {
 public:
  explicit OcpNlp(const Ocp& ocp);

  // The data of one solve: the measured state x_0 and the reference at t + k dt,
  // k = 0 .. N, with the heading unwrapped to the robot's.
  void setProblem(const State& x0, const std::vector<ReferenceSample>& refs);
  void setStart(const PrimalDual& start) { start_ = start; }
  // A wall-clock deadline for the solve, checked once per iteration. Ipopt's own
  // max_cpu_time cannot serve: in 3.11 it stays tripped for every later ReOptimizeTNLP.
  void setDeadline(std::chrono::steady_clock::time_point deadline) {
    deadline_ = deadline;
    deadlineHit_ = false;
  }
  bool deadlineHit() const { return deadlineHit_; }
  const PrimalDual& solution() const { return solution_; }
  double objective() const { return objective_; }
  Ipopt::SolverReturn solverReturn() const { return status_; }

  const Ocp& ocp() const { return ocp_; }
  const Layout& layout() const { return L_; }
  const State& x0() const { return x0_; }
  const std::vector<ReferenceSample>& refs() const { return refs_; }

  // Values of the NLP functions at z, for the plan's diagnostics.
  double cost(const double* z) const;
  void constraints(const double* z, double* g) const;
  void constraintBounds(double* gl, double* gu) const;

  // Ipopt::TNLP
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac,
                    Ipopt::Index& nnz_h, IndexStyleEnum& style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  // The constraint Jacobian and the Hessian of the Lagrangian (lower triangle) at z, as
  // triplets: run into a pattern sink once, into a values sink at every evaluation.
  void jacobian(const double* z, TripletSink& out) const;
  void hessian(const double* z, double sigma, const double* lambda, TripletSink& out) const;
  // State k: the measurement for k = 0, decision variables otherwise.
  State stateAt(const double* z, int k) const;

  Ocp ocp_;
  Layout L_;
  State x0_ = State::Zero();
  std::vector<ReferenceSample> refs_;
  std::vector<int> jacRow_, jacCol_, hesRow_, hesCol_;
  PrimalDual start_, solution_;
  double objective_ = 0.0;
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
  bool deadlineHit_ = false;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
};

}  // namespace wmr::nmpc
