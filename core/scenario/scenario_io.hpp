#pragma once
// Scenario files: JSON, documented in docs/scenario-format.md.
#include <stdexcept>
#include <string>

#include "core/scenario/scenario.hpp"

namespace wmr {

// A file that cannot become a scenario. `field` is the JSON path of the offending member
// ("controller.Q[2]"), empty for syntax errors; what() reads "field: reason".
struct ScenarioError : std::runtime_error {
  ScenarioError(std::string field, std::string reason, std::string file = {})
      : std::runtime_error((file.empty() ? "" : file + ": ") + (field.empty() ? "" : field + ": ") +
                           reason),
        field(std::move(field)),
        reason(std::move(reason)),
        file(std::move(file)) {}
  std::string field;
  std::string reason;
  std::string file;
};

Scenario scenarioFromJson(const std::string& text);
std::string scenarioToJson(const Scenario& s);

Scenario loadScenarioFile(const std::string& path);
void saveScenarioFile(const Scenario& s, const std::string& path);

// A catalogue name ("forward-90") or the path of a scenario file.
Scenario resolveScenario(const std::string& nameOrPath);

}  // namespace wmr
