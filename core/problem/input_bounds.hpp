#pragma once
// The actuators' limits (21): every control sent to a plant lies inside them.
#include "core/model/types.hpp"

namespace wmr {

// Input saturation (21): v in [vMin, vMax] m/s, omega in [omegaMin, omegaMax] rad/s.
struct InputBounds {
  double vMin = -0.25, vMax = 0.6;
  double omegaMin = -0.7, omegaMax = 0.7;
  // NaN components become 0 (stop), then everything is clamped into the box.
  Control clamp(const Control& u) const;
  bool contains(const Control& u, double tol = 1e-9) const;
};

}  // namespace wmr
