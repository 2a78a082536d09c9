#include "app/gui/lane_plant.hpp"

#include <cmath>
#include <thread>

namespace wmr::gui {

LanePlant::LanePlant(std::unique_ptr<Plant> inner, LaneGate& gate, int token, double speed)
    : inner_(std::move(inner)), gate_(gate), token_(token), speed_(speed) {}

Measurement LanePlant::reset(const Pose& start) {
  Measurement m = inner_->reset(start);
  origin_ = Clock::now();
  pacedTime_ = 0.0;
  gateAndTurn();
  return m;
}

Measurement LanePlant::step(const Control& u, double dt) {
  Measurement m = inner_->step(u, dt);
  if (!inner_->realTime()) pace(dt);
  gateAndTurn();
  return m;
}

// As the runner paces (runner.cpp): against a moving origin, so that a change of speed or a
// late step does not make the loop sprint to catch up.
void LanePlant::pace(double dt) {
  const double speed = speed_.load();
  pacedTime_ += dt / (std::isfinite(speed) && speed > 0.0 ? speed : 1.0);
  const auto due = origin_ + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(pacedTime_));
  const auto now = Clock::now();
  if (due > now) {
    std::this_thread::sleep_until(due);
  } else if (now - due > std::chrono::milliseconds(200)) {
    origin_ = now;
    pacedTime_ = 0.0;
  }
}

void LanePlant::gateAndTurn() {
  if (gate_.pass()) {  // a pause is not lateness
    origin_ = Clock::now();
    pacedTime_ = 0.0;
  }
  SolveTurnstile::global().enter(token_);
}

}  // namespace wmr::gui
