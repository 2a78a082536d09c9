#pragma once
// The plant of one lane as its runner sees it: the real plant (from makePlant()), plus what
// the runner offers no hook for. After the plant has answered, and before the runner's next
// solve, it paces the loop, passes the lane's gate and takes the solver's turn; the turn is
// given back by TurnstileObserver when the solve is over. The runner itself runs unpaced:
// pacing here happens without the turn, so one lane's sleep never delays the other's solve.
#include <atomic>
#include <chrono>
#include <memory>

#include "app/gui/solve_turnstile.hpp"
#include "core/experiment/run_observer.hpp"
#include "core/simulation/plant.hpp"

namespace wmr::gui {

class LanePlant final : public Plant {
 public:
  LanePlant(std::unique_ptr<Plant> inner, LaneGate& gate, int token, double speed);
  std::string name() const override { return inner_->name(); }
  Measurement reset(const Pose& start) override;
  Measurement step(const Control& u, double dt) override;
  void stop() noexcept override { inner_->stop(); }
  bool realTime() const override { return inner_->realTime(); }
  void setSpeed(double s) { speed_ = s; }

 private:
  void pace(double dt);
  void gateAndTurn();

  using Clock = std::chrono::steady_clock;
  std::unique_ptr<Plant> inner_;
  LaneGate& gate_;
  int token_;
  std::atomic<double> speed_;
  Clock::time_point origin_;
  double pacedTime_ = 0.0;  // simulated seconds, scaled by speed, since origin_
};

// Gives the turn back when a solve has ended, and when the run is over.
class TurnstileObserver final : public RunObserver {
 public:
  explicit TurnstileObserver(int token) : token_(token) {}
  void onStep(const StepRecord&) override { SolveTurnstile::global().leave(token_); }
  void onRunFinished(const RunOutcome&) override { SolveTurnstile::global().leave(token_); }

 private:
  int token_;
};

}  // namespace wmr::gui
