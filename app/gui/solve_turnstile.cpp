#include "app/gui/solve_turnstile.hpp"

namespace wmr::gui {

SolveTurnstile& SolveTurnstile::global() {
  static SolveTurnstile t;
  return t;
}

void SolveTurnstile::enter(int lane) {
  if (lane == kFree) return;
  std::unique_lock lock(m_);
  cv_.wait(lock, [&] { return holder_ == -1 || holder_ == lane; });
  holder_ = lane;
}

void SolveTurnstile::leave(int lane) {
  if (lane == kFree) return;
  {
    std::lock_guard lock(m_);
    if (holder_ != lane) return;
    holder_ = -1;
  }
  cv_.notify_all();
}

void LaneGate::pause() {
  std::lock_guard lock(m_);
  paused_ = true;
  grants_ = 0;
}

void LaneGate::resume() {
  {
    std::lock_guard lock(m_);
    paused_ = false;
  }
  cv_.notify_all();
}

void LaneGate::grantStep() {
  {
    std::lock_guard lock(m_);
    paused_ = true;
    ++grants_;
  }
  cv_.notify_all();
}

void LaneGate::stop() {
  {
    std::lock_guard lock(m_);
    stopped_ = true;
  }
  cv_.notify_all();
}

bool LaneGate::pass() {
  std::unique_lock lock(m_);
  const bool wait = paused_ && grants_ == 0 && !stopped_;
  cv_.wait(lock, [&] { return stopped_ || !paused_ || grants_ > 0; });
  if (!stopped_ && paused_ && grants_ > 0) --grants_;
  return wait;
}

void LaneGate::waitOpen() {
  std::unique_lock lock(m_);
  cv_.wait(lock, [&] { return stopped_ || !paused_ || grants_ > 0; });
}

}  // namespace wmr::gui
