#include "core/problem/input_bounds.hpp"

#include <algorithm>
#include <cmath>

namespace wmr {

Control InputBounds::clamp(const Control& u) const {
  const double v = std::isfinite(u(0)) ? u(0) : 0.0;
  const double w = std::isfinite(u(1)) ? u(1) : 0.0;
  return Control(std::clamp(v, vMin, vMax), std::clamp(w, omegaMin, omegaMax));
}

bool InputBounds::contains(const Control& u, double tol) const {
  return std::isfinite(u(0)) && std::isfinite(u(1)) && u(0) >= vMin - tol &&
         u(0) <= vMax + tol && u(1) >= omegaMin - tol && u(1) <= omegaMax + tol;
}

}  // namespace wmr
