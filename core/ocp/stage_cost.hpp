#pragma once
// The stage cost l of (7) with the weights (13): x_e' Q x_e + u_e' R u_e, where
// u_e = (-v + v_r cos(theta_e), omega_r - omega), with its gradient and Hessian over
// (x, y, theta, v, omega) in closed form: the one form of both solvers, Ipopt's NLP
// (core/nmpc/ocp_nlp.cpp) with the library's sine and cosine, the structured solver
// (core/riccati/ocp_functions.cpp) with the model's kernel. The tests hold it against dual
// numbers of the same function (tests/stage_cost_duals.hpp).
#include <cmath>

#include "core/ocp/error_derivatives.hpp"
#include "core/problem/weights.hpp"
#include "core/reference/reference.hpp"

namespace wmr {

struct StageCost {
  Weights w;

  // The value; with g, the gradient; with H, the Hessian, 5 x 5 row-major, both triangles;
  // all from one set of sines and cosines. With l = sum_i w_i f_i^2,
  // d l = sum_i 2 w_i f_i grad f_i and d2 l = sum_i 2 w_i (grad f_i grad f_i' + f_i d2 f_i),
  // the error state's derivatives those of (3) (error_derivatives.hpp), and
  //   u_e1 = v_r cos(th_e) - v:  grad (0, 0, v_r sin(th_e), -1, 0),  d2: (th,th) -v_r cos(th_e)
  //   u_e2 = omega_r - omega:    grad (0, 0, 0, 0, -1).
  template <class Trig = unicycle::LibraryTrig>
  double evaluate(double x, double y, double th, double v, double om, const ReferenceSample& r,
                  double* g = nullptr, double* H = nullptr) const {
    const ErrorDerivatives d = errorDerivatives<Trig>(x, y, th, r);
    const double xe = d.e[0], ye = d.e[1], the = d.e[2];
    double ce, se;
    Trig::cosSin(the, ce, se);
    const double ue1 = r.v * ce - v, ue2 = r.omega - om;
    if (g) {
      const double a = 2.0 * w.q11 * xe, b = 2.0 * w.q22 * ye, e1 = 2.0 * w.r11 * ue1;
      for (int j = 0; j < 3; ++j) g[j] = a * d.J[0][j] + b * d.J[1][j];
      g[2] = g[2] - 2.0 * w.q33 * the + e1 * r.v * se;
      g[3] = -e1;
      g[4] = -2.0 * w.r22 * ue2;
    }
    if (H) hessian(d, r.v, ce, se, ue1, H);
    return w.q11 * (xe * xe) + w.q22 * (ye * ye) + w.q33 * (the * the) + w.r11 * (ue1 * ue1) +
           w.r22 * (ue2 * ue2);
  }

  // Q and R positive and finite: the stage cost is then positive definite in (x_e, u_e).
  bool valid() const {
    for (double v : {w.q11, w.q22, w.q33, w.r11, w.r22})
      if (!std::isfinite(v) || v <= 0.0) return false;
    return true;
  }

 private:
  void hessian(const ErrorDerivatives& d, double vr, double ce, double se, double ue1,
               double* H) const {
    const double xe = d.e[0], ye = d.e[1];
    const auto at = [H](int i, int j) -> double& { return H[5 * i + j]; };
    for (int i = 0; i < 25; ++i) H[i] = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        at(i, j) = 2.0 * (w.q11 * d.J[0][i] * d.J[0][j] + w.q22 * d.J[1][i] * d.J[1][j]);
    // x_e and y_e curve in the heading's row and column only, u_e1 in (th, th).
    for (int i = 0; i < 2; ++i)
      at(i, 2) += 2.0 * (w.q11 * xe * d.H[0][i][2] + w.q22 * ye * d.H[1][i][2]);
    at(2, 2) += 2.0 * (w.q11 * xe * d.H[0][2][2] + w.q22 * ye * d.H[1][2][2]) + 2.0 * w.q33 +
                2.0 * w.r11 * (vr * se * vr * se - ue1 * vr * ce);
    at(2, 3) = -2.0 * w.r11 * vr * se;
    at(3, 3) = 2.0 * w.r11;
    at(4, 4) = 2.0 * w.r22;
    at(2, 0) = at(0, 2), at(2, 1) = at(1, 2), at(3, 2) = at(2, 3);
  }
};

}  // namespace wmr
