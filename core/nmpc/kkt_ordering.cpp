#include "core/nmpc/kkt_ordering.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <utility>

namespace wmr::nmpc::ldl {

namespace {

bool inRange(int i, int n) { return i >= 0 && i < n; }

}  // namespace

KktOrdering::KktOrdering(const Triplets& a) : n_(a.n) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(2 * a.row.size());
  for (size_t t = 0; t < a.row.size(); ++t) {
    const int r = a.row[t] - 1, c = a.col[t] - 1;
    if (!inRange(r, n_) || !inRange(c, n_) || r == c) continue;
    edges.emplace_back(r, c), edges.emplace_back(c, r);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  start_.assign(n_ + 1, 0);
  for (const auto& e : edges) ++start_[e.first + 1];
  for (int i = 0; i < n_; ++i) start_[i + 1] += start_[i];
  adj_.reserve(edges.size());
  for (const auto& e : edges) adj_.push_back(e.second);

  // Ipopt orders its augmented system as (x, s, y_c, y_d): the multipliers are the longest
  // trailing block without an off-diagonal entry inside it.
  int last = -1;
  for (const auto& [i, j] : edges)
    if (j > i) last = std::max(last, i);
  p_ = last < 0 ? n_ : last + 1;

  // Minimum degree on the primal unknowns, with each multiplier's primal neighbours joined
  // into a clique, since eliminating the multiplier couples them.
  std::vector<Eigen::Triplet<double, int>> pattern;
  for (int i = 0; i < p_; ++i) {
    pattern.emplace_back(i, i, 1.0);
    for (int j : neighbours(i))
      if (j < p_) pattern.emplace_back(i, j, 1.0);
  }
  for (int d = p_; d < n_; ++d)
    for (int i : neighbours(d))
      for (int j : neighbours(d))
        if (i != j) pattern.emplace_back(i, j, 1.0);
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> m(p_, p_);
  m.setFromTriplets(pattern.begin(), pattern.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> amd;
  Eigen::AMDOrdering<int>()(m, amd);
  primal_.assign(amd.indices().data(), amd.indices().data() + p_);

  std::vector<int> slot(n_, -1);
  for (int i = 0; i < p_; ++i) {
    const auto nb = neighbours(i);
    if (!nb.empty() && std::all_of(nb.begin(), nb.end(), [&](int j) { return j >= p_; }))
      slot[i] = static_cast<int>(isolated_.size()), isolated_.push_back(i);
  }
  std::vector<std::vector<std::pair<int, char>>> entries(isolated_.size());
  for (size_t t = 0; t < a.row.size(); ++t) {
    const int r = a.row[t] - 1, c = a.col[t] - 1;
    if (!inRange(r, n_) || !inRange(c, n_)) continue;
    if (slot[r] >= 0) entries[slot[r]].emplace_back(int(t), char(r == c));
    if (c != r && slot[c] >= 0) entries[slot[c]].emplace_back(int(t), char(0));
  }
  entryStart_.assign(1, 0);
  for (const auto& list : entries) {
    for (const auto& [t, diagonal] : list) entry_.push_back(t), entryIsDiagonal_.push_back(diagonal);
    entryStart_.push_back(static_cast<int>(entry_.size()));
  }
}

std::vector<char> KktOrdering::flags(std::span<const double> values) const {
  std::vector<char> f(isolated_.size(), 0);
  for (size_t k = 0; k < isolated_.size(); ++k) {
    double diagonal = 0.0, coupling = 0.0;
    for (int e = entryStart_[k]; e < entryStart_[k + 1]; ++e) {
      const double v = values[entry_[e]];
      if (entryIsDiagonal_[e]) diagonal += v;
      else coupling = std::max(coupling, std::abs(v));
    }
    f[k] = !(std::abs(diagonal) > 1e-8 * coupling);
  }
  return f;
}

std::vector<int> KktOrdering::order(const std::vector<char>& flagged) const {
  std::vector<char> late(n_, 0);  // the flagged unknowns that have a multiplier to follow
  std::vector<int> rank(n_, -1);
  int r = 0;
  for (int i : primal_) rank[i] = r++;
  const auto lastPlaced = [&](int d) {  // the last primal neighbour placed in primal order
    int last = -1;
    for (int i : neighbours(d))
      if (!late[i]) last = std::max(last, rank[i]);
    return last;
  };
  for (size_t k = 0; k < isolated_.size(); ++k) late[isolated_[k]] = flagged[k];
  // A flagged unknown follows the first of its multipliers that couples to something placed
  // in primal order; one without such a multiplier keeps its place.
  std::vector<int> follows(n_, -1);
  for (int i : isolated_) {
    if (!late[i]) continue;
    int best = -1, bestKey = 0;
    for (int d : neighbours(i)) {
      const int key = lastPlaced(d);
      if (key >= 0 && (best < 0 || key < bestKey)) best = d, bestKey = key;
    }
    if (best < 0) late[i] = 0;
    follows[i] = best;
  }

  std::vector<std::vector<int>> afterPrimal(p_), afterMultiplier(n_), afterLate(n_);
  std::vector<int> tail;
  for (int d = p_; d < n_; ++d) {
    const int key = lastPlaced(d);
    if (key >= 0) {
      afterPrimal[primal_[key]].push_back(d);
      continue;
    }
    int only = -1, count = 0;
    for (int i : neighbours(d))
      if (late[i]) only = i, ++count;
    (count == 1 ? afterLate[only] : tail).push_back(d);
  }
  for (int i = 0; i < p_; ++i)
    if (late[i]) afterMultiplier[follows[i]].push_back(i);

  std::vector<int> perm;
  perm.reserve(n_);
  for (int i : primal_) {
    if (late[i]) continue;
    perm.push_back(i);
    for (int d : afterPrimal[i]) {
      perm.push_back(d);
      for (int j : afterMultiplier[d]) {
        perm.push_back(j);
        perm.insert(perm.end(), afterLate[j].begin(), afterLate[j].end());
      }
    }
  }
  perm.insert(perm.end(), tail.begin(), tail.end());
  return perm;
}

}  // namespace wmr::nmpc::ldl
