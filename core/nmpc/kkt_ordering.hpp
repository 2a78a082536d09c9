#pragma once
// The elimination order of the KKT factorisation (kkt_ldl.hpp), from the pattern and, for
// one detail, the values.
//
// Primal unknowns go by approximate minimum degree, each multiplier right after the last
// primal unknown its row couples to. That keeps every pivot away from zero when W is
// positive definite, but a primal unknown with no curvature of its own (no primal neighbour
// and a zero diagonal: the last state x_N of the terminal-equality and no-terminal designs,
// which no cost touches) would be a zero pivot first. Such an unknown goes right after a
// multiplier that couples it to the rest (its continuity row), where its pivot is
// 1 / |that multiplier's pivot| > 0, and a multiplier that couples only to it follows it:
// the stage-wise order of a Riccati recursion. Which unknowns need this depends on the
// values (a slack's diagonal Sigma_s is positive, x_N's is zero until Ipopt adds delta_w),
// so flags() reads them and order() builds the order for a set of flags.
#include <span>
#include <vector>

#include "core/nmpc/kkt_ldl.hpp"

namespace wmr::nmpc::ldl {

class KktOrdering {
 public:
  explicit KktOrdering(const Triplets& a);

  // Per primal unknown without a primal neighbour: whether its diagonal is too small to
  // pivot on before its multipliers (below 1e-8 of its largest coupling).
  std::vector<char> flags(std::span<const double> values) const;
  // perm[new] = old, for these flags (all clear: the base order).
  std::vector<int> order(const std::vector<char>& flagged) const;
  int isolatedCount() const { return static_cast<int>(isolated_.size()); }

 private:
  std::span<const int> neighbours(int i) const {
    return {adj_.data() + start_[i], static_cast<size_t>(start_[i + 1] - start_[i])};
  }

  int n_ = 0, p_ = 0;                   // size; where the multipliers start
  std::vector<int> start_, adj_;        // off-diagonal neighbours, deduplicated
  std::vector<int> primal_;             // AMD order of [0, p)
  std::vector<int> isolated_;           // primal unknowns without a primal neighbour
  std::vector<int> entryStart_, entry_;  // per isolated unknown: its triplets
  std::vector<char> entryIsDiagonal_;
};

}  // namespace wmr::nmpc::ldl
