#pragma once
// A terminal design that exists only in test builds (tests/terminal_penalty.cpp).
#include "core/problem/terminal_design.hpp"

namespace wmr::test {
// "penalty": the terminal penalty (P/2) |x_e(T)|^2, with P its parameter penalty_p.
TerminalDesign terminalPenalty();
}  // namespace wmr::test
