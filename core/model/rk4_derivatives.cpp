#include "core/model/rk4_derivatives.hpp"

#include <algorithm>
#include <cmath>

namespace wmr::unicycle {

IncrementDerivatives rk4Derivatives(double theta, double v, double omega, double h, int substeps) {
  substeps = std::max(1, substeps);
  const double hs = h / substeps;
  IncrementDerivatives r{};
  double C[3] = {}, S[3] = {};  // C_m, S_m
  // Node n at a = n hs / 2 with weight (hs / 6) {1, 4, 2, 4, ..., 4, 1}.
  const auto add = [&](double a, double w, double c, double s) {
    C[0] += w * c, S[0] += w * s;
    C[1] += w * a * c, S[1] += w * a * s;
    C[2] += w * a * a * c, S[2] += w * a * a * s;
  };
  double th = theta;
  const SinCos n0 = sinCos(th);
  double c0 = n0.c, s0 = n0.s;
  add(0.0, hs / 6.0, c0, s0);
  for (int i = 0; i < substeps; ++i) {
    const double aMid = (i + 0.5) * hs, aEnd = (i + 1) * hs;
    const double thMid = th + (0.5 * hs) * omega;
    const double thEnd = th + hs * omega;
    const SinCos nm = sinCos(thMid), n1 = sinCos(thEnd);
    const double cm = nm.c, sm = nm.s, c1 = n1.c, s1 = n1.s;
    // The value exactly as rk4<double, KernelTrig> sums it, so that the residuals of the
    // continuity rows and the line search's roll-out agree to the last bit.
    r.value.dx = r.value.dx + (hs / 6.0) * (v * (c0 + 4.0 * cm + c1));
    r.value.dy = r.value.dy + (hs / 6.0) * (v * (s0 + 4.0 * sm + s1));
    add(aMid, 4.0 * hs / 6.0, cm, sm);
    add(aEnd, (i + 1 < substeps ? 2.0 : 1.0) * hs / 6.0, c1, s1);
    th = thEnd;
    c0 = c1;
    s0 = s1;
  }
  r.value.dtheta = h * omega;
  // d/dtheta cos(phi) = -sin(phi), d/domega cos(phi) = -a sin(phi), and so on.
  r.gx[0] = -v * S[0], r.gx[1] = C[0], r.gx[2] = -v * S[1];
  r.gy[0] = v * C[0], r.gy[1] = S[0], r.gy[2] = v * C[1];
  const double hx[3][3] = {{-v * C[0], -S[0], -v * C[1]}, {-S[0], 0.0, -S[1]}, {-v * C[1], -S[1], -v * C[2]}};
  const double hy[3][3] = {{-v * S[0], C[0], -v * S[1]}, {C[0], 0.0, C[1]}, {-v * S[1], C[1], -v * S[2]}};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r.hx[a][b] = hx[a][b], r.hy[a][b] = hy[a][b];
  return r;
}

}  // namespace wmr::unicycle
