#include "core/nmpc/ocp_nlp.hpp"

#include <algorithm>
#include <cmath>

#include "core/util/dual.hpp"

namespace wmr::nmpc {

namespace {

constexpr double kInf = TerminalIngredient::kNoBound;

using D3 = ad::Dual<double, 3>;

}  // namespace

OcpNlp::OcpNlp(const Ocp& ocp) : ocp_(ocp), L_(ocp.layout()) {
  refs_.assign(L_.N + 1, ReferenceSample{});
  // The patterns, from the same functions that give the values (at any point: the patterns
  // are structural).
  const std::vector<double> z(L_.variables(), 0.0), lambda(L_.constraints(), 0.0);
  TripletSink jac = TripletSink::pattern(jacRow_, jacCol_);
  jacobian(z.data(), jac);
  TripletSink hes = TripletSink::pattern(hesRow_, hesCol_);
  hessian(z.data(), 1.0, lambda.data(), hes);
}

void OcpNlp::setProblem(const State& x0, const std::vector<ReferenceSample>& refs) {
  x0_ = x0;
  refs_ = refs;
}

State OcpNlp::stateAt(const double* z, int k) const {
  if (k == 0) return x0_;
  const int i = L_.x(k);
  return State(z[i], z[i + 1], z[i + 2]);
}

// The continuity rows x_{k+1} - x_k - Delta(theta_k, v_k, omega_k) = 0 have their true
// pattern: the increment Delta of (1) does not depend on (x_k, y_k), and its heading part
// only on omega_k. Then the terminal ingredient's rows on x_N.
void OcpNlp::jacobian(const double* z, TripletSink& out) const {
  const DiscreteModel& model = ocp_.model;
  for (int k = 0; k < L_.N; ++k) {
    const State xk = stateAt(z, k);
    const int r = L_.continuityRow(k), u = L_.u(k), xn = L_.x(k + 1);
    const auto d = model.increment(ad::seed1<3>(xk(2), 0), ad::seed1<3>(z[u], 1),
                                   ad::seed1<3>(z[u + 1], 2));
    const D3* inc[2] = {&d.dx, &d.dy};
    for (int row = 0; row < 2; ++row) {
      if (k > 0) {
        out.add(r + row, L_.x(k) + row, -1.0);
        out.add(r + row, L_.x(k) + 2, -inc[row]->d[0]);
      }
      out.add(r + row, u, -inc[row]->d[1]);
      out.add(r + row, u + 1, -inc[row]->d[2]);
      out.add(r + row, xn + row, 1.0);
    }
    if (k > 0) out.add(r + 2, L_.x(k) + 2, -1.0);
    out.add(r + 2, u + 1, -d.dtheta.d[2]);
    out.add(r + 2, xn + 2, 1.0);
  }
  ocp_.terminal->jacobian(stateAt(z, L_.N), refs_[L_.N], L_.terminalRow(0), L_.x(L_.N), out);
}

// One dense lower triangle per stage on (x_k, u_k) (on u_0 alone for the first stage: x_0 is
// data): sigma dt times the stage cost's Hessian, minus the continuity multipliers times the
// increment's Hessian over (theta, v, omega); its heading part h omega is linear. Then the
// terminal ingredient's block on x_N, if it curves.
void OcpNlp::hessian(const double* z, double sigma, const double* lambda, TripletSink& out) const {
  const double dt = ocp_.model.dt;
  for (int k = 0; k < L_.N; ++k) {
    const State xk = stateAt(z, k);
    const int u = L_.u(k);
    double l[25];
    ocp_.stage.evaluate(xk(0), xk(1), xk(2), z[u], z[u + 1], refs_[k], nullptr, l);
    const auto d = ocp_.model.increment(ad::seed2<3>(xk(2), 0), ad::seed2<3>(z[u], 1),
                                        ad::seed2<3>(z[u + 1], 2));
    const double lx = lambda[L_.continuityRow(k)], ly = lambda[L_.continuityRow(k) + 1];
    // Local index a: 0..2 the state x_k, 3..4 the control u_k.
    const auto global = [&](int a) { return a < Layout::nx ? L_.x(k) + a : u + a - Layout::nx; };
    const int first = k == 0 ? Layout::nx : 0;
    for (int a = first; a < 5; ++a)
      for (int b = first; b <= a; ++b) {
        double h = sigma * dt * l[5 * a + b];
        if (a >= 2 && b >= 2)
          h -= lx * ad::hessian(d.dx, a - 2, b - 2) + ly * ad::hessian(d.dy, a - 2, b - 2);
        out.add(global(a), global(b), h);
      }
  }
  if (ocp_.terminal->curved())
    ocp_.terminal->hessian(stateAt(z, L_.N), refs_[L_.N], sigma, lambda + L_.terminalRow(0),
                           L_.x(L_.N), out);
}

bool OcpNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac,
                          Ipopt::Index& nnz_h, IndexStyleEnum& style) {
  n = L_.variables();
  m = L_.constraints();
  nnz_jac = static_cast<Ipopt::Index>(jacRow_.size());
  nnz_h = static_cast<Ipopt::Index>(hesRow_.size());
  style = C_STYLE;
  return true;
}

void OcpNlp::constraintBounds(double* gl, double* gu) const {
  for (int i = 0; i < L_.terminalRow(0); ++i) gl[i] = gu[i] = 0.0;  // continuity
  ocp_.terminal->bounds(gl + L_.terminalRow(0), gu + L_.terminalRow(0));
}

