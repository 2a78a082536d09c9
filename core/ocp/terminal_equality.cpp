#include "core/ocp/terminal_equality.hpp"

namespace wmr {

void TerminalEquality::bounds(double* lo, double* hi) const {
  for (int i = 0; i < 3; ++i) lo[i] = hi[i] = 0.0;
}

void TerminalEquality::constraints(const State& xN, const ReferenceSample& r, double* h) const {
  h[0] = xN(0) - r.x;
  h[1] = xN(1) - r.y;
  h[2] = xN(2) - r.theta;
}

void TerminalEquality::jacobian(const State&, const ReferenceSample&, int row0, int col0,
                                TripletSink& out) const {
  for (int i = 0; i < 3; ++i) out.add(row0 + i, col0 + i, 1.0);
}

}  // namespace wmr
