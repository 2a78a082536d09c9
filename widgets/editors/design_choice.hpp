#pragma once
// What the Run button runs: one terminal design (any of terminalDesigns(), a registered one
// too), or the paper's two stabilizing designs side by side in lock step.
#include <optional>
#include <string_view>
#include <vector>

#include "core/problem/terminal_design.hpp"

namespace wmr::widgets {

class DesignChoice {
 public:
  static const DesignChoice Compare;  // equality and region, one step of each at a time
  static const DesignChoice Equality;
  static const DesignChoice Region;
  static const DesignChoice None;

  static constexpr DesignChoice of(TerminalDesign d) { return DesignChoice(d.index()); }
  // "compare" or a design's name (--design, a study's design box); nothing for another.
  static std::optional<DesignChoice> parse(std::string_view name);
  // The panel's menu keeps key() as its items' data.
  static DesignChoice fromKey(int key);
  constexpr int key() const { return key_; }

  constexpr bool compare() const { return key_ < 0; }
  // The lanes' designs, in the order the runs and the plots show them.
  std::vector<TerminalDesign> designs() const;
  std::string_view name() const;  // "compare" or the design's

  friend constexpr bool operator==(DesignChoice, DesignChoice) = default;

 private:
  constexpr explicit DesignChoice(int key) : key_(key) {}
  int key_;  // -1 compare, else the design's index
};
inline constexpr DesignChoice DesignChoice::Compare{-1};
inline constexpr DesignChoice DesignChoice::Equality = DesignChoice::of(TerminalDesign::Equality);
inline constexpr DesignChoice DesignChoice::Region = DesignChoice::of(TerminalDesign::Region);
inline constexpr DesignChoice DesignChoice::None = DesignChoice::of(TerminalDesign::None);

inline std::vector<TerminalDesign> designsOf(DesignChoice c) { return c.designs(); }

}  // namespace wmr::widgets
