#include "core/nmpc/ocp_nlp.hpp"

#include <algorithm>
#include <cmath>

#include "core/nmpc/dual.hpp"

namespace wmr::nmpc {

namespace {

constexpr double kInf = 1e20;  // beyond Ipopt's nlp_upper_bound_inf: no bound

using D3 = ad::Dual<double, 3>;
using D5 = ad::Dual<double, 5>;
using H3 = ad::Dual2<3>;
using H5 = ad::Dual2<5>;

}  // namespace

OcpNlp::OcpNlp(const OcpSettings& settings) : s_(settings), L_{settings.dims.N} {
  m_ = s_.dims.constraints(s_.design);
  refs_.assign(L_.N + 1, RefPoint{0, 0, 0, 0, 0});
  buildSparsity();
}

void OcpNlp::setProblem(const State& x0, const std::vector<RefPoint>& refs) {
  x0_ = x0;
  refs_ = refs;
}

void OcpNlp::stateAt(const double* z, int k, double& x, double& y, double& th) const {
  if (k == 0) {
    x = x0_(0), y = x0_(1), th = x0_(2);
  } else {
    const int i = L_.x(k);
    x = z[i], y = z[i + 1], th = z[i + 2];
  }
}

// Jacobian: the true pattern of x_{k+1} - x_k - Delta(theta_k, v_k, omega_k) = 0, where the
// increment Delta of (1) does not depend on (x_k, y_k) and its heading part only on omega_k;
// then the terminal rows. Hessian: one dense lower triangle per stage on (x_k, u_k) (on u_0
// alone for the first stage) and, for the region design, one on x_N.
void OcpNlp::buildSparsity() {
  const int N = L_.N;
  jacRow_.clear(), jacCol_.clear(), hesRow_.clear(), hesCol_.clear();
  const auto jac = [this](int r, int c) { jacRow_.push_back(r), jacCol_.push_back(c); };
  for (int k = 0; k < N; ++k) {
    const int r = 3 * k, u = L_.u(k), xn = L_.x(k + 1);
    for (int row = 0; row < 2; ++row) {
      if (k > 0) jac(r + row, L_.x(k) + row), jac(r + row, L_.x(k) + 2);
      jac(r + row, u), jac(r + row, u + 1), jac(r + row, xn + row);
    }
    if (k > 0) jac(r + 2, L_.x(k) + 2);
    jac(r + 2, u + 1), jac(r + 2, xn + 2);
  }
  if (s_.design == TerminalDesign::Equality)
    for (int i = 0; i < 3; ++i) jac(3 * N + i, L_.x(N) + i);
  if (s_.design == TerminalDesign::Region)
    for (int row = 0; row < 2; ++row)
      for (int i = 0; i < 3; ++i) jac(3 * N + row, L_.x(N) + i);

  const auto block = [this](int first, int size) {
    for (int i = 0; i < size; ++i)
      for (int j = 0; j <= i; ++j) hesRow_.push_back(first + i), hesCol_.push_back(first + j);
  };
  block(L_.u(0), 2);
  for (int k = 1; k < N; ++k) block(L_.x(k), 5);  // x_k and u_k are adjacent
  if (s_.design == TerminalDesign::Region) block(L_.x(N), 3);
}

bool OcpNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac,
                          Ipopt::Index& nnz_h, IndexStyleEnum& style) {
  n = L_.size();
  m = m_;
  nnz_jac = static_cast<Ipopt::Index>(jacRow_.size());
  nnz_h = static_cast<Ipopt::Index>(hesRow_.size());
  style = C_STYLE;
  return true;
}

void OcpNlp::constraintBounds(double* gl, double* gu) const {
  const int N = L_.N;
  for (int i = 0; i < 3 * N; ++i) gl[i] = gu[i] = 0.0;
  if (s_.design == TerminalDesign::Equality)
    for (int i = 0; i < 3; ++i) gl[3 * N + i] = gu[3 * N + i] = 0.0;  // (8)-(9)
  if (s_.design == TerminalDesign::Region) {
    gl[3 * N] = 0.0, gu[3 * N] = kInf;       // (18) |x_eT| >= |y_eT|
    gl[3 * N + 1] = -kInf, gu[3 * N + 1] = 0.0;  // (18) y_eT theta_eT <= 0 (closed form)
  }
}

