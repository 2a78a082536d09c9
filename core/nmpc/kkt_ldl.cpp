#include "core/nmpc/kkt_ldl.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "core/nmpc/kkt_ordering.hpp"

namespace wmr::nmpc::ldl {

namespace {

bool inRange(int i, int n) { return i >= 0 && i < n; }

// Everything that depends on the pattern and the order alone. Ipopt hands over the same
// pattern at every iteration and, through ReOptimizeTNLP, at every solve, but asks for a new
// analysis at each solve: computing this once per pattern and order leaves the
// factorisation only arithmetic.
struct Symbolic {
  std::vector<int> perm, parent, count;  // perm[new] = old; elimination tree; column counts
  std::vector<int> slot;                // triplet -> entry of the ordered upper triangle, or -1
  std::vector<int> aStart, aRow;        // ordered upper triangle by columns, duplicates merged
  std::vector<int> lStart, lRow;        // L by columns
  std::vector<int> rStart, rCol, rPos;  // L by rows, ascending, and each entry's place in L
};

Symbolic makeSymbolic(const Triplets& a, std::vector<int> perm) {
  const int n = a.n;
  Symbolic s;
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

// One pattern: its ordering and the symbolic factorisations of the orders used so far (the
// base order, and the one with x_N after its continuity row while delta_w = 0).
struct Plan {
  int n = 0;
  std::vector<int> row, col;
  KktOrdering ordering;
  std::vector<std::pair<std::vector<char>, Symbolic>> variants;  // most recent first

  explicit Plan(const Triplets& a)
      : n(a.n), row(a.row.begin(), a.row.end()), col(a.col.begin(), a.col.end()), ordering(a) {}
  bool matches(const Triplets& a) const {
    return n == a.n && std::equal(row.begin(), row.end(), a.row.begin(), a.row.end()) &&
           std::equal(col.begin(), col.end(), a.col.begin(), a.col.end());
  }
  const Symbolic& variant(const Triplets& a, const std::vector<char>& flags) {
    constexpr size_t kKept = 4;
    for (size_t e = 0; e < variants.size(); ++e)
      if (variants[e].first == flags) {
        std::rotate(variants.begin(), variants.begin() + e, variants.begin() + e + 1);
        return variants.front().second;
      }
    if (variants.size() == kKept) variants.pop_back();
    variants.insert(variants.begin(), {flags, makeSymbolic(a, ordering.order(flags))});
    return variants.front().second;
  }
};

// A few patterns per thread, most recent first: a thread may alternate between
// controllers (a region design and its no-terminal seed, or several horizons in a bench).
Plan& planFor(const Triplets& a) {
  constexpr size_t kKept = 4;
  thread_local std::vector<std::unique_ptr<Plan>> plans;
  for (size_t e = 0; e < plans.size(); ++e)
    if (plans[e]->matches(a)) {
      std::rotate(plans.begin(), plans.begin() + e, plans.begin() + e + 1);
      return *plans.front();
    }
  if (plans.size() == kKept) plans.pop_back();
  plans.insert(plans.begin(), std::make_unique<Plan>(a));
  return *plans.front();
}

const Symbolic& symbolicFor(const Triplets& a, std::span<const double> values) {
  Plan& plan = planFor(a);
  const std::vector<char> flags = values.empty()
                                      ? std::vector<char>(plan.ordering.isolatedCount(), 0)
                                      : plan.ordering.flags(values);
  return plan.variant(a, flags);
}

}  // namespace

long analyse(const Triplets& a, const Analysis& out) {
  const Symbolic& s = symbolicFor(a, {});
  std::copy(s.perm.begin(), s.perm.end(), out.perm.begin());
  std::copy(s.parent.begin(), s.parent.end(), out.parent.begin());
  std::copy(s.count.begin(), s.count.end(), out.count.begin());
  return static_cast<long>(s.lRow.size());
}

long factorNonzerosBound(const Triplets& a) {
  Plan& plan = planFor(a);
  const long base = static_cast<long>(symbolicFor(a, {}).lRow.size());
  const std::vector<char> all(plan.ordering.isolatedCount(), 1);
  return std::max(base, static_cast<long>(plan.variant(a, all).lRow.size()));
}

long factorNonzeros(const Triplets& a, std::span<const double> values) {
  return static_cast<long>(symbolicFor(a, values).lRow.size());
}

FactorInfo factorize(const Triplets& a, std::span<const double> values, const Factor& f,
                     std::span<int> perm, double pivotTolerance) {
  const Symbolic& s = symbolicFor(a, values);
  const int n = a.n;
  std::copy(s.perm.begin(), s.perm.end(), perm.begin());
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
