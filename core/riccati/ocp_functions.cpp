#include "core/riccati/ocp_functions.hpp"

#include "core/model/rk4_derivatives.hpp"

namespace wmr::riccati {

OcpFunctions::OcpFunctions(const Ocp& ocp) : ocp_(ocp), rows_(ocp.terminal->rows()) {
  // The patterns are structural: record them once at any point, with row0 = col0 = 0 so
  // that positions are local to x_N.
  const State z = State::Zero();
  const ReferenceSample r{};
  TripletSink jac = TripletSink::pattern(jacRow_, jacCol_);
  ocp_.terminal->jacobian(z, r, 0, 0, jac);
  mu_.assign(std::max(rows_, 1), 0.0);
  TripletSink hes = TripletSink::pattern(hesRow_, hesCol_);
  if (ocp_.terminal->curved()) ocp_.terminal->hessian(z, r, 1.0, mu_.data(), 0, hes);
  jacVal_.assign(jacRow_.size(), 0.0);
  hesVal_.assign(hesRow_.size(), 0.0);
}

double OcpFunctions::stageCost(const State& x, const Control& u, const ReferenceSample& r) const {
  return ocp_.model.dt * ocp_.stage.evaluate<unicycle::KernelTrig>(x(0), x(1), x(2), u(0), u(1), r);
}

Vec3 OcpFunctions::next(const State& x, const Control& u) const {
  const auto d = ocp_.model.increment<double, unicycle::KernelTrig>(x(2), u(0), u(1));
  return Vec3(x(0) + d.dx, x(1) + d.dy, x(2) + d.dtheta);
}

void OcpFunctions::stage(const State& x, const Control& u, const ReferenceSample& r,
                         bool second, StageEval& out) const {
  const double dt = ocp_.model.dt;
  double g[5];
  out.cost = dt * ocp_.stage.evaluate<unicycle::KernelTrig>(x(0), x(1), x(2), u(0), u(1), r, g,
                                                           second ? out.H : nullptr);
  out.lx = dt * Vec3(g[0], g[1], g[2]);
  out.lu = dt * Vec2(g[3], g[4]);
  // The increment depends on (theta, v, omega) only: (x, y) enter x_{k+1} with identity.
  const unicycle::IncrementDerivatives d =
      unicycle::rk4Derivatives(x(2), u(0), u(1), dt, ocp_.model.substeps);
  out.inc = Vec3(d.value.dx, d.value.dy, d.value.dtheta);
  out.A.setIdentity();
  out.A(0, 2) += d.gx[0];
  out.A(1, 2) += d.gy[0];
  for (int j = 0; j < 2; ++j) {
    out.B(0, j) = d.gx[j + 1];
    out.B(1, j) = d.gy[j + 1];
  }
  out.B(2, 0) = 0.0;
  out.B(2, 1) = dt;
  if (!second) return;
  for (double& h : out.H) h *= dt;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      out.d2x(a, b) = d.hx[a][b];
      out.d2y(a, b) = d.hy[a][b];
    }
}

double OcpFunctions::terminalCost(const State& xN, const ReferenceSample& r) const {
  return ocp_.terminal->cost(xN, r);
}

void OcpFunctions::terminalRows(const State& xN, const ReferenceSample& r, TermVec& h) const {
  h.resize(rows_);
  if (rows_ > 0) ocp_.terminal->constraints(xN, r, h.data());
}

void OcpFunctions::terminalGradient(const State& xN, const ReferenceSample& r, Vec3& g) const {
  g.setZero();
  ocp_.terminal->addCostGradient(xN, r, g.data());
}

bool OcpFunctions::terminalJacobian(const State& xN, const ReferenceSample& r, TermJac& J) {
  J.setZero(rows_, 3);
  if (jacVal_.empty()) return true;
  TripletSink out = TripletSink::values(jacRow_, jacCol_, jacVal_.data(), int(jacVal_.size()));
  ocp_.terminal->jacobian(xN, r, 0, 0, out);
  if (!out.ok()) return false;
  for (std::size_t i = 0; i < jacVal_.size(); ++i) J(jacRow_[i], jacCol_[i]) += jacVal_[i];
  return true;
}

bool OcpFunctions::terminalHessian(const State& xN, const ReferenceSample& r, double sigma,
                                   const TermVec& mu, Mat3& W) {
  W.setZero();
  if (hesVal_.empty()) return true;
  for (int i = 0; i < rows_; ++i) mu_[i] = mu(i);
  TripletSink out = TripletSink::values(hesRow_, hesCol_, hesVal_.data(), int(hesVal_.size()));
  ocp_.terminal->hessian(xN, r, sigma, mu_.data(), 0, out);
  if (!out.ok()) return false;
  for (std::size_t i = 0; i < hesVal_.size(); ++i) {  // a lower triangle: mirror it
    W(hesRow_[i], hesCol_[i]) += hesVal_[i];
    if (hesRow_[i] != hesCol_[i]) W(hesCol_[i], hesRow_[i]) += hesVal_[i];
  }
  return true;
}

}  // namespace wmr::riccati
