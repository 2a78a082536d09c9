#pragma once
// A scenario: one of the paper's experiments (section IV), or a user's own. It holds what
// the controller needs (dt, N, Q, R, alpha, beta, bounds (21)) and what the run needs
// (reference, start pose, duration).
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/model/types.hpp"
#include "core/problem/input_bounds.hpp"
#include "core/problem/terminal_design.hpp"
#include "core/problem/weights.hpp"
#include "core/reference/parametric.hpp"
#include "core/reference/reference.hpp"

namespace wmr {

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
  // The values of registered parameters (core/settings/parameter.hpp: a terminal design's,
  // a test's weight), by name; the built-in ones are the members above.
  ParameterValues extra;

  double horizon() const { return N * dt; }
  int steps() const;  // closed-loop steps in `duration`
};

}  // namespace wmr
