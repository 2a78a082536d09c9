// wmr-nmpc-cli: the headless front end. Every verb drives the same core objects as the GUI.
#include <exception>
#include <iostream>

#include "app/cli/args.hpp"
#include "app/cli/verbs.hpp"
#include "core/scenario/scenario_io.hpp"

namespace {

void printHelp() {
  std::cout << "wmr-nmpc-cli: stabilizing NMPC for wheeled mobile robots, headless\n\n"
               "usage: wmr-nmpc-cli VERB [options]\n\n";
  for (const auto& v : wmr::cli::verbs()) {
    std::cout << "  " << v.synopsis << "\n      " << v.summary << "\n";
    if (!v.details.empty()) std::cout << v.details;
    std::cout << "\n";
  }
  std::cout << "NAME is a catalogue name (see `scenarios`) or the path of a scenario file.\n"
               "Run `wmr-nmpc-cli VERB --help` for one verb.\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printHelp();
    return args.empty() ? 1 : 0;
  }
  const std::string name = args[0];
  args.erase(args.begin());
  for (const auto& v : wmr::cli::verbs()) {
    if (v.name != name) continue;
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
      std::cout << "usage: wmr-nmpc-cli " << v.synopsis << "\n  " << v.summary << "\n"
                << v.details;
      return 0;
    }
    try {
      return v.run(args);
    } catch (const wmr::cli::UsageError& e) {
      std::cerr << "wmr-nmpc-cli " << name << ": " << e.what() << "\nusage: wmr-nmpc-cli "
                << v.synopsis << "\n";
      return 64;
    } catch (const wmr::ScenarioError& e) {
      std::cerr << "wmr-nmpc-cli " << name << ": scenario error: " << e.what() << "\n";
      return 65;
    } catch (const std::exception& e) {
      std::cerr << "wmr-nmpc-cli " << name << ": " << e.what() << "\n";
      return 70;
    }
  }
  std::cerr << "wmr-nmpc-cli: unknown verb '" << name << "' (try --help)\n";
  return 64;
}
