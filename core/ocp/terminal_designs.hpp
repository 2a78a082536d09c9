#pragma once
// The open set of terminal designs: each is a name (core/problem/terminal_design.hpp) and a
// factory of its terminal ingredient, built from the design's own parameters. The paper's
// two and the baseline are built in; a new design is one class and one call here, and its
// parameters rows of the table of parameters whose `design` is it (docs/architecture.md,
// "Adding a terminal design").
#include <functional>
#include <memory>

#include "core/ocp/terminal_ingredient.hpp"
#include "core/problem/terminal_design.hpp"

namespace wmr {

// The ingredient of a design from the values of its parameters (a run's Scenario::extra);
// a parameter the values leave out is at its row's initial value there already.
using TerminalFactory = std::function<std::shared_ptr<const TerminalIngredient>(const ParameterValues&)>;

// Adds a design, from then on listed by terminalDesigns() and so by every menu, flag, file
// and log; returns it. Throws std::invalid_argument for a name that is taken or malformed,
// or an empty factory. Designs are registered before any run starts (not thread-safe), as
// static initializers are.
TerminalDesign registerTerminalDesign(TerminalDesignInfo info, TerminalFactory make);

std::shared_ptr<const TerminalIngredient> makeTerminalIngredient(TerminalDesign d,
                                                                 const ParameterValues& values = {});

}  // namespace wmr
