#pragma once
// The terminal ingredient of the optimal control problem (6): which of the paper's two
// stabilizing designs (or neither) a controller uses.
#include <optional>
#include <string_view>

namespace wmr {

enum class TerminalDesign {
  Equality,  // x_e(t+T) = 0, (8)-(9)
  Region,    // terminal cost (12) and terminal region (18), (10)
  None,      // neither: the baseline that shows why the other two exist
};
std::string_view toString(TerminalDesign d);
std::optional<TerminalDesign> parseTerminalDesign(std::string_view name);
std::string_view describe(TerminalDesign d);

}  // namespace wmr
