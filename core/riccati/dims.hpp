#pragma once
// The sizes and the knobs of the structured interior point solver, apart from its memory
// (ipm_memory.hpp) and its workspace (lq_solver.hpp): acados' split of dims, options, memory
// and workspace. Everything a solve touches is sized from RiccatiDims once, at construction,
// so that no solve after the first allocates.
#include <Eigen/Core>

#include "core/ocp/layout.hpp"

namespace wmr::riccati {

// The terminal ingredient may have at most this many rows (equality (8)-(9): 3, region
// (18): 2 smooth rows, or 3 on one of its four cones): the terminal blocks are
// fixed-capacity Eigen matrices, never on the heap.
inline constexpr int kMaxTerminalRows = 6;

using TermVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxTerminalRows, 1>;
using TermMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTerminalRows,
                              kMaxTerminalRows>;
using TermJac = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxTerminalRows, 3>;
using TermPi = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxTerminalRows>;

struct RiccatiDims {
  int N = 30;                           // shooting intervals
  static constexpr int nx = OcpDims::nx;  // 3
  static constexpr int nu = OcpDims::nu;  // 2
  int ne = 0;  // terminal rows with lo = hi: a terminal multiplier in the last stage
  int ni = 0;  // finite sides of the other terminal rows: one slack and barrier each
};

enum class HessianKind {
  Exact,        // the Hessian of the Lagrangian, curvature of the dynamics and rows included
  // The stage and terminal costs' exact Hessians without the constraints' curvature (the
  // multiplier terms of the dynamics and the terminal rows): a Gauss-Newton-like variant,
  // cheaper and more often correct in inertia, linearly convergent where the rows curve.
  GaussNewton,
};

enum class LineSearch {
  Filter,   // Waechter & Biegler's filter on (violation, barrier objective), as Ipopt
  L1Merit,  // Armijo on the l1 exact penalty function (Nocedal & Wright (19.26))
};

struct RiccatiOptions {
  double tolerance = 1e-6;  // on the dual residual and the complementarity (unscaled)
  double feasTolerance = 1e-8;  // on the continuity and terminal rows
  int maxIterations = 100;
  // Ipopt's acceptable level: max(100 tolerance, 1e-6), held this many iterations in a row.
  int acceptableIterations = 10;
  double acceptableTolerance() const { return tolerance * 100.0 > 1e-6 ? tolerance * 100.0 : 1e-6; }
  HessianKind hessian = HessianKind::Exact;
  double muInitCold = 0.1;   // barrier parameter of a cold start
  double muInitWarm = 1e-4;  // ... of a warm start at most (the shifted plan is nearly optimal)
  double muInitSeeded = 1e-4;  // ... of a cold start from the plan without terminal rows
  double muRti = 1e-4;       // ... of the real-time iteration's one step per sample
  double muMin = 1e-11;      // below tolerance: the final iterates are centred tightly
  double tauMin = 0.99;      // fraction to the boundary, tau = max(tauMin, 1 - mu)
  LineSearch lineSearch = LineSearch::Filter;
  // Mehrotra's predictor-corrector (ipm_solver.hpp) instead of the monotone barrier rule:
  // in warm solves, and in cold ones too when predictorCorrectorCold. A corrected step that
  // the line search rejects switches the solve to the monotone rule.
  bool predictorCorrector = false;
  bool predictorCorrectorCold = false;
  // The bounds (21) and the terminal inequality sides relaxed by this factor times
  // max(1, |bound|), as Ipopt's bound_relax_factor: the iterates stay strictly inside a box
  // that a solution may touch, and both solvers solve the same relaxed problem (near the
  // vertex of (18) the multipliers are large and 1e-8 of slack moves the plan by 1e-5).
  double boundRelaxFactor = 1e-8;
  double armijo = 1e-4;
  double alphaMin = 1e-10;   // line search failure below
  // Inertia control: delta I added to every stage Hessian until every R + B'PB is positive
  // definite (checked by LLT); the first trial after a success starts from delta / 3.
  double deltaFirst = 1e-4, deltaMin = 1e-20, deltaMax = 1e20;
  double deltaC = 1e-9;  // dual regularisation of a rank-deficient terminal Schur block
  // A step is declared infeasible when the primal infeasibility above feasTolerance has not
  // fallen by 1 % over this many iterations while the step lengths collapse.
  int stallIterations = 20;
  // Roll-outs of the plan's controls (IpmSolver::restore) allowed per solve before a failed
  // line search or a stalled violation ends it.
  int maxRestorations = 2;
  // The terminal rows of an ingredient that offers regular pieces (the region (18) as four
  // polyhedral cones, core/ocp/terminal_region_pieces.hpp) are those of the piece that holds
  // the start's x_N, not the smooth rows that Ipopt solves: near the cone's vertex the
  // multipliers of the smooth rows grow without bound and a step took 15-40 iterations.
  // Read at construction (the number of rows depends on it).
  bool regularPieces = true;
  // A solution on a face its piece shares with a neighbour, where the rows' multipliers say
  // the cost falls across, is solved again on the neighbour (IpmSolver::solve). Its rows'
  // multipliers start here: the multipliers of the region's rows near the vertex measured
  // 3e-4 to 2e-2; from the barrier (y = mu / s) the move took twice the iterations.
  double pieceMoveMultiplier = 1e-3;
};

}  // namespace wmr::riccati
