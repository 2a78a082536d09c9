#pragma once
// Scenario files: JSON, documented in docs/scenario-format.md.
#include <stdexcept>
#include <string>

#include <vector>

#include "core/scenario/scenario.hpp"
#include "core/util/json_io.hpp"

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

// For files that hold more than the scenario (core/settings/scenario_document.hpp adds how
// the run is solved and simulated): the scenario's members of a parsed document, with the
// members named in `sections` left to the caller; the scenario's members in file order; the
// text of a file, refused past 1 MiB; and the parse, its errors as ScenarioError.
json::Document parseScenarioText(const std::string& text);
Scenario scenarioFromDocument(const json::Document& doc, const std::vector<std::string>& sections);
json::Ordered scenarioToDocument(const Scenario& s);
std::string readScenarioText(const std::string& path);
void writeScenarioText(const std::string& text, const std::string& path);
// True for a name of the catalogue, false for what looks like a file; throws ScenarioError,
// listing the catalogue, for a name that is neither.
bool isCatalogueName(const std::string& nameOrPath);

}  // namespace wmr
