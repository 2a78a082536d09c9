#pragma once
// The terminal set as pieces (TerminalPieces, RiccatiOptions::regularPieces) in IpmSolver's
// solves: which piece a solve is on, the other pieces when the start's cannot be reached,
// and the moves to a neighbour downhill of a solution. Part of IpmSolver, whose iterate,
// rows and iteration it uses; it keeps the pieces and the iterate to go back to.
#include <chrono>
#include <memory>

#include "core/ocp/terminal_ingredient.hpp"
#include "core/riccati/ipm_memory.hpp"

namespace wmr::riccati {

class IpmSolver;
struct IpmResult;

class PieceSearch {
 public:
  // pieces: null for the ingredient's own rows, where select() does nothing and solve() is
  // one iteration.
  PieceSearch(IpmSolver& solver, std::shared_ptr<TerminalPieces> pieces, const RiccatiDims& d);
  PieceSearch(const PieceSearch&) = delete;
  PieceSearch& operator=(const PieceSearch&) = delete;

  // The piece that holds the solver's x_N; a change restarts the multipliers of the terminal
  // rows (y = 0: IpmSolver::initialize sets them from the barrier). True on a change.
  bool select();
  // A solve from the solver's iterate on the piece that holds its x_N, on the other pieces
  // while that one is out of reach, then across to downhill neighbours.
  IpmResult solve(bool warm, std::chrono::steady_clock::time_point deadline, double muStart);

 private:
  // Whether the solver's x_N meets every terminal inequality side to within tol (past the
  // relaxed bound).
  bool sidesHold(double tol) const;
  // The neighbouring piece downhill of the solution in the solver's iterate (TerminalPieces::
  // neighbourDownhill), -1: none.
  int downhill() const;
  // After a solve from kept_ that did not reach its piece (infeasible, or the iteration limit
  // with the terminal rows violated): the same start on the other pieces, until one does.
  IpmResult otherPieces(IpmResult res, bool warm, std::chrono::steady_clock::time_point deadline,
                        double muStart);
  // After a solve ending in `res`: the moves to downhill neighbours while they lower the cost.
  IpmResult moveAcross(IpmResult res, std::chrono::steady_clock::time_point deadline);

  IpmSolver& s_;
  std::shared_ptr<TerminalPieces> pieces_;
  Iterate kept_;  // the start while other pieces are tried; the solution while a neighbour is
};

}  // namespace wmr::riccati
