#include "widgets/editors/design_choice.hpp"

namespace wmr::widgets {

std::optional<DesignChoice> DesignChoice::parse(std::string_view name) {
  if (name == "compare") return Compare;
  if (const auto d = parseTerminalDesign(name)) return of(*d);
  return std::nullopt;
}

DesignChoice DesignChoice::fromKey(int key) { return key < 0 ? Compare : of(TerminalDesign::at(key)); }

std::vector<TerminalDesign> DesignChoice::designs() const {
  if (compare()) return {TerminalDesign::Equality, TerminalDesign::Region};
  return {TerminalDesign::at(key_)};
}

std::string_view DesignChoice::name() const { return compare() ? std::string_view("compare") : toString(TerminalDesign::at(key_)); }

}  // namespace wmr::widgets
