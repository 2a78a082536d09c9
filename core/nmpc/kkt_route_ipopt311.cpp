#include "core/nmpc/kkt_route.hpp"

#include <HSLLoader.h>

#include <algorithm>
#include <mutex>
#include <span>

#include "core/nmpc/kkt_ldl.hpp"

// Ipopt 3.11's route (kkt_route.hpp). Debian 12 installs none of the headers of Ipopt's
// algorithm objects, so no AlgorithmBuilder can be written against it; what it does offer is
// the HSL loader's LSL_setMA27, which hands Ipopt the four MA27 routines. Ipopt's MA27
// interface then drives kkt_ldl as it would drive MA27.
//
// Ipopt's MA27 interface owns every array and passes them between the three calls in the
// order MA27 documents: IKEEP from the analysis to the factorisation, A and IW from the
// factorisation to the solves, and it sizes A and IW from what the analysis asks for
// (INFO(5), INFO(6)). So the factor lives in Ipopt's arrays, and what the routines keep
// besides is a per-thread cache of analyses that any call can rebuild from the pattern:
//   IKEEP: perm | elimination tree | column counts of the analysis' order   (3 n; MA27's
//          contract: the factorisation takes its order from the cache, as it may differ)
//   IW:    n, nnz(L), nz | column starts | row indices | the factor's perm  (3 + n + 1 + nnz(L) + n)
//   A:     the matrix as Ipopt stored it | D | L                             (nz + n + nnz(L))

