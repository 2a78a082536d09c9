#include "core/problem/input_bounds.hpp"

#include <algorithm>
#include <cmath>

namespace wmr {

Control InputBounds::clamp(const Control& u) const {
  const double v = std::isfinite(u(0)) ? u(0) : 0.0;
  const double w = std::isfinite(u(1)) ? u(1) : 0.0;
  return Control(std::clamp(v, v_min, v_max), std::clamp(w, omega_min, omega_max));
}

bool InputBounds::contains(const Control& u, double tol) const {
  return std::isfinite(u(0)) && std::isfinite(u(1)) && u(0) >= v_min - tol &&
         u(0) <= v_max + tol && u(1) >= omega_min - tol && u(1) <= omega_max + tol;
}

}  // namespace wmr