bool OcpNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                             Ipopt::Index, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (int i = 0; i < n; ++i) x_l[i] = -kInf, x_u[i] = kInf;
  for (int k = 0; k < L_.N; ++k) {  // (21)
    x_l[L_.u(k)] = s_.bounds.vMin, x_u[L_.u(k)] = s_.bounds.vMax;
    x_l[L_.u(k) + 1] = s_.bounds.omegaMin, x_u[L_.u(k) + 1] = s_.bounds.omegaMax;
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
  const Weights& w = s_.weights;
  double J = 0.0;
  for (int k = 0; k < L_.N; ++k) {
    double x, y, th;
    stateAt(z, k, x, y, th);
    const int u = L_.u(k);
    J += s_.dt * stageCost(x, y, th, z[u], z[u + 1], refs_[k], w.q11, w.q22, w.q33, w.r11, w.r22);
  }
  if (s_.design == TerminalDesign::Region) {
    const int i = L_.x(L_.N);
    J += terminalCost(z[i], z[i + 1], z[i + 2], refs_[L_.N]);  // (12)
  }
  return J;
}

bool OcpNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj) {
  obj = cost(x);
  return std::isfinite(obj);
}

bool OcpNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* z, bool, Ipopt::Number* grad) {
  const Weights& w = s_.weights;
  std::fill(grad, grad + n, 0.0);
  for (int k = 0; k < L_.N; ++k) {
    double x, y, th;
    stateAt(z, k, x, y, th);
    const int u = L_.u(k);
    const D5 l = stageCost(ad::seed1<5>(x, 0), ad::seed1<5>(y, 1), ad::seed1<5>(th, 2),
                           ad::seed1<5>(z[u], 3), ad::seed1<5>(z[u + 1], 4), refs_[k], w.q11,
                           w.q22, w.q33, w.r11, w.r22);
    if (k > 0)
      for (int i = 0; i < 3; ++i) grad[L_.x(k) + i] += s_.dt * l.d[i];
    grad[u] += s_.dt * l.d[3];
    grad[u + 1] += s_.dt * l.d[4];
  }
  if (s_.design == TerminalDesign::Region) {
    const int i = L_.x(L_.N);
    const D3 g = terminalCost(ad::seed1<3>(z[i], 0), ad::seed1<3>(z[i + 1], 1),
                              ad::seed1<3>(z[i + 2], 2), refs_[L_.N]);
    for (int j = 0; j < 3; ++j) grad[i + j] += g.d[j];
  }
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(grad[i])) return false;
  return true;
}

