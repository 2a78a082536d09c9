#pragma once
// The terminal ingredient of the optimal control problem (6): which stabilizing design a
// controller uses. The paper's two (the terminal equality and the terminal region with its
// terminal cost) and the baseline without either are built in; more register themselves
// (core/ocp/terminal_designs.hpp) and from then on every menu, flag, file and log lists them.
// A design is a small value (its place in the list), so it compares, copies and keys maps
// like the enum it replaces.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wmr {

// The values of registered parameters by name (Scenario::extra): a terminal design's own,
// which its ingredient is built from.
using ParameterValues = std::map<std::string, double, std::less<>>;

class TerminalDesign {
 public:
  static const TerminalDesign Equality;  // x_e(t+T) = 0, (8)-(9)
  static const TerminalDesign Region;    // terminal cost (12) and terminal region (18), (10)
  static const TerminalDesign None;      // neither: the baseline that shows why the other two exist

  constexpr TerminalDesign() = default;  // Equality
  // Its place in terminalDesigns(): built-ins first, then in the order registered.
  constexpr int index() const { return index_; }
  // The design at that place; throws std::out_of_range past the list.
  static TerminalDesign at(int index);

  friend constexpr bool operator==(TerminalDesign, TerminalDesign) = default;
  friend constexpr auto operator<=>(TerminalDesign, TerminalDesign) = default;

 private:
  constexpr explicit TerminalDesign(int index) : index_(index) {}
  int index_ = 0;
};
inline constexpr TerminalDesign TerminalDesign::Equality{0};
inline constexpr TerminalDesign TerminalDesign::Region{1};
inline constexpr TerminalDesign TerminalDesign::None{2};

// What the program says of a design, wherever it names one.
struct TerminalDesignInfo {
  std::string name;         // files, logs, flags, lessons: "equality", lower-case [a-z_0-9]
  std::string label;        // the Controller panel's menu: "Terminal equality (8)-(9)"
  std::string legend;       // plots' legends, with the equations: "equality (8)-(9)"
  std::string description;  // a sentence's object: "terminal equality x_e(T) = 0 (8)-(9)"
};

// Every design: the built-in ones, then the registered ones.
std::vector<TerminalDesign> terminalDesigns();
const TerminalDesignInfo& info(TerminalDesign d);
std::string_view toString(TerminalDesign d);  // info(d).name
std::string_view describe(TerminalDesign d);  // info(d).description
std::optional<TerminalDesign> parseTerminalDesign(std::string_view name);
// "equality, region, none" (and the registered ones): for messages and --help.
std::string terminalDesignNames(std::string_view lastSeparator = " or ");

namespace detail {
// The list's half of core/ocp's registerTerminalDesign, which also keeps the design's
// ingredient; call that one. Throws std::invalid_argument for a name that is taken or
// malformed, or that a flag could not spell ("compare" is the panel's and CLI's own).
TerminalDesign addTerminalDesign(TerminalDesignInfo info);
}  // namespace detail

}  // namespace wmr
