#include "core/riccati/ipm_pieces.hpp"

#include <utility>

#include "core/riccati/ipm_solver.hpp"

namespace wmr::riccati {

PieceSearch::PieceSearch(IpmSolver& solver, std::shared_ptr<TerminalPieces> pieces,
                         const RiccatiDims& d)
    : s_(solver), pieces_(std::move(pieces)), kept_(d) {}

bool PieceSearch::select() {
  if (!pieces_) return false;
  // The selected piece while it holds x_N, to within the rows' relaxation: on the line where
  // two pieces meet, the signs of rounding errors would otherwise pick one at random.
  if (sidesHold(0.0)) return false;
  const int N = s_.d_.N;
  const int p = pieces_->pieceOf(s_.it_.x[N], s_.refs_[N]);
  if (p == pieces_->piece()) return false;
  pieces_->setPiece(p);
  s_.it_.y.setZero();
  return true;
}

IpmResult PieceSearch::solve(bool warm, std::chrono::steady_clock::time_point deadline,
                             double muStart) {
  select();
  if (!pieces_) return s_.iterate(warm, deadline, muStart);
  kept_ = s_.it_;  // the start, for the other pieces
  const IpmResult res = s_.iterate(warm, deadline, muStart);
  return moveAcross(otherPieces(res, warm, deadline, muStart), deadline);
}

bool PieceSearch::sidesHold(double tol) const {
  const int N = s_.d_.N;
  TermVec h;
  s_.fn_.terminalRows(s_.it_.x[N], s_.refs_[N], h);
  for (int j = 0; j < s_.d_.ni; ++j)
    if (s_.inSign_[j] * (h(s_.inRow_[j]) - s_.inBound_[j]) < -tol) return false;
  return true;
}

int PieceSearch::downhill() const {
  const int N = s_.d_.N;
  double m[kMaxTerminalRows] = {};
  for (int j = 0; j < s_.d_.ne; ++j) m[s_.eqRow_[j]] += s_.it_.nu(j);
  for (int j = 0; j < s_.d_.ni; ++j) m[s_.inRow_[j]] += s_.inSign_[j] * s_.it_.y(j);
  return pieces_->neighbourDownhill(s_.it_.x[N], s_.refs_[N], m);
}

// The piece that holds the start's x_N need not be the one the plan can reach: from far
// away, a short horizon may end in the cone on the other side (forward-90 at N = 10 from
// (-0.49, -1.00, -2.30): infeasible on its first piece every step, solved on another;
// parallel-0 from (-2.49, -1.00, -2.30): the iteration limit, the terminal rows still
// violated by metres). Such a solve tries the other pieces from the same start (kept_) while
// the deadline allows; an iteration limit with the rows met is the caller's budget spent.
IpmResult PieceSearch::otherPieces(IpmResult res, bool warm,
                                   std::chrono::steady_clock::time_point deadline, double muStart) {
  const auto outOfReach = [&](const IpmResult& r) {
    return r.status == IpmStatus::Infeasible ||
           (r.status == IpmStatus::IterationLimit && !sidesHold(s_.o_.feasTolerance));
  };
  if (!outOfReach(res)) return res;
  const int first = pieces_->piece(), n = pieces_->pieces();
  int iterations = res.iterations;
  for (int k = 1; k < n && std::chrono::steady_clock::now() < deadline; ++k) {
    s_.it_ = kept_;
    pieces_->setPiece((first + k) % n);
    s_.it_.y.setZero();
    IpmResult tried = s_.iterate(warm, deadline, muStart);
    tried.iterations = iterations += tried.iterations;
    res = tried;
    if (!outOfReach(res)) break;
  }
  return res;
}

IpmResult PieceSearch::moveAcross(IpmResult res, std::chrono::steady_clock::time_point deadline) {
  // A solution on (or next to) a face that its piece shares with a neighbour, where the
  // multipliers say the whole set (18) lets the cost fall across it, is not the problem's
  // local minimum but its piece's: solve again on the neighbour from it, and keep whichever
  // is lower. Each move accepted lowers the cost, so the pieces cannot cycle; at most one
  // move per piece.
  for (int move = 0; move + 1 < pieces_->pieces() && solved(res.status); ++move) {
    const int next = downhill();
    if (next < 0 || std::chrono::steady_clock::now() >= deadline) break;
    const int from = pieces_->piece();
    const double before = s_.cost();
    kept_ = s_.it_;
    pieces_->setPiece(next);
    // The neighbour's rows start on their faces (slacks from the rows, initialize()) with
    // multipliers of the size held at the vertex, not restarted from the barrier.
    s_.it_.y.setConstant(s_.o_.pieceMoveMultiplier);
    IpmResult moved = s_.iterate(true, deadline, 0.0);
    moved.iterations += res.iterations;
    moved.restorations += res.restorations;
    moved.regularisations += res.regularisations;
    if (solved(moved.status) && s_.cost() < before) {
      res = moved;
      continue;
    }
    s_.it_ = kept_;
    pieces_->setPiece(from);
    res.iterations = moved.iterations;
    break;
  }
  return res;
}

}  // namespace wmr::riccati
