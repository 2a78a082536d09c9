#pragma once
// A primal-dual interior point method specialised to the stage-wise optimal control problem
// (6)-(7) of core/ocp (Rao, Wright & Rawlings 1998; Nocedal & Wright ch. 18-19): exact
// Hessian of the Lagrangian, the box (21) on u_k by a log-barrier with its multipliers
// condensed into the stage's R block, the terminal ingredient's equality rows by a terminal
// multiplier and its inequality rows by slacks and barrier, every Newton step one backward
// Riccati recursion (lq_solver.hpp), inertia by regularisation, a monotone barrier rule (or
// Mehrotra's predictor-corrector), fraction to the boundary, a filter (or l1 exact-penalty
// merit) line search and a restoration by roll-out. Qt-free and Ipopt-free; no allocation
// in solve().
#include <chrono>
#include <vector>

#include "core/ocp/ocp.hpp"
#include "core/riccati/dims.hpp"
#include "core/riccati/ipm_memory.hpp"
#include "core/riccati/ipm_pieces.hpp"
#include "core/riccati/line_search.hpp"
#include "core/riccati/lq_solver.hpp"
#include "core/riccati/ocp_functions.hpp"

namespace wmr::riccati {

enum class IpmStatus { Solved, SolvedAcceptable, IterationLimit, TimeLimit, Infeasible, NumericalError };

struct IpmResult {
  IpmStatus status = IpmStatus::NumericalError;
  int iterations = 0;
  const char* message = "";
  double primal = 0.0, dual = 0.0, compl_ = 0.0;  // the last iterate's residuals
  double mu = 0.0;
  int regularisations = 0;  // Newton steps that needed delta > 0
  int restorations = 0;     // roll-outs after a failed line search or a stalled violation
};

inline bool solved(IpmStatus s) { return s == IpmStatus::Solved || s == IpmStatus::SolvedAcceptable; }

RiccatiDims dimsOf(const Ocp& ocp);

class IpmSolver {
 public:
  // The rows are the ingredient's, or those of its regular pieces (RiccatiOptions::
  // regularPieces), which this solver owns and selects from each start's x_N.
  IpmSolver(const Ocp& ocp, const RiccatiOptions& options);
  IpmSolver(const IpmSolver&) = delete;
  IpmSolver& operator=(const IpmSolver&) = delete;

  const RiccatiDims& dims() const { return d_; }
  const RiccatiOptions& options() const { return o_; }
  // All but regularPieces, which stays as constructed.
  void setOptions(const RiccatiOptions& o);
  // x_0 and the reference at t + k dt (k = 0 .. N), heading unwrapped to the robot's.
  void setProblem(const State& x0, const std::vector<ReferenceSample>& refs);
  // The start going in (x[0] is overwritten by the measurement), the solution coming out.
  Iterate& iterate() { return it_; }
  const Iterate& iterate() const { return it_; }

  // Solves from iterate(); warm: trust its multipliers (those not positive are restarted)
  // and restart the barrier at the start's complementarity, or at muStart when given.
  IpmResult solve(bool warm,
                  std::chrono::steady_clock::time_point deadline =
                      std::chrono::steady_clock::time_point::max(),
                  double muStart = 0.0);

  // The real-time iteration (Diehl's RTI): one Newton step of the barrier problem with mu
  // fixed per sample, split so that the measurement waits for as little as possible.
  // prepare(): at iterate() as it stands (the shifted plan, whose x[0] predicts the state)
  // and the references of setReferences(): the derivatives, the Newton system, its
  // regularised factorisation and the backward sweep; false when no regularisation gives the
  // inertia of a minimum. feedback(x0): the measurement enters as dx_0 = x0 - x[0] (the
  // initial-value embedding): two forward sweeps and nu's solve, the multipliers' steps and
  // the step to the fraction to the boundary, without a line search. The plan it leaves is
  // one Newton step from the guess, not a converged one (docs/theory.md).
  void setReferences(const std::vector<ReferenceSample>& refs);
  bool prepare(double mu);
  IpmResult feedback(const State& x0);

  // The plan's cost (7) (+ the terminal cost) and its largest violation of the continuity
  // and terminal rows (bounds included), at iterate().
  double cost() const;
  double constraintViolation() const;

  // For tests: the Newton system at iterate() with barrier mu, factored with the smallest
  // regularisation that passes the inertia test, and its Riccati solution.
  bool newtonStep(double mu);
  const LqProblem& lq() const { return lq_; }
  const LqSolution& lqSolution() const { return sol_; }
  double lastDelta() const { return delta_; }
  double lastDeltaC() const { return deltaC_; }

 private:
  friend class PieceSearch;
  IpmSolver(const Ocp& ocp, const RiccatiOptions& options, std::shared_ptr<TerminalPieces> pieces);

