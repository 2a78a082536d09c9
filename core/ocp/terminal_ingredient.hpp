#pragma once
// The terminal ingredient of the optimal control problem (6): what the problem adds on the
// predicted terminal state x_N = x(t + T). The paper's two stabilizing designs are two of
// them, the terminal equality (8)-(9) and the terminal region (18) with terminal cost (12)
// (design (10)); a third, none, is the baseline. A solver sees rows, bounds, a cost and their
// derivatives, never the design: a new terminal design is one new class, registered with
// its name in core/ocp/terminal_designs.hpp.
#include <memory>

#include "core/model/types.hpp"
#include "core/ocp/triplets.hpp"
#include "core/reference/reference.hpp"

namespace wmr {

class TerminalPieces;

class TerminalIngredient {
 public:
  virtual ~TerminalIngredient() = default;

  // Constraint rows on x_N, lo <= h(x_N) <= hi, with +-kNoBound for a missing side.
  static constexpr double kNoBound = 1e20;  // beyond Ipopt's nlp_upper_bound_inf
  virtual int rows() const = 0;
  virtual void bounds(double* lo, double* hi) const = 0;
  virtual void constraints(const State& xN, const ReferenceSample& r, double* h) const = 0;
  // dh/dx_N as triplets (row0 + row, col0 + component of x_N, value): pattern and values.
  virtual void jacobian(const State& xN, const ReferenceSample& r, int row0, int col0,
                        TripletSink& out) const = 0;

  // The terminal cost V_f(x_N) added to the sum of stage costs, and its gradient (added
  // into g[0..2]).
  virtual double cost(const State& /*xN*/, const ReferenceSample& /*r*/) const { return 0.0; }
  virtual void addCostGradient(const State& /*xN*/, const ReferenceSample& /*r*/,
                               double* /*g*/) const {}

  // Whether the cost or the rows curve in x_N, and then the lower triangle of
  // sigma d2 V_f + sum_i mu_i d2 h_i over x_N as triplets (col0 + i, col0 + j, value).
  virtual bool curved() const { return false; }
  virtual void hessian(const State& /*xN*/, const ReferenceSample& /*r*/, double /*sigma*/,
                       const double* /*mu*/, int /*col0*/, TripletSink& /*out*/) const {}

  // Whether a cold start should first be solved without the ingredient: the region's cone
  // (18) has a vertex where its constraint qualification fails, and a roll-out toward the
  // goal ends there (core/nmpc/region_seed.hpp).
  virtual bool seedsColdStart() const { return false; }

  // A terminal set whose smooth rows lose the constraint qualification somewhere (the
  // region's cone (18) at its vertex, where the gradients of its rows vanish) may offer
  // itself as a union of pieces whose rows are regular everywhere. A new object each call,
  // owned by one solver; nullptr: the rows are regular as they are.
  virtual std::shared_ptr<TerminalPieces> regularPieces() const { return nullptr; }
};

// The terminal set as a union of pieces, one of them selected: rows(), bounds() and the
// derivatives are those of the selected piece. Every piece has the same rows, bounds and
// derivative patterns, so a solver sized for one is sized for all. A solution on one piece
// can sit on a face it shares with another, where the whole set lets the cost fall further:
// neighbourDownhill() names that piece.
class TerminalPieces : public TerminalIngredient {
 public:
  virtual int pieces() const = 0;
  virtual int piece() const = 0;  // the selected one, 0 .. pieces() - 1
  virtual void setPiece(int p) = 0;
  // The piece that holds x_N, or the nearest one where none does.
  virtual int pieceOf(const State& xN, const ReferenceSample& r) const = 0;
  // At x_N on the selected piece with the rows' multipliers (>= 0 for a row at its lower
  // bound): a piece across an active face shared with the selected one, along which the
  // cost falls to first order; -1 where there is none.
  virtual int neighbourDownhill(const State& xN, const ReferenceSample& r,
                                const double* multipliers) const = 0;
};

// None: no terminal constraint, no terminal cost.
class NoTerminal final : public TerminalIngredient {
 public:
  int rows() const override { return 0; }
  void bounds(double*, double*) const override {}
  void constraints(const State&, const ReferenceSample&, double*) const override {}
  void jacobian(const State&, const ReferenceSample&, int, int, TripletSink&) const override {}
};

}  // namespace wmr
