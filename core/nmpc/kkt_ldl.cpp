#include "core/nmpc/kkt_ldl.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace wmr::nmpc::ldl {

namespace {

bool inRange(int i, int n) { return i >= 0 && i < n; }

// Off-diagonal neighbours of every node, 0-based and without duplicates.
struct Graph {
  std::vector<int> start, adj;
  int degree(int i) const { return start[i + 1] - start[i]; }
  std::span<const int> of(int i) const {
    return {adj.data() + start[i], static_cast<size_t>(degree(i))};
  }
};

Graph adjacency(const Triplets& a) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(2 * a.row.size());
  for (size_t t = 0; t < a.row.size(); ++t) {
    const int r = a.row[t] - 1, c = a.col[t] - 1;
    if (!inRange(r, a.n) || !inRange(c, a.n) || r == c) continue;
    edges.emplace_back(r, c), edges.emplace_back(c, r);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  Graph g;
  g.start.assign(a.n + 1, 0);
  for (const auto& [r, c] : edges) ++g.start[r + 1];
  for (int i = 0; i < a.n; ++i) g.start[i + 1] += g.start[i];
  g.adj.reserve(edges.size());
  for (const auto& e : edges) g.adj.push_back(e.second);
  return g;
}

// Ipopt orders its augmented system as (x, s, y_c, y_d): the multipliers form the longest
// trailing block without an off-diagonal entry inside it. Returns where that block starts.
int firstMultiplier(const Graph& g, int n) {
  int last = -1;  // the largest smaller end of an off-diagonal entry
  for (int i = 0; i < n; ++i)
    for (int j : g.of(i))
      if (j > i) last = std::max(last, i);
  return last < 0 ? n : last + 1;
}

// Approximate minimum degree on the primal unknowns [0, p), with each multiplier's primal
// neighbours joined into a clique, since eliminating the multiplier later couples them.
std::vector<int> primalOrder(const Graph& g, int n, int p) {
  std::vector<Eigen::Triplet<double, int>> entries;
  for (int i = 0; i < p; ++i) {
    entries.emplace_back(i, i, 1.0);
    for (int j : g.of(i))
      if (j < p) entries.emplace_back(i, j, 1.0);
  }
  for (int d = p; d < n; ++d) {
    const auto nb = g.of(d);
    for (int i : nb)
      for (int j : nb)
        if (i != j) entries.emplace_back(i, j, 1.0);
  }
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> pattern(p, p);
  pattern.setFromTriplets(entries.begin(), entries.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;
  Eigen::AMDOrdering<int>()(pattern, order);
  return {order.indices().data(), order.indices().data() + p};
}

// The multiplier-after-primal ordering of the header comment.
std::vector<int> kktOrder(const Triplets& a) {
  const int n = a.n;
  const Graph g = adjacency(a);
  const int p = firstMultiplier(g, n);
  const std::vector<int> primal = primalOrder(g, n, p);
  std::vector<int> rank(p);
  for (int r = 0; r < p; ++r) rank[primal[r]] = r;
  std::vector<std::vector<int>> after(p + 1);  // after[p]: multipliers without a neighbour
  for (int d = p; d < n; ++d) {
    int last = -1;
    for (int i : g.of(d)) last = std::max(last, rank[i]);
    after[last < 0 ? p : last].push_back(d);
  }
  std::vector<int> perm;
  perm.reserve(n);
  for (int r = 0; r <= p; ++r) {
    if (r < p) perm.push_back(primal[r]);
    perm.insert(perm.end(), after[r].begin(), after[r].end());
  }
  return perm;
}

// Everything that depends on the pattern alone. Ipopt hands over the same pattern at every
// iteration and, through ReOptimizeTNLP, at every solve, but asks for a new analysis at
// each solve: computing this once per pattern leaves the factorisation only arithmetic.
struct Symbolic {
  int n = 0;
  std::vector<int> row, col;            // the pattern it was made for
  std::vector<int> perm, parent, count;  // perm[new] = old; elimination tree; column counts
  std::vector<int> slot;                // triplet -> entry of the ordered upper triangle, or -1
  std::vector<int> aStart, aRow;        // ordered upper triangle by columns, duplicates merged
  std::vector<int> lStart, lRow;        // L by columns
  std::vector<int> rStart, rCol, rPos;  // L by rows, ascending, and each entry's place in L

  bool matches(const Triplets& a) const {
    return n == a.n && std::equal(row.begin(), row.end(), a.row.begin(), a.row.end()) &&
           std::equal(col.begin(), col.end(), a.col.begin(), a.col.end());
  }
};

Symbolic makeSymbolic(const Triplets& a, std::vector<int> perm) {
  const int n = a.n;
  Symbolic s;
  s.n = n;
  s.row.assign(a.row.begin(), a.row.end());
  s.col.assign(a.col.begin(), a.col.end());
  s.perm = std::move(perm);
  std::vector<int> inverse(n);
  for (int k = 0; k < n; ++k) inverse[s.perm[k]] = k;

  // The ordered upper triangle: (i, j) with i <= j, by columns, one entry per position.
  const size_t nz = a.row.size();
  std::vector<std::pair<int, int>> entries;  // (column, row)
  entries.reserve(nz);
  for (size_t t = 0; t < nz; ++t) {
    const int r = a.row[t] - 1, c = a.col[t] - 1;
    if (!inRange(r, n) || !inRange(c, n)) continue;
    const int i = std::min(inverse[r], inverse[c]), j = std::max(inverse[r], inverse[c]);
    entries.emplace_back(j, i);
  }
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
  s.aStart.assign(n + 1, 0);
  s.aRow.resize(entries.size());
  for (size_t e = 0; e < entries.size(); ++e) ++s.aStart[entries[e].first + 1], s.aRow[e] = entries[e].second;
  for (int k = 0; k < n; ++k) s.aStart[k + 1] += s.aStart[k];
  s.slot.assign(nz, -1);
  for (size_t t = 0; t < nz; ++t) {
    const int r = a.row[t] - 1, c = a.col[t] - 1;
    if (!inRange(r, n) || !inRange(c, n)) continue;
    const int i = std::min(inverse[r], inverse[c]), j = std::max(inverse[r], inverse[c]);
    const auto first = s.aRow.begin() + s.aStart[j], last = s.aRow.begin() + s.aStart[j + 1];
    s.slot[t] = static_cast<int>(std::lower_bound(first, last, i) - s.aRow.begin());
  }

  // Elimination tree and the pattern of each row of L: the tree paths from the entries of
  // the column above the diagonal (the up-looking factorisation's reach).
  s.parent.assign(n, -1);
  s.count.assign(n, 0);
  s.rStart.assign(n + 1, 0);
  std::vector<int> mark(n, -1);
  for (int k = 0; k < n; ++k) {
    mark[k] = k;
    for (int q = s.aStart[k]; q < s.aStart[k + 1]; ++q) {
      for (int i = s.aRow[q]; i != -1 && mark[i] != k; i = s.parent[i]) {
        if (s.parent[i] == -1) s.parent[i] = k;
        ++s.count[i];
        s.rCol.push_back(i);
        mark[i] = k;
      }
    }
    s.rStart[k + 1] = static_cast<int>(s.rCol.size());
    std::sort(s.rCol.begin() + s.rStart[k], s.rCol.end());
  }
  s.lStart.assign(n + 1, 0);
  for (int k = 0; k < n; ++k) s.lStart[k + 1] = s.lStart[k] + s.count[k];
  s.lRow.resize(s.rCol.size());
  s.rPos.resize(s.rCol.size());
  std::vector<int> filled(n, 0);
  for (int k = 0; k < n; ++k)
    for (int t = s.rStart[k]; t < s.rStart[k + 1]; ++t) {
      const int i = s.rCol[t], q = s.lStart[i] + filled[i]++;
      s.lRow[q] = k;
      s.rPos[t] = q;
    }
  return s;
}

// A few patterns per thread, most recent first: a thread may alternate between
// controllers (a region design and its no-terminal seed, or several horizons in a bench).
const Symbolic& symbolicFor(const Triplets& a, std::span<const int> perm = {}) {
  constexpr size_t kKept = 4;
  thread_local std::vector<Symbolic> cache;
  for (size_t e = 0; e < cache.size(); ++e) {
    if (!cache[e].matches(a)) continue;
    if (!perm.empty() && !std::equal(perm.begin(), perm.end(), cache[e].perm.begin(), cache[e].perm.end()))
      continue;
    std::rotate(cache.begin(), cache.begin() + e, cache.begin() + e + 1);
    return cache.front();
  }
  Symbolic s = makeSymbolic(a, perm.empty() ? kktOrder(a) : std::vector<int>(perm.begin(), perm.end()));
  if (cache.size() == kKept) cache.pop_back();
  cache.insert(cache.begin(), std::move(s));
  return cache.front();
}

}  // namespace

long analyse(const Triplets& a, const Analysis& out) {
  const Symbolic& s = symbolicFor(a);
  std::copy(s.perm.begin(), s.perm.end(), out.perm.begin());
  std::copy(s.parent.begin(), s.parent.end(), out.parent.begin());
  std::copy(s.count.begin(), s.count.end(), out.count.begin());
  return static_cast<long>(s.lRow.size());
}

FactorInfo factorize(const Triplets& a, std::span<const double> values, const Analysis& an,
                     const Factor& f, double pivotTolerance) {
  const Symbolic& s = symbolicFor(a, an.perm);
  const int n = a.n;
  std::copy(s.lStart.begin(), s.lStart.end(), f.colStart.begin());
  std::copy(s.lRow.begin(), s.lRow.end(), f.rowIndex.begin());

  thread_local std::vector<double> av, y;
  av.assign(s.aRow.size(), 0.0);
  for (size_t t = 0; t < s.slot.size(); ++t)
    if (s.slot[t] >= 0) av[s.slot[t]] += values[t];
  y.assign(n, 0.0);

  // Up-looking: row k of L from a sparse triangular solve with the rows above it.
  FactorInfo info;
  for (int k = 0; k < n; ++k) {
    for (int q = s.aStart[k]; q < s.aStart[k + 1]; ++q) y[s.aRow[q]] += av[q];
    double d = y[k];
    double cancelled = std::abs(d);  // the size of the terms that d is the sum of
    y[k] = 0.0;
    for (int t = s.rStart[k]; t < s.rStart[k + 1]; ++t) {
      const int i = s.rCol[t], end = s.rPos[t];
      const double yi = y[i];
      y[i] = 0.0;
      for (int q = s.lStart[i]; q < end; ++q) y[s.lRow[q]] -= f.L[q] * yi;
      const double lki = yi / f.D[i];
      d -= lki * yi;
      cancelled += std::abs(lki * yi);
      f.L[end] = lki;
    }
    f.D[k] = d;
    if (!(std::abs(d) > pivotTolerance * cancelled)) {  // also catches NaN
      ++info.zeroPivots;
      return info;  // the rows below would divide by it
    }
    if (d < 0.0) ++info.negativePivots;
  }
  return info;
}

void solve(const Factor& f, std::span<const int> perm, std::span<double> b,
           std::span<double> work) {
  const int n = static_cast<int>(perm.size());
  for (int k = 0; k < n; ++k) work[k] = b[perm[k]];
  for (int j = 0; j < n; ++j) {
    const double xj = work[j];
    for (int q = f.colStart[j]; q < f.colStart[j + 1]; ++q) work[f.rowIndex[q]] -= f.L[q] * xj;
  }
  for (int j = 0; j < n; ++j) work[j] /= f.D[j];
  for (int j = n - 1; j >= 0; --j) {
    double s = work[j];
    for (int q = f.colStart[j]; q < f.colStart[j + 1]; ++q) s -= f.L[q] * work[f.rowIndex[q]];
    work[j] = s;
  }
  for (int k = 0; k < n; ++k) b[perm[k]] = work[k];
}

}  // namespace wmr::nmpc::ldl
