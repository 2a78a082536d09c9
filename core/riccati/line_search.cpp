#include "core/riccati/line_search.hpp"

namespace wmr::riccati {

void MeritLineSearch::begin(double mu) {
  if (mu != filterMu_) {
    filter_.clear();
    filterMu_ = mu;
    thetaMax_ = o_.thetaMaxFactor * std::max(1.0, start_.theta);
  }
  thetaMin_ = o_.thetaMinFactor * std::max(1.0, start_.theta);
}

// Nocedal & Wright (18.36): rho >= (slope + sigma / 2 curvature) / ((1 - rho') |c|_1), with
// sigma = 1 (the curvature is floored at 0).
void MeritLineSearch::raisePenalty(double curvature, double l1) {
  const double curv = std::max(0.0, curvature);
  const double need = (start_.slope + 0.5 * curv) / ((1.0 - o_.penaltyDecrease) * l1);
  if (rho_ < need) rho_ = need + o_.penaltyIncrement;
}

bool MeritLineSearch::accepts(LineSearch mode, double alpha, double phi, double theta,
                              bool& fType) const {
  const Start& s = start_;
  if (mode == LineSearch::L1Merit)
    return phi + rho_ * theta <=
           s.phi + rho_ * s.theta + o_.armijo * alpha * std::min(s.slope - rho_ * s.theta, 0.0);
  if (!(theta <= thetaMax_) || filter_.rejects(theta, phi)) return false;
  // Waechter & Biegler: an objective (f-type) step when the violation is small and the
  // predicted decrease dominates it, Armijo on phi then; otherwise enough decrease in theta
  // or phi against the current point.
  const bool switching = s.slope < 0.0 && alpha * std::pow(-s.slope, o_.sPhi) >
                                              o_.switchingDelta * std::pow(s.theta, o_.sTheta);
  if (s.theta <= thetaMin_ && switching) return fType = phi <= s.phi + o_.armijo * alpha * s.slope;
  return theta <= (1.0 - o_.gammaTheta) * s.theta || phi <= s.phi - o_.gammaPhi * s.theta;
}

}  // namespace wmr::riccati
