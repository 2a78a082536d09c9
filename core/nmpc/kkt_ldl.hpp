#pragma once
// A sparse LDL^T factorisation without pivoting, ordered for the KKT matrices that Ipopt
// builds from the optimal control problem:
//
//     [ W + Sigma + delta_w I    J^T       ]
//     [ J                       -delta_c I ]
//
// in an order (kkt_ordering.hpp) where every leading block is nonsingular when W + delta_w I
// is positive definite on the unknowns that have curvature and J has full row rank: the
// primal unknowns by approximate minimum degree, each multiplier after the last primal
// unknown its row couples to, and an unknown without curvature (x_N where no cost touches
// it) after the multiplier of its continuity row. So no pivot is zero where Ipopt expects a
// regular matrix, and the signs of D are the inertia (Sylvester's law) that Ipopt's
// regularisation needs. Where J loses rank (for example at the vertex of region (18)) a
// pivot vanishes; the factorisation reports it and Ipopt raises delta_c, as it would with
// any solver.
//
// The functions work on caller-owned arrays so that the Ipopt 3.11 route can keep the whole
// factor in Ipopt's own work arrays (core/nmpc/kkt_route_ipopt311.cpp). The orders and their
// symbolic factorisations are kept per pattern and thread.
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

// The base order (the one for a diagonal on every unknown) and its elimination tree, from
// the pattern alone, as MA27's analysis phase must; returns nnz(L).
long analyse(const Triplets& a, const Analysis& out);

// At least nnz(L) of the factorisations of the usual values: the base order and the one
// with every unknown without curvature after its multiplier.
long factorNonzerosBound(const Triplets& a);

// nnz(L) of the factorisation of these values: the order may differ from the analysis'
// where an unknown without curvature has a zero diagonal.
long factorNonzeros(const Triplets& a, std::span<const double> values);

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

// Numerical factorisation P A P' = L D L' in the order for these values, written to perm
// (n entries, perm[new] = old). A pivot counts as zero when rounding could have made it:
// when it is below pivotTolerance times the sum of the magnitudes of the terms it was
// computed from. A regularised pivot (-delta_c, at least 1e-8 mu^0.25 in Ipopt) is far above
// that and counts as regular, as it should.
FactorInfo factorize(const Triplets& a, std::span<const double> values, const Factor& f,
                     std::span<int> perm, double pivotTolerance = 1e-13);

// Solves A x = b in place; work holds n doubles. perm is factorize()'s.
void solve(const Factor& f, std::span<const int> perm, std::span<double> b,
           std::span<double> work);

}  // namespace wmr::nmpc::ldl
