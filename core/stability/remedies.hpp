#pragma once
// What to move to make (17a) or (17b) hold: for each weight (13) or gain (15) of the
// condition, the direction that raises its margin and the value at which the condition
// holds when that parameter alone moves. Derived from the conditions themselves, so that a
// view says "raise alpha to 4" from the numbers, never from a table of advice.
#include <optional>
#include <string>
#include <vector>

#include "core/problem/weights.hpp"

namespace wmr {

struct Remedy {
  std::string parameter;  // "alpha", "q11", ... as the fields are named
  int direction = 0;      // +1 raise, -1 lower: the sign of the margin's change
  // The nearest value where the margin reaches 0 with the others fixed; none when this
  // parameter alone cannot make the condition hold (a weight would have to reach 0).
  std::optional<double> target;
  bool gain = false;  // alpha or beta: never enters the optimisation, so moving it is free
};

// The moves that make a violated condition hold, the gain first, then the weights by the
// smallest relative change; empty when the condition holds or an input is invalid.
std::vector<Remedy> remedies17a(const Weights& w, const TerminalGains& g);
std::vector<Remedy> remedies17b(const Weights& w, const TerminalGains& g);

}  // namespace wmr
