#pragma once
// The NMPC's functions of one shooting interval, templated on the scalar so the same code
// runs on doubles and on ad::Dual for exact derivatives.
#include <cmath>

namespace wmr::nmpc {

// RK4 of (1) over h in `substeps` parts with constant (v, omega), from heading th0. The
// unicycle's right-hand side does not depend on (x, y), so the step is an increment
// (dx, dy, dth) that depends on (theta, v, omega) only; RK4 then reduces to Simpson's rule
// on the exactly integrated heading.
template <class T>
void rk4Increment(const T& th0, const T& v, const T& w, double h, int substeps, T& dx, T& dy,
                  T& dth) {
  using std::cos;
  using std::sin;
  const double hs = h / substeps;
  T th = th0;
  dx = T(0.0);
  dy = T(0.0);
  T c0 = cos(th), s0 = sin(th);
  for (int i = 0; i < substeps; ++i) {
    const T thMid = th + (0.5 * hs) * w;
    const T thEnd = th + hs * w;
    const T cm = cos(thMid), sm = sin(thMid), c1 = cos(thEnd), s1 = sin(thEnd);
    dx = dx + (hs / 6.0) * (v * (c0 + 4.0 * cm + c1));
    dy = dy + (hs / 6.0) * (v * (s0 + 4.0 * sm + s1));
    th = thEnd;
    c0 = c1;
    s0 = s1;
  }
  dth = h * w;
}

// One reference sample of the horizon: x_r, y_r, theta_r (unwrapped), v_r, omega_r.
struct RefPoint {
  double x, y, theta, v, omega;
};

// The error state (3) without wrapping (the reference heading is already unwrapped).
template <class T>
void errorState(const T& x, const T& y, const T& th, const RefPoint& r, T& xe, T& ye, T& the) {
  using std::cos;
  using std::sin;
  const T c = cos(th), s = sin(th);
  const T dx = r.x - x, dy = r.y - y;
  xe = c * dx + s * dy;
  ye = c * dy - s * dx;
  the = r.theta - th;
}

// The stage cost l of (7): x_e' Q x_e + u_e' R u_e with u_e = (-v + v_r cos(theta_e),
// omega_r - omega).
template <class T>
T stageCost(const T& x, const T& y, const T& th, const T& v, const T& w, const RefPoint& r,
            double q11, double q22, double q33, double r11, double r22) {
  using std::cos;
  T xe, ye, the;
  errorState(x, y, th, r, xe, ye, the);
  const T u1 = r.v * cos(the) - v;
  const T u2 = r.omega - w;
  return q11 * (xe * xe) + q22 * (ye * ye) + q33 * (the * the) + r11 * (u1 * u1) +
         r22 * (u2 * u2);
}

// The Hessian of l over (x, y, theta, v, omega), by hand: it is evaluated at every stage of
// every iteration, and the nested duals cost several times as much (docs/performance.md).
// With l = sum_i w_i f_i^2, d2 l = sum_i 2 w_i (grad f_i grad f_i' + f_i d2 f_i), and
//   x_e:  grad (-c, -s, y_e),   d2: (x,th) s, (y,th) -c, (th,th) -x_e
//   y_e:  grad ( s, -c, -x_e),  d2: (x,th) c, (y,th)  s, (th,th) -y_e
//   th_e: grad (0, 0, -1)
//   u_e1 = v_r cos(th_e) - v:  grad (0, 0, v_r sin(th_e), -1, 0),  d2: (th,th) -v_r cos(th_e)
//   u_e2 = omega_r - omega:    grad (0, 0, 0, 0, -1).
// H is 5 x 5, row-major, both triangles filled.
inline void stageCostHessian(double x, double y, double th, double v, const RefPoint& r,
                             double q11, double q22, double q33, double r11, double r22,
                             double* H) {
  const double c = std::cos(th), s = std::sin(th);
  const double dx = r.x - x, dy = r.y - y;
  const double xe = c * dx + s * dy, ye = c * dy - s * dx, the = r.theta - th;
  const double ce = std::cos(the), se = std::sin(the);
  const double ue1 = r.v * ce - v;
  const double gx[3] = {-c, -s, ye}, gy[3] = {s, -c, -xe};
  const auto at = [H](int i, int j) -> double& { return H[5 * i + j]; };
  for (int i = 0; i < 25; ++i) H[i] = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) at(i, j) = 2.0 * (q11 * gx[i] * gx[j] + q22 * gy[i] * gy[j]);
  at(0, 2) += 2.0 * (q11 * xe * s + q22 * ye * c);
  at(1, 2) += 2.0 * (-q11 * xe * c + q22 * ye * s);
  at(2, 2) += -2.0 * (q11 * xe * xe + q22 * ye * ye) + 2.0 * q33 +
              2.0 * r11 * (r.v * se * r.v * se - ue1 * r.v * ce);
  at(2, 3) = -2.0 * r11 * r.v * se;
  at(3, 3) = 2.0 * r11;
  at(4, 4) = 2.0 * r22;
  at(2, 0) = at(0, 2), at(2, 1) = at(1, 2), at(3, 2) = at(2, 3);
}

// The terminal cost (12): g = 1/2 x_e' x_e.
template <class T>
T terminalCost(const T& x, const T& y, const T& th, const RefPoint& r) {
  T xe, ye, the;
  errorState(x, y, th, r, xe, ye, the);
  return 0.5 * (xe * xe + ye * ye + the * the);
}

// The terminal region (18) as two smooth inequalities:
//   h1 = x_eT^2 - y_eT^2 >= 0   (|x_eT| >= |y_eT|)
//   h2 = y_eT theta_eT   <= 0   (the closed form of y_eT theta_eT < 0)
template <class T>
void terminalRegion(const T& x, const T& y, const T& th, const RefPoint& r, T& h1, T& h2) {
  T xe, ye, the;
  errorState(x, y, th, r, xe, ye, the);
  h1 = xe * xe - ye * ye;
  h2 = ye * the;
}

}  // namespace wmr::nmpc
