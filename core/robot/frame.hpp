#pragma once
// Poses between two planar frames: the odometry frame placed in the world (PioneerPlant)
// and the world seen from the odometry origin (the emulator's SETO).
#include <cmath>

#include "core/model/types.hpp"

namespace wmr::pioneer {

// The pose `rel`, given in the frame whose origin is `origin`, in the outer frame.
inline State composePose(const State& origin, const State& rel) {
  const double c = std::cos(origin(2)), s = std::sin(origin(2));
  return State(origin(0) + c * rel(0) - s * rel(1), origin(1) + s * rel(0) + c * rel(1),
               origin(2) + rel(2));
}

// The inverse: where `p` lies seen from `origin`. Headings are subtracted, not wrapped.
inline State relativePose(const State& origin, const State& p) {
  const double c = std::cos(origin(2)), s = std::sin(origin(2));
  const State d = p - origin;
  return State(c * d(0) + s * d(1), -s * d(0) + c * d(1), d(2));
}

}  // namespace wmr::pioneer
