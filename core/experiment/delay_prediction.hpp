#pragma once
// Prediction through the delay of a real link (docs/theory.md, "Prediction through the
// delay"). A pose measured at plant time t_m = t - a (a: its age) is carried by the exact
// unicycle (1) to t + D, the instant at which the command about to be sent takes effect,
// over the commands already sent and not yet applied: a command sent at t_j acts on
// [t_j + D, t_{j+1} + D), none before the first (the robot stood still at reset()). The
// NMPC then plans from that state, on the reference from t + D.
#include <cstddef>
#include <deque>
#include <utility>

#include "core/model/types.hpp"
#include "core/problem/input_bounds.hpp"

namespace wmr {

class CommandBuffer {
 public:
  // `delay` D >= 0, s.
  explicit CommandBuffer(double delay = 0.0) : delay_(delay) {}
  double delay() const { return delay_; }
  void clear() { sent_.clear(); }
  // u was sent at plant time t (the times increase).
  void sent(double t, const Control& u);
  // The pose measured at `from` carried to `to` (from <= to) by the commands in effect.
  State predict(const State& measured, double from, double to) const;
  // The command acting at plant time `at`.
  Control inEffect(double at) const;

 private:
  double delay_;
  std::deque<std::pair<double, Control>> sent_;  // (sent at, command), the oldest first
  static constexpr std::size_t kKept = 256;       // far more than a delay of a few steps needs
};

// A control as a Pioneer executes it (4): whole mm/s and whole deg/s, the nearest such
// values inside (21), which contain zero (the robot rounds the same way; commands.cpp).
Control roundedAsRobot(const Control& u, const InputBounds& bounds);

}  // namespace wmr