void OcpNlp::constraints(const double* z, double* g) const {
  const int N = L_.N;
  for (int k = 0; k < N; ++k) {
    double x, y, th, dx, dy, dth;
    stateAt(z, k, x, y, th);
    const int u = L_.u(k), xn = L_.x(k + 1);
    rk4Increment(th, z[u], z[u + 1], s_.dt, s_.substeps, dx, dy, dth);
    g[3 * k] = z[xn] - x - dx;
    g[3 * k + 1] = z[xn + 1] - y - dy;
    g[3 * k + 2] = z[xn + 2] - th - dth;
  }
  const int i = L_.x(N);
  const RefPoint& r = refs_[N];
  if (s_.design == TerminalDesign::Equality) {
    // x_e(T) = 0 (8)-(9): with the reference heading unwrapped, (3) vanishes exactly when
    // x_N equals the reference pose, which keeps these rows linear.
    g[3 * N] = z[i] - r.x;
    g[3 * N + 1] = z[i + 1] - r.y;
    g[3 * N + 2] = z[i + 2] - r.theta;
  } else if (s_.design == TerminalDesign::Region) {
    terminalRegion(z[i], z[i + 1], z[i + 2], r, g[3 * N], g[3 * N + 1]);
  }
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
  const int N = L_.N;
  int p = 0;
  for (int k = 0; k < N; ++k) {
    double x, y, th;
    stateAt(z, k, x, y, th);
    const int u = L_.u(k);
    D3 dx, dy, dth;
    rk4Increment(ad::seed1<3>(th, 0), ad::seed1<3>(z[u], 1), ad::seed1<3>(z[u + 1], 2), s_.dt,
                 s_.substeps, dx, dy, dth);
    const D3* inc[2] = {&dx, &dy};
    for (int row = 0; row < 2; ++row) {  // same order as buildSparsity()
      if (k > 0) values[p++] = -1.0, values[p++] = -inc[row]->d[0];
      values[p++] = -inc[row]->d[1];
      values[p++] = -inc[row]->d[2];
      values[p++] = 1.0;
    }
    if (k > 0) values[p++] = -1.0;
    values[p++] = -dth.d[2];
    values[p++] = 1.0;
  }
  const int i = L_.x(N);
  if (s_.design == TerminalDesign::Equality)
    for (int j = 0; j < 3; ++j) values[p++] = 1.0;
  if (s_.design == TerminalDesign::Region) {
    D3 h1, h2;
    terminalRegion(ad::seed1<3>(z[i], 0), ad::seed1<3>(z[i + 1], 1), ad::seed1<3>(z[i + 2], 2),
                   refs_[N], h1, h2);
    for (int j = 0; j < 3; ++j) values[p++] = h1.d[j];
    for (int j = 0; j < 3; ++j) values[p++] = h2.d[j];
  }
  for (int j = 0; j < nele; ++j)
    if (!std::isfinite(values[j])) return false;
  return p == nele;
}

bool OcpNlp::eval_h(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Number sigma,
                    Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index nele,
                    Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (!values) {
    std::copy(hesRow_.begin(), hesRow_.end(), iRow);
    std::copy(hesCol_.begin(), hesCol_.end(), jCol);
    return true;
  }
  const Weights& w = s_.weights;
  const int N = L_.N;
  int p = 0;
  for (int k = 0; k < N; ++k) {
    double x, y, th;
    stateAt(z, k, x, y, th);
    const int u = L_.u(k);
    // sigma * dt * Hessian of l(x_k, u_k), over (x, y, theta, v, omega).
    double l[25];
    stageCostHessian(x, y, th, z[u], refs_[k], w.q11, w.q22, w.q33, w.r11, w.r22, l);
    // minus the multipliers of the continuity rows times the Hessian of the increment,
    // over (theta, v, omega) = local 2, 3, 4; its heading part h*omega is linear.
    H3 dx, dy, dth;
    rk4Increment(ad::seed2<3>(th, 0), ad::seed2<3>(z[u], 1), ad::seed2<3>(z[u + 1], 2), s_.dt,
                 s_.substeps, dx, dy, dth);
    const double lx = lambda[3 * k], ly = lambda[3 * k + 1];
    const auto entry = [&](int a, int b) {
      double h = sigma * s_.dt * l[5 * a + b];
      if (a >= 2 && b >= 2)
        h -= lx * ad::hessian(dx, a - 2, b - 2) + ly * ad::hessian(dy, a - 2, b - 2);
      return h;
    };
    const int first = k == 0 ? 3 : 0;  // x_0 is data: only the u_0 block
    for (int a = first; a < 5; ++a)
      for (int b = first; b <= a; ++b) values[p++] = entry(a, b);
  }
  if (s_.design == TerminalDesign::Region) {
    const int i = L_.x(N);
    const H3 X = ad::seed2<3>(z[i], 0), Y = ad::seed2<3>(z[i + 1], 1), T = ad::seed2<3>(z[i + 2], 2);
    const H3 g = terminalCost(X, Y, T, refs_[N]);
    H3 h1, h2;
    terminalRegion(X, Y, T, refs_[N], h1, h2);
    const double m1 = lambda[3 * N], m2 = lambda[3 * N + 1];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b <= a; ++b)
        values[p++] = sigma * ad::hessian(g, a, b) + m1 * ad::hessian(h1, a, b) +
                      m2 * ad::hessian(h2, a, b);
  }
  for (int j = 0; j < nele; ++j)
    if (!std::isfinite(values[j])) return false;
  return p == nele;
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
