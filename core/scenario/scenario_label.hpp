#pragma once
// A scenario's name and description follow what it holds. A catalogue scenario whose goal,
// path, start or controller settings were changed is no longer the paper's experiment,
// and a file, a log or a status bar that still calls it "forward-90, paper Table I" says
// something untrue; so it is named "custom-forward-90" and described by its content
// ("Custom parking to (1 m, 1 m, 90 deg), from forward-90 (changed: goal)"). Scenarios
// that never came from the catalogue keep their own names (docs/scenario-format.md).
#include <string>
#include <vector>

#include "core/scenario/scenario.hpp"

namespace wmr {

// What the two scenarios' contents differ in, in the words the description uses: "goal",
// "path", "reference", "start", "dt", "N", "Q", "R", "alpha", "beta", "bounds". Not content:
// the name, the description, the design (the paper runs each experiment with both) and the
// duration (how long the run is watched; a log has its own final time). Numbers equal
// within 1e-9 (relative) are equal, so a value that went through a text field is the same.
std::vector<std::string> contentDifferences(const Scenario& a, const Scenario& b);
inline bool sameContent(const Scenario& a, const Scenario& b) { return contentDifferences(a, b).empty(); }

// The catalogue scenario that `s` says it is or was made from: its name ("forward-90") or
// the one a custom name carries ("custom-forward-90"); nullptr for a user's own name.
const Scenario* catalogueOrigin(const Scenario& s);

// `s` with the name and description its content calls for: a catalogue scenario's own when
// the content is that scenario's (any of the catalogue's: a goal dragged onto forward-180's
// is forward-180), else the custom ones; unchanged when `s` has no catalogue origin.
Scenario labelledByContent(Scenario s);

}  // namespace wmr