  struct Residuals {
    double primal = 0.0, dual = 0.0, compl0 = 0.0, complMu = 0.0, l1 = 0.0;
    // Ipopt's scaling of the dual residual and the complementarity by the multipliers' mean
    // size (at least 1): where the rows are nearly dependent (at rest, the unicycle cannot
    // move sideways) the multipliers grow and the residual's rounding floor with them.
    double sd = 1.0, sc = 1.0;
  };
  void initialize(bool warm, double mu);
  // The iteration on the selected piece from it_: start() (initialize() and the barrier to
  // begin with), then per iteration the stopping tests (stops()), the barrier rule
  // (lowerBarrier()), the Newton step, the line search (lineSearch()) and the step taken,
  // with a restoration (restoreOnce()) where the search fails or the violation stalls.
  IpmResult iterate(bool warm, std::chrono::steady_clock::time_point deadline, double muStart);
  double start(bool warm, double muStart);
  // Whether the iteration ends at an iterate with residuals r: solved, acceptable for long
  // enough, the iteration limit or the deadline; its status and message into res.
  bool stops(const Residuals& r, int iter, std::chrono::steady_clock::time_point deadline,
             int& acceptableCount, IpmResult& res) const;
  // The monotone barrier rule: the barrier after mu at it_, r updated to it.
  double lowerBarrier(double mu, Residuals& r) const;
  // The line search along the Newton step in sol_, from the fraction to the boundary aP.
  MeritLineSearch::Step lineSearch(double mu, double l1, double aP);
  // Whether the Newton step is below the precision of the iterate.
  bool tinyStep() const;
  // restore(), at most maxRestorations times per solve, counted in res; a new filter and
  // stall count after it.
  bool restoreOnce(double mu, IpmResult& res);
  // Counts an iteration; whether the violation above infeasibleViolation has stalled.
  bool stalled(double primal);

  bool evaluate(const Iterate& it, bool second);  // derivatives at `it` into ev_ and term_
  Residuals residuals(const Iterate& it, double mu) const;
  // The Newton system at `it` with every complementarity target mu: matrices and
  // right-hand sides.
  void buildLq(const Iterate& it, double mu);
  // The right-hand sides that the targets enter (r_k, q_N), the matrices left as they are.
  void barrierRhs(const Iterate& it);
  // Mehrotra's predictor-corrector on the factorisation in hand: the affine step (targets
  // 0), the barrier from its complementarity (sigma = (mu_aff / mu)^3), and the corrected
  // step (targets mu - the affine step's products) into sol_ and the recovered steps.
  // Returns the barrier the step aims at.
  double predictorCorrector(const Iterate& it);
  double meanComplementarity(const Iterate& it) const;
  bool factorRegularised(double mu);
  void recoverSteps(const Iterate& it);
  // The barrier objective phi and the l1 violation theta at `it`; false if not finite.
  bool meritParts(const Iterate& it, double mu, double& phi, double& theta) const;
  // meritParts at the point evaluate() saw last, from its stage costs, increments and rows.
  bool meritPartsEvaluated(const Iterate& it, double mu, double& phi, double& theta) const;
  template <class StageAt, class TerminalAt>
  bool merit(const Iterate& it, double mu, StageAt stageAt, TerminalAt terminalAt, double& phi,
             double& theta) const;
  double barrierSlopeAndGradient(const Iterate& it, double mu) const;
  // The fraction-to-the-boundary step lengths (tau) of the Newton step in sol_ (primal, dual).
  void stepLengths(double tau, double& aP, double& aD) const;
  // it_ moved to trial_ (primal) and its multipliers along the step.
  void takeStep(double alpha, double aD, double mu);
  bool restore(double mu);

  Ocp ocp_;  // on the pieces' rows when there are pieces
  RiccatiDims d_;
  RiccatiOptions o_;
  OcpFunctions fn_;
  Vec2 lo_, hi_;  // (21)
  // The terminal rows: which are equalities, which sides are inequalities d = sign (h - b) >= 0.
  int eqRow_[kMaxTerminalRows] = {}, inRow_[kMaxTerminalRows] = {};
  double inSign_[kMaxTerminalRows] = {}, inBound_[kMaxTerminalRows] = {};
  double rowLo_[kMaxTerminalRows] = {}, rowHi_[kMaxTerminalRows] = {};

  std::vector<ReferenceSample> refs_;
  Iterate it_, trial_;
  // Workspace: derivatives, the Newton system, its solution and the steps of the rest.
  std::vector<StageEval> ev_;
  struct Terminal {
    double cost = 0.0;
    Vec3 grad = Vec3::Zero();
    TermVec h;
    TermJac J;
    Mat3 W = Mat3::Zero();
  } term_;
  LqProblem lq_;
  LqSolver solver_;
  LqSolution sol_;
  std::vector<Vec2> dzl_, dzu_;
  TermVec ds_, dy_, dd_;
  // The complementarity each slack-multiplier pair aims at in the Newton step: mu for the
  // barrier's step, mu minus the affine step's product for Mehrotra's corrector.
  std::vector<Vec2> tl_, tu_;
  TermVec ty_;
  PieceSearch pieces_;
  MeritLineSearch search_;
  // The violation stallIterations ago (-1: none yet) and the iterations since.
  struct Stall {
    double ref = -1.0;
    int count = 0;
  } stall_;
  double delta_ = 0.0, deltaC_ = 0.0, lastGoodDelta_ = 0.0;
  double rtiMu_ = 0.0;  // the barrier of the prepared step; 0: none prepared
};

}  // namespace wmr::riccati
