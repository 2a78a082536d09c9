#pragma once
// Design (10): the terminal cost (12), g = 1/2 x_e' x_e, and the terminal region (18) as two
// smooth inequalities on the terminal error state:
//   h1 = x_eT^2 - y_eT^2 >= 0   (|x_eT| >= |y_eT|)
//   h2 = y_eT theta_eT   <= 0   (the closed form of y_eT theta_eT < 0)
// Both are templates on the scalar so that ad::Dual gives their exact derivatives.
#include "core/model/unicycle.hpp"
#include "core/ocp/terminal_ingredient.hpp"

namespace wmr {

class TerminalRegion final : public TerminalIngredient {
 public:
  template <class T>
  static T terminalCost(const T& x, const T& y, const T& th, const ReferenceSample& r) {
    const auto e = unicycle::error(x, y, th, r.x, r.y, r.theta);
    return 0.5 * (e.xe * e.xe + e.ye * e.ye + e.the * e.the);  // (12)
  }
  template <class T>
  static void region(const T& x, const T& y, const T& th, const ReferenceSample& r, T& h1, T& h2) {
    const auto e = unicycle::error(x, y, th, r.x, r.y, r.theta);
    h1 = e.xe * e.xe - e.ye * e.ye;  // (18)
    h2 = e.ye * e.the;
  }

  int rows() const override { return 2; }
  void bounds(double* lo, double* hi) const override;
  void constraints(const State& xN, const ReferenceSample& r, double* h) const override;
  void jacobian(const State& xN, const ReferenceSample& r, int row0, int col0,
                TripletSink& out) const override;
  double cost(const State& xN, const ReferenceSample& r) const override;
  void addCostGradient(const State& xN, const ReferenceSample& r, double* g) const override;
  bool curved() const override { return true; }
  void hessian(const State& xN, const ReferenceSample& r, double sigma, const double* mu,
               int col0, TripletSink& out) const override;
  bool seedsColdStart() const override { return true; }
  // The four polyhedral cones of terminal_region_pieces.hpp.
  std::shared_ptr<TerminalPieces> regularPieces() const override;
};

}  // namespace wmr
