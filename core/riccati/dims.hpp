#pragma once
// The sizes and the knobs of the structured interior point solver, apart from its memory
// (ipm_memory.hpp) and its workspace (lq_solver.hpp): acados' split of dims, options, memory
// and workspace. Everything a solve touches is sized from RiccatiDims once, at construction,
// so that no solve after the first allocates.
#include <algorithm>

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
  // Ipopt's acceptable level: max(acceptableFactor tolerance, acceptableFloor), and the same
  // of feasTolerance for the rows, held this many iterations in a row (acceptable_iter).
  int acceptableIterations = 10;
  double acceptableFactor = 100.0;
  double acceptableFloor = 1e-6;
  double acceptableTolerance() const {
    return tolerance * acceptableFactor > acceptableFloor ? tolerance * acceptableFactor
                                                          : acceptableFloor;
  }
  double acceptableFeasTolerance() const {
    return std::max(acceptableFloor, acceptableFactor * feasTolerance);
  }
  double sMax = 100.0;  // s_max: the multipliers' mean size above which residuals are scaled
  HessianKind hessian = HessianKind::Exact;
  double muInitCold = 0.1;   // barrier parameter of a cold start
  double muInitWarm = 1e-4;  // ... of a warm start at most (the shifted plan is nearly optimal)
  double muInitSeeded = 1e-4;  // ... of a cold start from the plan without terminal rows
  double muRti = 1e-4;       // ... of the real-time iteration's one step per sample
  double muMin = 1e-11;      // below tolerance: the final iterates are centred tightly
  // The monotone barrier rule: mu falls to max(muMin, min(muLinearDecrease mu,
  // mu^muSuperlinearPower)) once the barrier problem's error is below barrierTolFactor mu.
  double barrierTolFactor = 10.0;   // barrier_tol_factor (kappa_epsilon)
  double muLinearDecrease = 0.2;    // mu_linear_decrease_factor (kappa_mu)
  double muSuperlinearPower = 1.5;  // mu_superlinear_decrease_power (theta_mu)
  double tauMin = 0.99;      // fraction to the boundary, tau = max(tauMin, 1 - mu)
  // Bound multipliers kept within this factor of mu / slack (kappa_sigma).
  double kappaSigma = 1e10;
  // How far a start pushes u_k into (21): bound_push and bound_frac (over half the range),
  // warm_start_bound_push and warm_start_bound_frac.
  double boundPush = 1e-2;
  double warmStartBoundPush = 1e-9;
  LineSearch lineSearch = LineSearch::Filter;
  // The filter line search (Waechter & Biegler; Ipopt's names). A new barrier problem bounds
  // the violation by thetaMaxFactor max(1, theta_0); an f-type step needs theta_0 below
  // thetaMinFactor max(1, theta_0) and the switching condition
  // alpha (-slope)^sPhi > switchingDelta theta_0^sTheta; any other accepted step decreases
  // theta to (1 - gammaTheta) theta_0 or phi to phi_0 - gammaPhi theta_0.
  double thetaMaxFactor = 1e4;  // theta_max_fact
  double thetaMinFactor = 1e-4;  // theta_min_fact
  double gammaTheta = 1e-5;      // gamma_theta
  double gammaPhi = 1e-8;        // gamma_phi
  double sPhi = 2.3;             // s_phi
  double sTheta = 1.1;           // s_theta
  double switchingDelta = 1.0;   // delta
  double alphaReduction = 0.5;   // alpha_red_factor: the backtracking step
  // A trial's phi lowered by this times max(1, |phi_0|) before it is compared: near a
  // solution phi changes below its own precision (as Ipopt's Compare_le).
  double phiRounding = 1e-14;
  // A step at most this times the iterate's size (infinity norms) is taken whole (tiny_step_tol).
  double tinyStep = 1e-13;
  // The l1 merit's penalty rho at least (slope + curvature / 2) / ((1 - penaltyDecrease)
  // |c|_1) (rho of Nocedal & Wright (18.36)), raised by penaltyIncrement past it.
  double penaltyDecrease = 0.1;
  double penaltyIncrement = 1e-6;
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
  // definite (checked by LLT), first deltaFirst, at most deltaMax (first_, min_ and
  // max_hessian_perturbation), grown by perturbIncFact (perturbIncFactFirst without an
  // earlier success); the first trial after a success starts from its delta / perturbDecrease,
  // at least deltaMin (perturb_dec_fact = 1 / perturbDecrease).
  double deltaFirst = 1e-4, deltaMin = 1e-20, deltaMax = 1e20;
  double perturbIncFact = 8.0;         // perturb_inc_fact
  double perturbIncFactFirst = 100.0;  // perturb_inc_fact_first
  double perturbDecrease = 3.0;
  // Dual regularisation of a rank-deficient terminal Schur block, deltaC mu^exponent
  // (jacobian_regularization_value and _exponent).
  double deltaC = 1e-9;
  double deltaCExponent = 0.25;
  // A step is declared infeasible when the primal infeasibility above infeasibleViolation
  // has not fallen below stallRatio of itself (by 1 %) over stallIterations iterations; a
  // failed line search above it is infeasible too, below it a numerical error.
  int stallIterations = 20;
  double stallRatio = 0.99;
  double infeasibleViolation = 1e-4;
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
  // the cost falls across, is solved again on the neighbour (PieceSearch::moveAcross). Its rows'
  // multipliers start here: the multipliers of the region's rows near the vertex measured
  // 3e-4 to 2e-2; from the barrier (y = mu / s) the move took twice the iterations.
  double pieceMoveMultiplier = 1e-3;
};

}  // namespace wmr::riccati
