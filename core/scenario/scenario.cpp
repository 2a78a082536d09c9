#include "core/scenario/scenario.hpp"

#include "core/scenario/limits.hpp"

#include <algorithm>
#include <cmath>

namespace wmr {

std::string_view toString(ReferenceKind k) {
  switch (k) {
    case ReferenceKind::Parking: return "parking";
    case ReferenceKind::Circle: return "circle";
    case ReferenceKind::Eight: return "eight";
    case ReferenceKind::Sinusoid: return "sinusoid";
  }
  return "parking";
}

std::unique_ptr<Reference> ReferenceSpec::make() const {
  switch (kind) {
    case ReferenceKind::Parking: return std::make_unique<ParkingReference>(goal);
    case ReferenceKind::Circle: return std::make_unique<SinusoidTrajectory>(sinusoid, "circle (19)");
    case ReferenceKind::Eight:
      return std::make_unique<SinusoidTrajectory>(sinusoid, "figure eight (20)");
    case ReferenceKind::Sinusoid:
      return std::make_unique<SinusoidTrajectory>(sinusoid, "sinusoidal trajectory");
  }
  return std::make_unique<ParkingReference>(goal);
}

int Scenario::steps() const {
  // Saturated: a scenario beyond limits::kMaxSteps is refused where it is made
  // (limits::runSizeError), and no duration or dt may overflow the conversion.
  const double n = std::floor(duration / dt + 1e-9);
  if (!(n >= 0.0)) return 0;
  return n > limits::kMaxSteps ? static_cast<int>(limits::kMaxSteps) + 1 : static_cast<int>(n);
}

}  // namespace wmr
