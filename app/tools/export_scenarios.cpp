// wmr-export-scenarios DIR: writes every scenario of the paper's catalogue to
// DIR/NAME.wmr.json, the example files the package installs (cmake/Install.cmake). A build
// tool, never installed: the files come from the catalogue's code, so they cannot drift
// from what `--scenario NAME` runs.
#include <exception>
#include <filesystem>
#include <iostream>

#include "core/scenario/catalogue.hpp"
#include "core/settings/scenario_io.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: wmr-export-scenarios DIR\n";
    return 64;
  }
  try {
    std::filesystem::create_directories(argv[1]);
    for (const wmr::Scenario& s : wmr::paperScenarios())
      wmr::saveScenarioFile(s, (std::filesystem::path(argv[1]) / (s.name + ".wmr.json")).string());
  } catch (const std::exception& e) {
    std::cerr << "wmr-export-scenarios: " << e.what() << "\n";
    return 70;
  }
  return 0;
}
