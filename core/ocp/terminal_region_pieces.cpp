#include "core/ocp/terminal_region_pieces.hpp"

#include <cmath>

#include "core/model/unicycle.hpp"
#include "core/ocp/terminal_region.hpp"
#include "core/util/dual.hpp"

namespace wmr {

namespace {
using D3 = ad::Dual<double, 3>;
using H3 = ad::Dual2<3>;

template <class T>
void pieceRows(const T& x, const T& y, const T& th, const ReferenceSample& r, RegionPiece p, T* h) {
  const auto e = unicycle::error(x, y, th, r.x, r.y, r.theta);
  TerminalRegionPieces::rows(e.xe, e.ye, e.the, p, h);
}
}  // namespace

RegionPiece regionPieceOf(double xe, double ye, double the) {
  RegionPiece p;
  p.sx = xe >= 0.0 ? 1.0 : -1.0;
  if (std::abs(ye) >= std::abs(the)) p.sy = ye >= 0.0 ? 1.0 : -1.0;
  else p.sy = the > 0.0 ? -1.0 : 1.0;
  return p;
}

int TerminalRegionPieces::pieceOf(const State& xN, const ReferenceSample& r) const {
  const auto e = unicycle::error(xN(0), xN(1), xN(2), r.x, r.y, r.theta);
  return regionPieceOf(e.xe, e.ye, e.the).index();
}

// On the line y = theta = 0 with multipliers a (row 1) and b (row 2), the cost's gradient in
// (y, theta) is s_y (a, -b): the direction s_y (-p, q), p, q >= 0, into the piece with s_y
// flipped lowers it by a p + b q (at the vertex, where row 0 holds y at 0 too, by b q). At
// x = y = 0 with a multiplier c on row 0, moving x toward -s_x lowers it by c per unit, into
// the piece with s_x flipped.
int TerminalRegionPieces::neighbourDownhill(const State& xN, const ReferenceSample& r,
                                            const double* m) const {
  const auto e = unicycle::error(xN(0), xN(1), xN(2), r.x, r.y, r.theta);
  double h[3];
  rows(e.xe, e.ye, e.the, p_, h);
  const double near = kNearFace * std::sqrt(e.xe * e.xe + e.ye * e.ye + e.the * e.the) + kFaceFloor;
  const auto onFace = [&](int i) { return std::abs(h[i]) <= near; };
  if (onFace(1) && onFace(2) && (onFace(0) ? m[2] : std::max(m[1], m[2])) > kDownhill)
    return RegionPiece{p_.sx, -p_.sy}.index();
  if (onFace(0) && onFace(1) && m[0] > kDownhill) return RegionPiece{-p_.sx, p_.sy}.index();
  return -1;
}

void TerminalRegionPieces::bounds(double* lo, double* hi) const {
  for (int i = 0; i < 3; ++i) lo[i] = 0.0, hi[i] = kNoBound;
}

void TerminalRegionPieces::constraints(const State& xN, const ReferenceSample& r, double* h) const {
  pieceRows(xN(0), xN(1), xN(2), r, p_, h);
}

void TerminalRegionPieces::jacobian(const State& xN, const ReferenceSample& r, int row0, int col0,
                                    TripletSink& out) const {
  D3 h[3];
  pieceRows(ad::seed1<3>(xN(0), 0), ad::seed1<3>(xN(1), 1), ad::seed1<3>(xN(2), 2), r, p_, h);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.add(row0 + i, col0 + j, h[i].d[j]);
}

double TerminalRegionPieces::cost(const State& xN, const ReferenceSample& r) const {
  return TerminalRegion::terminalCost(xN(0), xN(1), xN(2), r);  // (12)
}

void TerminalRegionPieces::addCostGradient(const State& xN, const ReferenceSample& r,
                                           double* g) const {
  const D3 c = TerminalRegion::terminalCost(ad::seed1<3>(xN(0), 0), ad::seed1<3>(xN(1), 1),
                                            ad::seed1<3>(xN(2), 2), r);
  for (int j = 0; j < 3; ++j) g[j] += c.d[j];
}

void TerminalRegionPieces::hessian(const State& xN, const ReferenceSample& r, double sigma,
                                   const double* mu, int col0, TripletSink& out) const {
  const H3 X = ad::seed2<3>(xN(0), 0), Y = ad::seed2<3>(xN(1), 1), T = ad::seed2<3>(xN(2), 2);
  const H3 g = TerminalRegion::terminalCost(X, Y, T, r);
  H3 h[3];
  pieceRows(X, Y, T, r, p_, h);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b <= a; ++b)
      out.add(col0 + a, col0 + b,
              sigma * ad::hessian(g, a, b) + mu[0] * ad::hessian(h[0], a, b) +
                  mu[1] * ad::hessian(h[1], a, b) + mu[2] * ad::hessian(h[2], a, b));
}

}  // namespace wmr
