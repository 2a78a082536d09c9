#pragma once
// A scenario: one of the paper's experiments (section IV), or a user's own. It holds what
// the controller needs (dt, N, Q, R, alpha, beta, bounds (21)) and what the run needs
// (reference, start pose, duration).
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/model/types.hpp"
#include "core/reference/parametric.hpp"
#include "core/reference/reference.hpp"

namespace wmr {

// The terminal ingredient of the optimal control problem.
enum class TerminalDesign {
  Equality,  // x_e(t+T) = 0, (8)-(9)
  Region,    // terminal cost (12) and terminal region (18), (10)
  None,      // neither: the baseline that shows why the other two exist
};
std::string_view toString(TerminalDesign d);
std::optional<TerminalDesign> parseTerminalDesign(std::string_view name);
std::string_view describe(TerminalDesign d);

// Q = diag(q11, q22, q33), R = diag(r11, r22), (13).
struct Weights {
  double q11 = 1.0, q22 = 1.0, q33 = 0.2;
  double r11 = 0.125, r22 = 0.8;
};

// alpha and beta of the terminal controller (15).
struct TerminalGains {
  double alpha = 4.0;
  double beta = 1.0;
};

// Input saturation (21): v in [vMin, vMax] m/s, omega in [omegaMin, omegaMax] rad/s.
struct InputBounds {
  double vMin = -0.25, vMax = 0.6;
  double omegaMin = -0.7, omegaMax = 0.7;
  // NaN components become 0 (stop), then everything is clamped into the box.
  Control clamp(const Control& u) const;
  bool contains(const Control& u, double tol = 1e-9) const;
};

enum class ReferenceKind { Parking, Circle, Eight, Sinusoid };
std::string_view toString(ReferenceKind k);

struct ReferenceSpec {
  ReferenceKind kind = ReferenceKind::Parking;
  Pose goal{2.0, 2.0, 0.0};  // parking only
  SinusoidParams sinusoid;   // circle, eight and sinusoid
  std::unique_ptr<Reference> make() const;
};

struct Scenario {
  std::string name;
  std::string description;
  ReferenceSpec reference;
  Pose start;
  double duration = 30.0;  // s
  TerminalDesign design = TerminalDesign::Equality;
  double dt = 0.3;  // controller update step, s
  int N = 30;       // prediction steps; T = N dt
  Weights weights;
  TerminalGains gains;
  InputBounds bounds;

  double horizon() const { return N * dt; }
  int steps() const;  // closed-loop steps in `duration`
};

}  // namespace wmr
