#include "core/experiment/delay_prediction.hpp"

#include <algorithm>
#include <cmath>

#include "core/model/angle.hpp"
#include "core/model/unicycle.hpp"

namespace wmr {

void CommandBuffer::sent(double t, const Control& u) {
  sent_.emplace_back(t, u);
  if (sent_.size() > kKept) sent_.pop_front();
}

Control CommandBuffer::inEffect(double at) const {
  Control u = Control::Zero();
  for (const auto& [t, c] : sent_) {
    if (t + delay_ > at) break;
    u = c;
  }
  return u;
}

State CommandBuffer::predict(const State& measured, double from, double to) const {
  State x = measured;
  double now = from;
  // The switching instants t_j + D inside (from, to), in order; each piece is an arc of (1).
  for (const auto& [t, c] : sent_) {
    const double switchAt = t + delay_;
    if (switchAt <= now) continue;
    if (switchAt >= to) break;
    x = exactUnicycle(x, inEffect(now), switchAt - now);
    now = switchAt;
  }
  if (to > now) x = exactUnicycle(x, inEffect(now), to - now);
  return x;
}

namespace {

// The whole number of units nearest to x with lo <= n unit <= hi (lo <= 0 <= hi).
double nearestInside(double x, double unit, double lo, double hi) {
  double n = std::round(x / unit);
  const double slack = 1e-9;  // keeps exact bounds such as 0.6 m/s = 600 mm/s
  if (n * unit > hi + slack) n = std::floor(hi / unit + slack);
  if (n * unit < lo - slack) n = std::ceil(lo / unit - slack);
  return n * unit;
}

}  // namespace

Control roundedAsRobot(const Control& u, const InputBounds& bounds) {
  const Control c = bounds.clamp(u);
  // Clamped once more: n x unit may sit an ulp outside a bound that is a whole unit.
  return bounds.clamp(Control(nearestInside(c(0), 0.001, bounds.v_min, bounds.v_max),
                              nearestInside(c(1), degToRad(1.0), bounds.omega_min, bounds.omega_max)));
}

}  // namespace wmr
