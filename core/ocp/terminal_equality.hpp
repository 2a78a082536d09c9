#pragma once
// The terminal equality x_e(t + T) = 0, (8)-(9). With the reference heading unwrapped to the
// robot's, the error state (3) vanishes exactly when x_N equals the reference pose, so the
// three rows x_N - x_r(t + T) = 0 are linear.
#include "core/ocp/terminal_ingredient.hpp"

namespace wmr {

class TerminalEquality final : public TerminalIngredient {
 public:
  int rows() const override { return 3; }
  void bounds(double* lo, double* hi) const override;
  void constraints(const State& xN, const ReferenceSample& r, double* h) const override;
  void jacobian(const State& xN, const ReferenceSample& r, int row0, int col0,
                TripletSink& out) const override;
};

}  // namespace wmr
