#include "core/ocp/ocp.hpp"

#include <algorithm>
#include <cmath>

#include "core/ocp/terminal_equality.hpp"
#include "core/ocp/terminal_region.hpp"

namespace wmr {

std::shared_ptr<const TerminalIngredient> makeTerminalIngredient(TerminalDesign d) {
  switch (d) {
    case TerminalDesign::Equality: return std::make_shared<TerminalEquality>();
    case TerminalDesign::Region: return std::make_shared<TerminalRegion>();
    case TerminalDesign::None: break;
  }
  return std::make_shared<NoTerminal>();
}

Ocp makeOcp(const OcpSettings& s) {
  Ocp o;
  o.dims = s.dims;
  o.stage.w = s.weights;
  o.model = DiscreteModel{s.dt, std::max(1, s.substeps)};
  o.bounds = s.bounds;
  o.terminal = makeTerminalIngredient(s.design);
  return o;
}

Ocp Ocp::with(TerminalDesign d) const {
  Ocp o = *this;
  o.terminal = makeTerminalIngredient(d);
  return o;
}

const char* refusalOf(const Ocp& ocp, const State& x) {
  if (!x.allFinite()) return "the measured state is not finite";
  if (!ocp.stage.valid()) return "the weights Q and R must be positive and finite";
  return nullptr;
}

}  // namespace wmr
