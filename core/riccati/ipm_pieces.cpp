#include "core/riccati/ipm_solver.hpp"

// The terminal set as pieces (TerminalPieces, RiccatiOptions::regularPieces): which piece a
// solve is on, and the moves to a neighbour downhill of a solution.

namespace wmr::riccati {

bool IpmSolver::selectPiece() {
  if (!pieces_) return false;
  // The selected piece while it holds x_N, to within the rows' relaxation: on the line where
  // two pieces meet, the signs of rounding errors would otherwise pick one at random.
  if (terminalSidesHold(0.0)) return false;
  const int p = pieces_->pieceOf(it_.x[d_.N], refs_[d_.N]);
  if (p == pieces_->piece()) return false;
  pieces_->setPiece(p);
  it_.y.setZero();
  return true;
}

bool IpmSolver::terminalSidesHold(double tol) const {
  TermVec h;
  fn_.terminalRows(it_.x[d_.N], refs_[d_.N], h);
  for (int j = 0; j < d_.ni; ++j)
    if (inSign_[j] * (h(inRow_[j]) - inBound_[j]) < -tol) return false;
  return true;
}

int IpmSolver::downhillPiece() const {
  if (!pieces_) return -1;
  double m[kMaxTerminalRows] = {};
  for (int j = 0; j < d_.ne; ++j) m[eqRow_[j]] += it_.nu(j);
  for (int j = 0; j < d_.ni; ++j) m[inRow_[j]] += inSign_[j] * it_.y(j);
  return pieces_->neighbourDownhill(it_.x[d_.N], refs_[d_.N], m);
}

// The piece that holds the start's x_N need not be the one the plan can reach: from far
// away, a short horizon may end in the cone on the other side (forward-90 at N = 10 from
// (-0.49, -1.00, -2.30): infeasible on its first piece every step, solved on another;
// parallel-0 from (-2.49, -1.00, -2.30): the iteration limit, the terminal rows still
// violated by metres). Such a solve tries the other pieces from the same start (kept_) while
// the deadline allows; an iteration limit with the rows met is the caller's budget spent.
IpmResult IpmSolver::otherPieces(IpmResult res, bool warm,
                                 std::chrono::steady_clock::time_point deadline, double muStart) {
  const auto outOfReach = [&](const IpmResult& r) {
    return r.status == IpmStatus::Infeasible ||
           (r.status == IpmStatus::IterationLimit && !terminalSidesHold(o_.feasTolerance));
  };
  if (!outOfReach(res)) return res;
  const int first = pieces_->piece(), n = pieces_->pieces();
  int iterations = res.iterations;
  for (int k = 1; k < n && std::chrono::steady_clock::now() < deadline; ++k) {
    it_ = kept_;
    pieces_->setPiece((first + k) % n);
    it_.y.setZero();
    IpmResult tried = iterate(warm, deadline, muStart);
    tried.iterations = iterations += tried.iterations;
    res = tried;
    if (!outOfReach(res)) break;
  }
  return res;
}

IpmResult IpmSolver::moveAcrossPieces(IpmResult res, std::chrono::steady_clock::time_point deadline) {
  // A solution on (or next to) a face that its piece shares with a neighbour, where the
  // multipliers say the whole set (18) lets the cost fall across it, is not the problem's
  // local minimum but its piece's: solve again on the neighbour from it, and keep whichever
  // is lower. Each move accepted lowers the cost, so the pieces cannot cycle; at most one
  // move per piece.
  for (int move = 0; move + 1 < pieces_->pieces() && solved(res.status); ++move) {
    const int next = downhillPiece();
    if (next < 0 || std::chrono::steady_clock::now() >= deadline) break;
    const int from = pieces_->piece();
    const double before = cost();
    kept_ = it_;
    pieces_->setPiece(next);
    // The neighbour's rows start on their faces (slacks from the rows, initialize()) with
    // multipliers of the size held at the vertex, not restarted from the barrier.
    it_.y.setConstant(o_.pieceMoveMultiplier);
    IpmResult moved = iterate(true, deadline, 0.0);
    moved.iterations += res.iterations;
    moved.restorations += res.restorations;
    moved.regularisations += res.regularisations;
    if (solved(moved.status) && cost() < before) {
      res = moved;
      continue;
    }
    it_ = kept_;
    pieces_->setPiece(from);
    res.iterations = moved.iterations;
    break;
  }
  return res;
}

}  // namespace wmr::riccati
