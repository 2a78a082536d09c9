#pragma once
// What the NMPC solves each step (the problem description, apart from how it is solved):
// the optimal control problem (6)-(7) with one of the terminal designs, in direct multiple
// shooting over N intervals of dt.
#include "core/problem/input_bounds.hpp"
#include "core/problem/terminal_design.hpp"
#include "core/problem/weights.hpp"

namespace wmr {

struct OcpDims {
  int N = 30;  // shooting intervals
  static constexpr int nx = 3;
  static constexpr int nu = 2;
  // Decision variables: u_0, x_1, u_1, x_2, ..., u_{N-1}, x_N (x_0 is the measurement).
  int variables() const { return N * (nx + nu); }
  int terminalConstraints(TerminalDesign d) const {
    return d == TerminalDesign::Equality ? 3 : d == TerminalDesign::Region ? 2 : 0;
  }
  int constraints(TerminalDesign d) const { return N * nx + terminalConstraints(d); }
};

struct OcpSettings {
  TerminalDesign design = TerminalDesign::Equality;
  double dt = 0.3;     // interval length, s; T = N dt
  OcpDims dims;
  int substeps = 1;    // RK4 steps per interval in the continuity constraints
  Weights weights;     // Q and R of the stage cost (7)
  InputBounds bounds;  // (21)

};

}  // namespace wmr
