#include "core/scenario/scenario.hpp"

#include "core/scenario/limits.hpp"

#include <algorithm>
#include <cmath>

namespace wmr {

std::string_view toString(TerminalDesign d) {
  switch (d) {
    case TerminalDesign::Equality: return "equality";
    case TerminalDesign::Region: return "region";
    case TerminalDesign::None: return "none";
  }
  return "equality";
}

std::optional<TerminalDesign> parseTerminalDesign(std::string_view name) {
  if (name == "equality") return TerminalDesign::Equality;
  if (name == "region") return TerminalDesign::Region;
  if (name == "none") return TerminalDesign::None;
  return std::nullopt;
}

std::string_view describe(TerminalDesign d) {
  switch (d) {
    case TerminalDesign::Equality: return "terminal equality x_e(T) = 0 (8)-(9)";
    case TerminalDesign::Region: return "terminal region (18) with terminal cost (12)";
    case TerminalDesign::None: return "no terminal ingredient (baseline)";
  }
  return "";
}

std::string_view toString(ReferenceKind k) {
  switch (k) {
    case ReferenceKind::Parking: return "parking";
    case ReferenceKind::Circle: return "circle";
    case ReferenceKind::Eight: return "eight";
    case ReferenceKind::Sinusoid: return "sinusoid";
  }
  return "parking";
}

Control InputBounds::clamp(const Control& u) const {
  const double v = std::isfinite(u(0)) ? u(0) : 0.0;
  const double w = std::isfinite(u(1)) ? u(1) : 0.0;
  return Control(std::clamp(v, vMin, vMax), std::clamp(w, omegaMin, omegaMax));
}

bool InputBounds::contains(const Control& u, double tol) const {
  return std::isfinite(u(0)) && std::isfinite(u(1)) && u(0) >= vMin - tol &&
         u(0) <= vMax + tol && u(1) >= omegaMin - tol && u(1) <= omegaMax + tol;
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