bool OcpNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                             Ipopt::Index, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (int i = 0; i < n; ++i) x_l[i] = -kInf, x_u[i] = kInf;
  for (int k = 0; k < L_.N; ++k) {  // (21)
    const InputBounds& b = ocp_.bounds;
    x_l[L_.u(k)] = b.v_min, x_u[L_.u(k)] = b.v_max;
    x_l[L_.u(k) + 1] = b.omega_min, x_u[L_.u(k) + 1] = b.omega_max;
  }
  constraintBounds(g_l, g_u);
  return true;
}

bool OcpNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                                bool init_lambda, Ipopt::Number* lambda) {
  if (static_cast<int>(start_.z.size()) != n) return false;
  if (init_x) std::copy(start_.z.begin(), start_.z.end(), x);
  if (init_z || init_lambda) {
    if (!start_.hasDuals) return false;  // Ipopt asks only when warm_start_init_point = yes
    if (init_z) {
      std::copy(start_.zL.begin(), start_.zL.end(), z_L);
      std::copy(start_.zU.begin(), start_.zU.end(), z_U);
    }
    if (init_lambda) std::copy(start_.lambda.begin(), start_.lambda.begin() + m, lambda);
  }
  return true;
}

double OcpNlp::cost(const double* z) const {
  double J = 0.0;
  for (int k = 0; k < L_.N; ++k) {  // (7)
    const State xk = stateAt(z, k);
    const int u = L_.u(k);
    J += ocp_.model.dt * ocp_.stage.evaluate(xk(0), xk(1), xk(2), z[u], z[u + 1], refs_[k]);
  }
  return J + ocp_.terminal->cost(stateAt(z, L_.N), refs_[L_.N]);
}

bool OcpNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj) {
  obj = cost(x);
  return std::isfinite(obj);
}

bool OcpNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* z, bool, Ipopt::Number* grad) {
  const double dt = ocp_.model.dt;
  std::fill(grad, grad + n, 0.0);
  for (int k = 0; k < L_.N; ++k) {
    const State xk = stateAt(z, k);
    const int u = L_.u(k);
    double l[5];
    ocp_.stage.evaluate(xk(0), xk(1), xk(2), z[u], z[u + 1], refs_[k], l);
    if (k > 0)
      for (int i = 0; i < 3; ++i) grad[L_.x(k) + i] += dt * l[i];
    grad[u] += dt * l[3];
    grad[u + 1] += dt * l[4];
  }
  ocp_.terminal->addCostGradient(stateAt(z, L_.N), refs_[L_.N], grad + L_.x(L_.N));
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(grad[i])) return false;
  return true;
}

void OcpNlp::constraints(const double* z, double* g) const {
  for (int k = 0; k < L_.N; ++k) {
    const State xk = stateAt(z, k), xn = stateAt(z, k + 1);
    const int u = L_.u(k), r = L_.continuityRow(k);
    const auto d = ocp_.model.increment(xk(2), z[u], z[u + 1]);
    g[r] = xn(0) - xk(0) - d.dx;
    g[r + 1] = xn(1) - xk(1) - d.dy;
    g[r + 2] = xn(2) - xk(2) - d.dtheta;
  }
  ocp_.terminal->constraints(stateAt(z, L_.N), refs_[L_.N], g + L_.terminalRow(0));
}

bool OcpNlp::eval_g(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Index m, Ipopt::Number* g) {
  constraints(z, g);
  for (int i = 0; i < m; ++i)
    if (!std::isfinite(g[i])) return false;
  return true;
}

bool OcpNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Index,
                        Ipopt::Index nele, Ipopt::Index* iRow, Ipopt::Index* jCol,
                        Ipopt::Number* values) {
  if (!values) {
    std::copy(jacRow_.begin(), jacRow_.end(), iRow);
    std::copy(jacCol_.begin(), jacCol_.end(), jCol);
    return true;
  }
  TripletSink out = TripletSink::values(jacRow_, jacCol_, values, nele);
  jacobian(z, out);
  for (int j = 0; j < nele; ++j)
    if (!std::isfinite(values[j])) return false;
  return out.ok();
}

bool OcpNlp::eval_h(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Number sigma,
                    Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index nele,
                    Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (!values) {
    std::copy(hesRow_.begin(), hesRow_.end(), iRow);
    std::copy(hesCol_.begin(), hesCol_.end(), jCol);
    return true;
  }
  TripletSink out = TripletSink::values(hesRow_, hesCol_, values, nele);
  hessian(z, sigma, lambda, out);
  for (int j = 0; j < nele; ++j)
    if (!std::isfinite(values[j])) return false;
  return out.ok();
}

bool OcpNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number,
                                   Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                   Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                   const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  if (std::chrono::steady_clock::now() < deadline_) return true;
  deadlineHit_ = true;
  return false;  // Ipopt stops with User_Requested_Stop
}

void OcpNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                               const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                               const Ipopt::Number*, const Ipopt::Number* lambda,
                               Ipopt::Number obj_value, const Ipopt::IpoptData*,
                               Ipopt::IpoptCalculatedQuantities*) {
  status_ = status;
  objective_ = obj_value;
  solution_.z.assign(x, x + n);
  solution_.zL.assign(z_L, z_L + n);
  solution_.zU.assign(z_U, z_U + n);
  solution_.lambda.assign(lambda, lambda + m);
  solution_.hasDuals = true;
}

}  // namespace wmr::nmpc
