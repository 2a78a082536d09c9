#include "core/scenario/limits.hpp"

#include <sstream>

#include "core/scenario/scenario.hpp"

namespace wmr::limits {

std::string Range::text() const {
  std::ostringstream os;
  os.precision(15);  // the seed's top, 4294967295, must not read 4.29497e+09
  os << (loOpen ? "(" : "[") << lo << ", " << hi << "]";
  return os.str();
}

std::optional<std::string> runSizeError(const Scenario& s) {
  const double steps = std::floor(s.duration / s.dt + 1e-9);
  std::ostringstream os;
  os.precision(3);
  if (!(steps >= 1.0)) return "the duration is shorter than one step dt";
  if (steps > kMaxSteps) {
    os << "duration / dt = " << steps << " steps, more than the limit of " << kMaxSteps
       << " steps per run";
    return os.str();
  }
  if (steps * s.N > kMaxHorizonSteps) {
    os << "N x steps = " << s.N << " x " << steps << " = " << steps * s.N
       << ", more than the limit of " << kMaxHorizonSteps << " per run";
    return os.str();
  }
  return std::nullopt;
}

}  // namespace wmr::limits
