#pragma once
// The line search of IpmSolver on the barrier problem: Waechter & Biegler's filter on
// (violation theta, barrier objective phi), as Ipopt's, or Armijo on the l1 exact penalty
// function phi + rho theta (Nocedal & Wright (19.26)); when the filter rejects every step
// length, the l1 merit function once more. It keeps what lives from one iteration to the next
// (the filter, the barrier it belongs to, theta_max and the penalty rho); the trial points
// and their merit are the solver's.
#include <algorithm>
#include <cmath>

#include "core/riccati/dims.hpp"
#include "core/riccati/filter.hpp"

namespace wmr::riccati {

class MeritLineSearch {
 public:
  // The current iterate's barrier objective, l1 violation and the barrier objective's slope
  // along the step.
  struct Start {
    double phi = 0.0, theta = 0.0, slope = 0.0;
  };
  struct Step {
    bool accepted = false;
    double alpha = 0.0;
  };

  // The options are read at every search (IpmSolver::setOptions may change them).
  explicit MeritLineSearch(const RiccatiOptions& options) : o_(options) {}

  // A new solve: no filter and no penalty yet.
  void restart() {
    rho_ = 0.0;
    filterMu_ = -1.0;
  }
  // After a restoration the iteration goes on with a new filter; the penalty stays.
  void forgetFilter() { filterMu_ = -1.0; }

  // One iteration's search from `start` with barrier mu: backtracking from alphaMax, taken
  // whole when the step is tiny. trial(alpha, phi, theta) gives the merit's parts at alpha
  // along the step (false: not finite); curvature() the step's curvature for the penalty
  // (asked only by the l1 merit); l1, the violation that the penalty must outweigh.
  template <class Trial, class Curvature>
  Step search(double mu, const Start& start, double alphaMax, double l1, bool tiny, Trial&& trial,
              Curvature&& curvature);

 private:
  // A new barrier problem, a new filter (Ipopt resets it too); thetaMin for this iteration.
  void begin(double mu);
  // The penalty large enough for a descent direction of the l1 merit.
  void raisePenalty(double curvature, double l1);
  // Whether the trial (alpha, phi, theta) is accepted in `mode`; fType: by the Armijo rule
  // on phi alone (an f-type step, which adds nothing to the filter).
  bool accepts(LineSearch mode, double alpha, double phi, double theta, bool& fType) const;

  const RiccatiOptions& o_;
  Filter filter_;
  Start start_;
  double filterMu_ = -1.0;  // the barrier the filter belongs to; -1: none
  double thetaMax_ = 0.0, thetaMin_ = 0.0;
  double rho_ = 0.0;  // the l1 merit's penalty
};

template <class Trial, class Curvature>
MeritLineSearch::Step MeritLineSearch::search(double mu, const Start& start, double alphaMax,
                                              double l1, bool tiny, Trial&& trial,
                                              Curvature&& curvature) {
  start_ = start;
  begin(mu);
  LineSearch mode = o_.lineSearch;
  Step step{false, alphaMax};
  bool fType = false;
  for (int attempt = 0; attempt < 2 && !step.accepted; ++attempt) {
    if (attempt == 1) {
      if (mode == LineSearch::L1Merit) break;
      mode = LineSearch::L1Merit;
      step.alpha = alphaMax;
    }
    if (mode == LineSearch::L1Merit && l1 > 0.0) raisePenalty(curvature(), l1);
    while (step.alpha >= o_.alphaMin) {
      double phi = 0.0, theta = 0.0;
      if (!trial(step.alpha, phi, theta)) {
        step.alpha *= o_.alphaReduction;
        continue;
      }
      phi -= o_.phiRounding * std::max(1.0, std::abs(start_.phi));
      if (accepts(mode, step.alpha, phi, theta, fType) || tiny) {
        step.accepted = true;
        break;
      }
      step.alpha *= o_.alphaReduction;
    }
  }
  if (step.accepted && !fType && mode == LineSearch::Filter)
    filter_.add((1.0 - o_.gammaTheta) * start_.theta, start_.phi - o_.gammaPhi * start_.theta);
  return step;
}

}  // namespace wmr::riccati
