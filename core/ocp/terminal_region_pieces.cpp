#include "core/ocp/terminal_region_pieces.hpp"

#include <cmath>

#include "core/model/unicycle.hpp"
#include "core/ocp/error_derivatives.hpp"
#include "core/ocp/terminal_region.hpp"

namespace wmr {

namespace {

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

// The rows are linear in the error state, h = A e, so their Jacobian is A J_e and their
// curvature that of e (core/ocp/error_derivatives.hpp).
void TerminalRegionPieces::jacobian(const State& xN, const ReferenceSample& r, int row0, int col0,
                                    TripletSink& out) const {
  const ErrorDerivatives d = errorDerivatives(xN, r);
  double A[3][3];
  rowMatrix(A);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out.add(row0 + i, col0 + j, A[i][0] * d.J[0][j] + A[i][1] * d.J[1][j] + A[i][2] * d.J[2][j]);
}

void TerminalRegionPieces::rowMatrix(double (&A)[3][3]) const {
  for (int j = 0; j < 3; ++j) {
    const double unit[3] = {j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0, j == 2 ? 1.0 : 0.0};
    double h[3];
    rows(unit[0], unit[1], unit[2], p_, h);
    for (int i = 0; i < 3; ++i) A[i][j] = h[i];
  }
}

double TerminalRegionPieces::cost(const State& xN, const ReferenceSample& r) const {
  return TerminalRegion::terminalCost(xN(0), xN(1), xN(2), r);  // (12)
}

// (12), g = 1/2 e' e: gradient J_e' e; Hessian J_e' J_e + sum_j e_j d2 e_j.
void TerminalRegionPieces::addCostGradient(const State& xN, const ReferenceSample& r,
                                           double* g) const {
  const ErrorDerivatives d = errorDerivatives(xN, r);
  for (int j = 0; j < 3; ++j) g[j] += d.e[0] * d.J[0][j] + d.e[1] * d.J[1][j] + d.e[2] * d.J[2][j];
}

void TerminalRegionPieces::hessian(const State& xN, const ReferenceSample& r, double sigma,
                                   const double* mu, int col0, TripletSink& out) const {
  const ErrorDerivatives d = errorDerivatives(xN, r);
  double A[3][3];
  rowMatrix(A);
  // The weight of each error coordinate's curvature: sigma e_j from the cost, mu' A_j from
  // the rows; theta_e has none.
  double w[2];
  for (int j = 0; j < 2; ++j) w[j] = sigma * d.e[j] + mu[0] * A[0][j] + mu[1] * A[1][j] + mu[2] * A[2][j];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b <= a; ++b) {
      double v = w[0] * d.H[0][a][b] + w[1] * d.H[1][a][b];
      for (int j = 0; j < 3; ++j) v += sigma * d.J[j][a] * d.J[j][b];
      out.add(col0 + a, col0 + b, v);
    }
}

}  // namespace wmr
