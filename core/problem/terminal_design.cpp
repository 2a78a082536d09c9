#include "core/problem/terminal_design.hpp"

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

}  // namespace wmr
