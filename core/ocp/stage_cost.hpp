#pragma once
// The stage cost l of (7) with the weights (13): x_e' Q x_e + u_e' R u_e, where
// u_e = (-v + v_r cos(theta_e), omega_r - omega). Templated on the scalar for its gradient
// by ad::Dual (the Ipopt path); its gradient and Hessian are also written out, since the
// structured solver evaluates them at every stage of every iteration and the duals cost
// several times as much (docs/performance.md).
#include <cmath>

#include "core/model/unicycle.hpp"
#include "core/problem/weights.hpp"
#include "core/reference/reference.hpp"

namespace wmr {

struct StageCost {
  Weights w;

  // Trig: the library's sin and cos (the reference) or the kernel (the structured solver,
  // as in its gradient and Hessian below).
  template <class T, class Trig = unicycle::LibraryTrig>
  T value(const T& x, const T& y, const T& th, const T& v, const T& om,
          const ReferenceSample& r) const {
    const auto e = unicycle::error<T, Trig>(x, y, th, r.x, r.y, r.theta);
    T ce, se;
    Trig::cosSin(e.the, ce, se);
    const T u1 = r.v * ce - v;
    const T u2 = r.omega - om;
    return w.q11 * (e.xe * e.xe) + w.q22 * (e.ye * e.ye) + w.q33 * (e.the * e.the) +
           w.r11 * (u1 * u1) + w.r22 * (u2 * u2);
  }

  // The Hessian over (x, y, theta, v, omega), 5 x 5 row-major, both triangles. With
  // l = sum_i w_i f_i^2, d2 l = sum_i 2 w_i (grad f_i grad f_i' + f_i d2 f_i), and
  //   x_e:  grad (-c, -s, y_e),   d2: (x,th) s, (y,th) -c, (th,th) -x_e
  //   y_e:  grad ( s, -c, -x_e),  d2: (x,th) c, (y,th)  s, (th,th) -y_e
  //   th_e: grad (0, 0, -1)
  //   u_e1 = v_r cos(th_e) - v:  grad (0, 0, v_r sin(th_e), -1, 0),  d2: (th,th) -v_r cos(th_e)
  //   u_e2 = omega_r - omega:    grad (0, 0, 0, 0, -1).
  void hessian(double x, double y, double th, double v, const ReferenceSample& r,
               double* H) const {
    hessian(Terms<unicycle::LibraryTrig>(x, y, th, v, 0.0, r), r, H);
  }

  // The value and its gradient over (x, y, theta, v, omega), written out like the Hessian
  // (the structured solver evaluates both at every stage of every iteration):
  // d l = sum_i 2 w_i f_i grad f_i, with the gradients listed there. With H, the Hessian
  // too, from the same sines and cosines: the kernel's, since the structured solver is its
  // one user.
  double valueAndGradient(double x, double y, double th, double v, double om,
                          const ReferenceSample& r, double* g, double* H = nullptr) const {
    const Terms<unicycle::KernelTrig> t(x, y, th, v, om, r);
    const double a = 2.0 * w.q11 * t.xe, b = 2.0 * w.q22 * t.ye, e1 = 2.0 * w.r11 * t.ue1;
    g[0] = -a * t.c + b * t.s;
    g[1] = -a * t.s - b * t.c;
    g[2] = a * t.ye - b * t.xe - 2.0 * w.q33 * t.the + e1 * r.v * t.se;
    g[3] = -e1;
    g[4] = -2.0 * w.r22 * t.ue2;
    if (H) hessian(t, r, H);
    return w.q11 * (t.xe * t.xe) + w.q22 * (t.ye * t.ye) + w.q33 * (t.the * t.the) +
           w.r11 * (t.ue1 * t.ue1) + w.r22 * (t.ue2 * t.ue2);
  }

  // Q and R positive and finite: the stage cost is then positive definite in (x_e, u_e).
  bool valid() const {
    for (double v : {w.q11, w.q22, w.q33, w.r11, w.r22})
      if (!std::isfinite(v) || v <= 0.0) return false;
    return true;
  }
 private:
  // The error state (3) and error control at one stage, with the sines and cosines the
  // gradient and the Hessian share.
  template <class Trig>
  struct Terms {
    double c, s, xe, ye, the, ce, se, ue1, ue2;
    Terms(double x, double y, double th, double v, double om, const ReferenceSample& r) {
      Trig::cosSin(th, c, s);
      const double dx = r.x - x, dy = r.y - y;
      xe = c * dx + s * dy, ye = c * dy - s * dx, the = r.theta - th;
      Trig::cosSin(the, ce, se);
      ue1 = r.v * ce - v, ue2 = r.omega - om;
    }
  };

  template <class Trig>
  void hessian(const Terms<Trig>& t, const ReferenceSample& r, double* H) const {
    const double c = t.c, s = t.s, xe = t.xe, ye = t.ye, ce = t.ce, se = t.se;
    const double gx[3] = {-c, -s, ye}, gy[3] = {s, -c, -xe};
    const auto at = [H](int i, int j) -> double& { return H[5 * i + j]; };
    for (int i = 0; i < 25; ++i) H[i] = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) at(i, j) = 2.0 * (w.q11 * gx[i] * gx[j] + w.q22 * gy[i] * gy[j]);
    at(0, 2) += 2.0 * (w.q11 * xe * s + w.q22 * ye * c);
    at(1, 2) += 2.0 * (-w.q11 * xe * c + w.q22 * ye * s);
    at(2, 2) += -2.0 * (w.q11 * xe * xe + w.q22 * ye * ye) + 2.0 * w.q33 +
                2.0 * w.r11 * (r.v * se * r.v * se - t.ue1 * r.v * ce);
    at(2, 3) = -2.0 * w.r11 * r.v * se;
    at(3, 3) = 2.0 * w.r11;
    at(4, 4) = 2.0 * w.r22;
    at(2, 0) = at(0, 2), at(2, 1) = at(1, 2), at(3, 2) = at(2, 3);
  }
};

}  // namespace wmr
