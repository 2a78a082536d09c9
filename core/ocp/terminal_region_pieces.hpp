#pragma once
// The terminal region (18) as the union of four polyhedral cones in the error state, with the
// terminal cost (12):
//   (18) = U over s_x, s_y in {+1, -1} of
//          { s_x x_eT - s_y y_eT >= 0,  s_y y_eT >= 0,  -s_y theta_eT >= 0 }.
// On a piece, s_y y_eT >= 0 makes |y_eT| = s_y y_eT, so the first row is |x_eT| >= |y_eT|,
// and the last two give y_eT theta_eT <= 0. Each piece's rows are linear in the error state
// with independent gradients: the constraint qualification holds at the vertex, where the
// smooth rows of terminal_region.hpp have vanishing gradients and unbounded multipliers
// (docs/theory.md, "The region as four cones"). Two pieces meet on the line
// y_eT = theta_eT = 0 (s_y flips) and at x_eT = y_eT = 0 (s_x flips).
#include "core/ocp/terminal_ingredient.hpp"

namespace wmr {

struct RegionPiece {
  double sx = 1.0, sy = 1.0;  // the signs of x_eT and of y_eT (-theta_eT) on the piece
  int index() const { return (sx > 0.0 ? 0 : 1) + (sy > 0.0 ? 0 : 2); }
  static RegionPiece of(int index) { return {index & 1 ? -1.0 : 1.0, index & 2 ? -1.0 : 1.0}; }
};

// The piece that holds the error state where (18) does, else one nearest to it: s_x the
// sign of x_e; s_y that of y_e, or of -theta_e where |theta_e| is the larger (a y_e within
// rounding of 0 says nothing about the side).
RegionPiece regionPieceOf(double xe, double ye, double the);

class TerminalRegionPieces final : public TerminalPieces {
 public:
  // A row within kNearFace |e_T| (+ kFaceFloor) of 0 counts as on its face: a solution
  // 1e-5 rad off the line y = theta = 0 at |e_T| = 6 mm is a local minimum of its piece and
  // of (18), but one whose neighbour across the line is lower (the eight, step 0). A
  // multiplier above kDownhill says the cost pulls across.
  static constexpr double kNearFace = 1e-2, kFaceFloor = 1e-8, kDownhill = 1e-6;

  explicit TerminalRegionPieces(RegionPiece p = {}) : p_(p) {}

  template <class T>
  static void rows(const T& xe, const T& ye, const T& the, RegionPiece p, T* h) {
    h[0] = p.sx * xe - p.sy * ye;  // |x_eT| >= |y_eT|
    h[1] = p.sy * ye;              // y_eT theta_eT <= 0: y_eT on the piece's side ...
    h[2] = -p.sy * the;            // ... theta_eT on the other
  }

  int pieces() const override { return 4; }
  int piece() const override { return p_.index(); }
  void setPiece(int p) override { p_ = RegionPiece::of(p); }
  int pieceOf(const State& xN, const ReferenceSample& r) const override;
  int neighbourDownhill(const State& xN, const ReferenceSample& r,
                        const double* multipliers) const override;

  int rows() const override { return 3; }
  void bounds(double* lo, double* hi) const override;
  void constraints(const State& xN, const ReferenceSample& r, double* h) const override;
  void jacobian(const State& xN, const ReferenceSample& r, int row0, int col0,
                TripletSink& out) const override;
  double cost(const State& xN, const ReferenceSample& r) const override;
  void addCostGradient(const State& xN, const ReferenceSample& r, double* g) const override;
  bool curved() const override { return true; }  // the error state turns with theta
  void hessian(const State& xN, const ReferenceSample& r, double sigma, const double* mu,
               int col0, TripletSink& out) const override;
  bool seedsColdStart() const override { return true; }

 private:
  void rowMatrix(double (&A)[3][3]) const;  // h = A e on this piece

  RegionPiece p_;
};

}  // namespace wmr
