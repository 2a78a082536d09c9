#include "core/ocp/terminal_region.hpp"

#include "core/ocp/terminal_region_pieces.hpp"
#include "core/util/dual.hpp"

namespace wmr {

namespace {
using D3 = ad::Dual<double, 3>;
using H3 = ad::Dual2<3>;
}  // namespace

void TerminalRegion::bounds(double* lo, double* hi) const {
  lo[0] = 0.0, hi[0] = kNoBound;    // (18) |x_eT| >= |y_eT|
  lo[1] = -kNoBound, hi[1] = 0.0;   // (18) y_eT theta_eT <= 0
}

void TerminalRegion::constraints(const State& xN, const ReferenceSample& r, double* h) const {
  region(xN(0), xN(1), xN(2), r, h[0], h[1]);
}

void TerminalRegion::jacobian(const State& xN, const ReferenceSample& r, int row0, int col0,
                              TripletSink& out) const {
  D3 h1, h2;
  region(ad::seed1<3>(xN(0), 0), ad::seed1<3>(xN(1), 1), ad::seed1<3>(xN(2), 2), r, h1, h2);
  for (int j = 0; j < 3; ++j) out.add(row0, col0 + j, h1.d[j]);
  for (int j = 0; j < 3; ++j) out.add(row0 + 1, col0 + j, h2.d[j]);
}

double TerminalRegion::cost(const State& xN, const ReferenceSample& r) const {
  return terminalCost(xN(0), xN(1), xN(2), r);
}

void TerminalRegion::addCostGradient(const State& xN, const ReferenceSample& r, double* g) const {
  const D3 c = terminalCost(ad::seed1<3>(xN(0), 0), ad::seed1<3>(xN(1), 1),
                            ad::seed1<3>(xN(2), 2), r);
  for (int j = 0; j < 3; ++j) g[j] += c.d[j];
}

void TerminalRegion::hessian(const State& xN, const ReferenceSample& r, double sigma,
                             const double* mu, int col0, TripletSink& out) const {
  const H3 X = ad::seed2<3>(xN(0), 0), Y = ad::seed2<3>(xN(1), 1), T = ad::seed2<3>(xN(2), 2);
  const H3 g = terminalCost(X, Y, T, r);
  H3 h1, h2;
  region(X, Y, T, r, h1, h2);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b <= a; ++b)
      out.add(col0 + a, col0 + b,
              sigma * ad::hessian(g, a, b) + mu[0] * ad::hessian(h1, a, b) +
                  mu[1] * ad::hessian(h2, a, b));
}

std::shared_ptr<TerminalPieces> TerminalRegion::regularPieces() const {
  return std::make_shared<TerminalRegionPieces>();
}

}  // namespace wmr
