#pragma once
// What the NMPC solves each step, apart from how it is solved: the optimal control problem
// (6)-(7) in direct multiple shooting over N intervals of dt, as data. OcpSettings is what a
// user chooses; Ocp is the problem made of it: dims, the stage cost (13), one discrete model
// and one terminal ingredient. A solver reads an Ocp and never asks which design it holds.
#include <memory>

#include "core/ocp/discrete_model.hpp"
#include "core/ocp/layout.hpp"
#include "core/ocp/stage_cost.hpp"
#include "core/ocp/terminal_ingredient.hpp"
#include "core/problem/input_bounds.hpp"
#include "core/problem/terminal_design.hpp"
#include "core/problem/weights.hpp"

namespace wmr {

struct OcpSettings {
  TerminalDesign design = TerminalDesign::Equality;
  double dt = 0.3;     // interval length, s; T = N dt
  OcpDims dims;
  int substeps = 1;    // RK4 steps per interval in the continuity constraints
  Weights weights;     // Q and R of the stage cost (7)
  InputBounds bounds;  // (21)
  ParameterValues parameters;  // the registered rows' values: a registered design's own
};

struct Ocp {
  OcpDims dims;
  StageCost stage;        // (7) with Q, R of (13), integrated as dt * l
  DiscreteModel model;    // x_{k+1} = x_k + RK4 increment of (1)
  InputBounds bounds;     // (21) on every u_k
  TerminalDesign design;  // what `terminal` was made for: for the controller's name only
  std::shared_ptr<const TerminalIngredient> terminal;

  Layout layout() const { return Layout(dims, terminal->rows()); }
  // The same problem without its terminal ingredient (the region design's cold-start seed).
  Ocp withoutTerminal() const;
};

Ocp makeOcp(const OcpSettings& s);

// Why no solver can start on `ocp` from the measured x (a state that is not finite, weights
// that are not positive and finite), or nullptr: every controller refuses the same inputs
// with the same words.
const char* refusalOf(const Ocp& ocp, const State& x);

}  // namespace wmr
