#include "core/ocp/ocp.hpp"

#include <algorithm>
#include <cmath>

#include "core/ocp/terminal_designs.hpp"

namespace wmr {

Ocp makeOcp(const OcpSettings& s) {
  Ocp o;
  o.dims = s.dims;
  o.stage.w = s.weights;
  o.model = DiscreteModel{s.dt, std::max(1, s.substeps)};
  o.bounds = s.bounds;
  o.design = s.design;
  o.terminal = makeTerminalIngredient(s.design, s.parameters);
  return o;
}

Ocp Ocp::withoutTerminal() const {
  Ocp o = *this;
  o.design = TerminalDesign::None;
  o.terminal = std::make_shared<NoTerminal>();
  return o;
}

const char* refusalOf(const Ocp& ocp, const State& x) {
  if (!x.allFinite()) return "the measured state is not finite";
  if (!ocp.stage.valid()) return "the weights Q and R must be positive and finite";
  return nullptr;
}

}  // namespace wmr