namespace wmr::nmpc {

namespace {

constexpr int kHeader = 3;

long intWords(int n, long nnzL) { return kHeader + n + 1 + nnzL + n; }
long realWords(int n, int nz, long nnzL) { return nz + n + nnzL; }

ldl::Analysis analysisIn(int* ikeep, int n) {
  return {{ikeep, static_cast<size_t>(n)},
          {ikeep + n, static_cast<size_t>(n)},
          {ikeep + 2 * n, static_cast<size_t>(n)}};
}

ldl::Factor factorIn(int* iw, double* a) {
  const int n = iw[0], nz = iw[2];
  const long nnzL = iw[1];
  int* p = iw + kHeader;
  double* r = a + nz;
  return {{p, static_cast<size_t>(n + 1)},
          {p + n + 1, static_cast<size_t>(nnzL)},
          {r + n, static_cast<size_t>(nnzL)},
          {r, static_cast<size_t>(n)}};
}

std::span<int> permIn(int* iw) { return {iw + kHeader + iw[0] + 1 + iw[1], size_t(iw[0])}; }

void ma27id(ipfint* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
  cntl[0] = 0.1;  // MA27's default pivot threshold; no pivoting here, so never read
}

// MA27AD: ordering and symbolic factorisation.
void ma27ad(ipfint* N, ipfint* NZ, const ipfint* irn, const ipfint* icn, ipfint*, ipfint*,
            ipfint* ikeep, ipfint*, ipfint* nsteps, ipfint*, ipfint*, double*, ipfint* info,
            double* ops) {
  std::fill(info, info + 20, 0);
  const int n = *N, nz = *NZ;
  if (n < 1 || nz < 0) {
    info[0] = n < 1 ? -1 : -2;  // MA27's codes for N and NZ out of range
    return;
  }
  try {
    const ldl::Triplets t{n, {irn, size_t(nz)}, {icn, size_t(nz)}};
    ldl::analyse(t, analysisIn(ikeep, n));
    const long nnzL = ldl::factorNonzerosBound(t);
    *nsteps = 1;
    info[4] = static_cast<ipfint>(realWords(n, nz, nnzL));
    info[5] = static_cast<ipfint>(intWords(n, nnzL));
    *ops = 0.0;
    const auto count = analysisIn(ikeep, n).count;
    for (int c : count) *ops += double(c) * double(c);
  } catch (...) {  // out of memory: MA27AD's failure; Ipopt reports a fatal solver error
    info[0] = -1;
  }
}

// MA27BD: numerical factorisation; INFO(15) is the number of negative eigenvalues. The
// order may differ from the analysis' (x_N without curvature goes after its continuity row
// while delta_w = 0): the factor written to IW carries its own order, and when it does not
// fit, MA27's codes ask Ipopt for bigger arrays.
void ma27bd(ipfint* N, ipfint* NZ, const ipfint* irn, const ipfint* icn, double* a, ipfint* LA,
            ipfint* iw, ipfint* LIW, ipfint*, ipfint*, ipfint* maxfrt, ipfint*, ipfint*,
            double*, ipfint* info) {
  std::fill(info, info + 20, 0);
  const int n = *N, nz = *NZ;
  try {
    const ldl::Triplets t{n, {irn, size_t(nz)}, {icn, size_t(nz)}};
    const std::span<const double> values{a, size_t(nz)};
    const long nnzL = ldl::factorNonzeros(t, values);
    if (*LIW < intWords(n, nnzL)) {
      info[0] = -3, info[1] = static_cast<ipfint>(intWords(n, nnzL));
      return;
    }
    if (*LA < realWords(n, nz, nnzL)) {
      info[0] = -4, info[1] = static_cast<ipfint>(realWords(n, nz, nnzL));
      return;
    }
    iw[0] = n, iw[1] = static_cast<int>(nnzL), iw[2] = nz;
    const ldl::FactorInfo fi = ldl::factorize(t, values, factorIn(iw, a), permIn(iw));
    info[0] = fi.zeroPivots > 0 ? 3 : 0;  // 3: MA27's "matrix is rank deficient"
    info[14] = fi.negativePivots;
    *maxfrt = n;  // the length of W that MA27CD gets, used there as the work vector
  } catch (...) {
    info[0] = -1;  // out of memory: a fatal error for Ipopt, not a retry
  }
}

// MA27CD: one solve with the factor in A and IW.
void ma27cd(ipfint*, double* a, ipfint*, ipfint* iw, ipfint*, double* w, ipfint*, double* rhs,
            ipfint*, ipfint*, ipfint*, double*) {
  const int n = iw[0];
  ldl::solve(factorIn(iw, a), permIn(iw), {rhs, size_t(n)}, {w, size_t(n)});
}

void registerAsMa27() {
  static std::once_flag once;
  std::call_once(once, [] { LSL_setMA27(&ma27ad, &ma27bd, &ma27cd, &ma27id); });
}

}  // namespace

struct KktRoute::State {};

KktRoute::KktRoute(bool ldl) : ldl_(ldl) {
  if (ldl_) registerAsMa27();
}

KktRoute::~KktRoute() = default;

IpoptOptions KktRoute::options() const {
  if (!ldl_) return {};
  return {
      {"linear_solver", std::string("ma27")},
      // The factorisation does not pivot, so a higher pivot tolerance cannot buy accuracy:
      // with pivtolmax = pivtol Ipopt goes straight to regularisation instead of asking for
      // the same factor again.
      {"ma27_pivtol", 1e-8},
      {"ma27_pivtolmax", 1e-8},
      {"ma27_la_init_factor", 1.0},  // the analysis asks for the exact size
      {"ma27_liw_init_factor", 1.0},
      {"linear_system_scaling", std::string("none")},  // MC19 would need HSL
  };
}

IpoptOptions KktRoute::timeLimit(double) const { return {}; }  // 3.11 has max_cpu_time only

Ipopt::ApplicationReturnStatus KktRoute::optimize(Ipopt::IpoptApplication& app,
                                                  const Ipopt::SmartPtr<Ipopt::TNLP>& nlp,
                                                  bool rebuild) {
  return rebuild ? app.OptimizeTNLP(nlp) : app.ReOptimizeTNLP(nlp);
}

bool KktRoute::ipoptSerializesMumps() { return false; }
bool KktRoute::isTimeLimit(Ipopt::ApplicationReturnStatus s) { return s == Ipopt::Maximum_CpuTime_Exceeded; }
const char* KktRoute::ldlSolverName() { return "ma27"; }
const char* KktRoute::ipoptVersion() { return "3.11"; }

}  // namespace wmr::nmpc
