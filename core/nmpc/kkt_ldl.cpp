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

// Reused between calls so that a factorisation allocates nothing once warm. One per
// thread: the functions are reentrant.
struct Workspace {
  std::vector<int> inverse, colStart, rowIndex, next, mark, stack, pattern, filled;
  std::vector<double> value, y;
};

Workspace& workspace() {
  thread_local Workspace w;
  return w;
}

// The ordered matrix's upper triangle by columns into w.colStart / w.rowIndex (and, given
// values, w.value; duplicates stay separate and are summed by the factorisation).
void orderedUpper(const Triplets& a, const double* values, Workspace& w) {
  const int n = a.n;
  w.colStart.assign(n + 1, 0);
  const auto position = [&](size_t t, int& i, int& j) {
    const int r = a.row[t] - 1, c = a.col[t] - 1;
    if (!inRange(r, n) || !inRange(c, n)) return false;
    i = std::min(w.inverse[r], w.inverse[c]), j = std::max(w.inverse[r], w.inverse[c]);
    return true;
  };
  int i = 0, j = 0;
  for (size_t t = 0; t < a.row.size(); ++t)
    if (position(t, i, j)) ++w.colStart[j + 1];
  for (int k = 0; k < n; ++k) w.colStart[k + 1] += w.colStart[k];
  w.rowIndex.resize(w.colStart[n]);
  if (values) w.value.resize(w.colStart[n]);
  w.next.assign(w.colStart.begin(), w.colStart.end() - 1);
  for (size_t t = 0; t < a.row.size(); ++t) {
    if (!position(t, i, j)) continue;
    w.rowIndex[w.next[j]] = i;
    if (values) w.value[w.next[j]] = values[t];
    ++w.next[j];
  }
}

void invert(std::span<const int> perm, std::vector<int>& inverse) {
  inverse.resize(perm.size());
  for (size_t k = 0; k < perm.size(); ++k) inverse[perm[k]] = static_cast<int>(k);
}

}  // namespace

long analyse(const Triplets& a, const Analysis& out) {
  const int n = a.n;
  const Graph g = adjacency(a);
  const int p = firstMultiplier(g, n);
  const std::vector<int> primal = primalOrder(g, n, p);

  // Each multiplier goes right after its last primal neighbour in the primal order.
  std::vector<int> rank(p);
  for (int r = 0; r < p; ++r) rank[primal[r]] = r;
  std::vector<std::vector<int>> after(p + 1);  // after[p]: multipliers without a neighbour
  for (int d = p; d < n; ++d) {
    int last = -1;
    for (int i : g.of(d)) last = std::max(last, rank[i]);
    after[last < 0 ? p : last].push_back(d);
  }
  int k = 0;
  for (int r = 0; r <= p; ++r) {
    if (r < p) out.perm[k++] = primal[r];
    for (int d : after[r]) out.perm[k++] = d;
  }

  // Elimination tree and column counts of L, by walking each row's entries up the tree.
  Workspace& w = workspace();
  invert(out.perm, w.inverse);
  orderedUpper(a, nullptr, w);
  w.mark.assign(n, -1);
  long nnz = 0;
  for (int col = 0; col < n; ++col) {
    out.parent[col] = -1, out.count[col] = 0, w.mark[col] = col;
    for (int q = w.colStart[col]; q < w.colStart[col + 1]; ++q) {
      for (int i = w.rowIndex[q]; i != -1 && w.mark[i] != col; i = out.parent[i]) {
        if (out.parent[i] == -1) out.parent[i] = col;
        ++out.count[i], ++nnz;
        w.mark[i] = col;
      }
    }
  }
  return nnz;
}

FactorInfo factorize(const Triplets& a, std::span<const double> values, const Analysis& an,
                     const Factor& f, double pivotTolerance) {
  const int n = a.n;
  Workspace& w = workspace();
  invert(an.perm, w.inverse);
  orderedUpper(a, values.data(), w);

  f.colStart[0] = 0;
  for (int k = 0; k < n; ++k) f.colStart[k + 1] = f.colStart[k] + an.count[k];
  w.y.assign(n, 0.0);
  w.mark.assign(n, -1);
  w.filled.assign(n, 0);
  w.stack.resize(n), w.pattern.resize(n);

  // Up-looking: row k of L from a sparse triangular solve with the rows above it, whose
  // pattern is the set of tree paths from the entries of column k of the upper triangle.
  FactorInfo info;
  for (int k = 0; k < n; ++k) {
    int top = n;
    w.mark[k] = k;
    for (int q = w.colStart[k]; q < w.colStart[k + 1]; ++q) {
      int i = w.rowIndex[q];
      w.y[i] += w.value[q];
      int len = 0;
      for (; i != -1 && w.mark[i] != k; i = an.parent[i]) w.stack[len++] = i, w.mark[i] = k;
      while (len > 0) w.pattern[--top] = w.stack[--len];
    }
    double d = w.y[k];
    double cancelled = std::abs(d);  // the size of the terms that d is the sum of
    w.y[k] = 0.0;
    for (; top < n; ++top) {
      const int i = w.pattern[top];
      const double yi = w.y[i];
      w.y[i] = 0.0;
      const int begin = f.colStart[i], end = begin + w.filled[i];
      for (int q = begin; q < end; ++q) w.y[f.rowIndex[q]] -= f.L[q] * yi;
      const double lki = yi / f.D[i];
      d -= lki * yi;
      cancelled += std::abs(lki * yi);
      f.rowIndex[end] = k, f.L[end] = lki;
      ++w.filled[i];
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
