#pragma once
// The actuators' limits (21): every control sent to a plant lies inside them.
#include "core/model/types.hpp"

namespace wmr {

// Input saturation (21): v in [v_min, v_max] m/s, omega in [omega_min, omega_max] rad/s.
struct InputBounds {
  double v_min = -0.25, v_max = 0.6;
  double omega_min = -0.7, omega_max = 0.7;
  // NaN components become 0 (stop), then everything is clamped into the box.
  Control clamp(const Control& u) const;
  bool contains(const Control& u, double tol = 1e-9) const;
};

}  // namespace wmr
