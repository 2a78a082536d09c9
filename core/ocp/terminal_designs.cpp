#include "core/ocp/terminal_designs.hpp"

#include <deque>
#include <stdexcept>

#include "core/ocp/terminal_equality.hpp"
#include "core/ocp/terminal_region.hpp"

namespace wmr {

namespace {

// In the order of terminalDesigns(): the built-in ones at their indices, then the registered.
std::deque<TerminalFactory>& factories() {
  static std::deque<TerminalFactory> list{
      [](const ParameterValues&) { return std::make_shared<TerminalEquality>(); },
      [](const ParameterValues&) { return std::make_shared<TerminalRegion>(); },
      [](const ParameterValues&) { return std::make_shared<NoTerminal>(); },
  };
  return list;
}

}  // namespace

TerminalDesign registerTerminalDesign(TerminalDesignInfo info, TerminalFactory make) {
  if (!make) throw std::invalid_argument("terminal design " + info.name + ": no factory of its ingredient");
  factories();  // the built-in ones first
  const TerminalDesign d = detail::addTerminalDesign(std::move(info));
  factories().push_back(std::move(make));
  return d;
}

std::shared_ptr<const TerminalIngredient> makeTerminalIngredient(TerminalDesign d, const ParameterValues& values) {
  auto made = factories().at(std::size_t(d.index()))(values);
  if (!made) throw std::logic_error("terminal design " + std::string(toString(d)) + ": its factory made nothing");
  return made;
}

}  // namespace wmr
