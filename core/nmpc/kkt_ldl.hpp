#pragma once
// A sparse LDL^T factorisation without pivoting, ordered for the KKT matrices that Ipopt
// builds from the optimal control problem:
//
//     [ W + Sigma + delta_w I    J^T       ]
//     [ J                       -delta_c I ]
//
// Primal unknowns are ordered by approximate minimum degree; each multiplier comes right
// after the last primal unknown it couples to. Every leading block of the ordered matrix is
// then [W_PP, J_DP^T; J_DP, 0] with all nonzero columns of J_DP inside P, which is
// nonsingular when W + delta_w I is positive definite and J has full row rank. So no pivot
// is zero where Ipopt expects a regular matrix, and the signs of D are the inertia
// (Sylvester's law) that Ipopt's regularisation needs. Where J loses rank (for example at
// the vertex of region (18)) a pivot vanishes; the factorisation reports it and Ipopt
// raises delta_c, as it would with any solver.
//
// The functions work on caller-owned arrays so that the MA27 adapter can keep the whole
// factor in Ipopt's own work arrays (core/nmpc/ma27_adapter.cpp).
#include <span>

namespace wmr::nmpc::ldl {

// A symmetric matrix as Ipopt hands it over: 1-based triplets from either triangle;
// duplicates are summed and out-of-range entries ignored, as MA27 does.
struct Triplets {
  int n = 0;
  std::span<const int> row, col;
};

// The result of the analysis: spans of n entries each.
struct Analysis {
  std::span<int> perm;    // perm[new] = old
  std::span<int> parent;  // elimination tree of the ordered matrix, -1 at a root
  std::span<int> count;   // nonzeros below the diagonal in each column of L
};

// Orders the matrix and computes its elimination tree; returns nnz(L).
long analyse(const Triplets& a, const Analysis& out);

// Where the factor lives.
struct Factor {
  std::span<int> colStart;  // n + 1
  std::span<int> rowIndex;  // nnz(L)
  std::span<double> L;      // nnz(L), unit lower triangle by columns
  std::span<double> D;      // n
};

struct FactorInfo {
  int negativePivots = 0;
  int zeroPivots = 0;
};

// Numerical factorisation P A P' = L D L' with the analysis' P. A pivot counts as zero when
// rounding could have made it: when it is below pivotTolerance times the sum of the
// magnitudes of the terms it was computed from. A regularised pivot (-delta_c, at least
// 1e-8 mu^0.25 in Ipopt) is far above that and counts as regular, as it should.
FactorInfo factorize(const Triplets& a, std::span<const double> values, const Analysis& an,
                     const Factor& f, double pivotTolerance = 1e-13);

// Solves A x = b in place; work holds n doubles. perm is the analysis' ordering.
void solve(const Factor& f, std::span<const int> perm, std::span<double> b,
           std::span<double> work);

}  // namespace wmr::nmpc::ldl
