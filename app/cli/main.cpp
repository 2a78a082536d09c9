// wmr-nmpc-cli: the headless front end. Every verb drives the same core objects as the GUI.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "app/cli/verbs.hpp"
#include "app/common/command_line.hpp"
#include "app/common/exit_codes.hpp"
#include "core/settings/scenario_io.hpp"

namespace {

int runVerbs(int argc, char** argv);

}  // namespace

// Whatever a verb printed (scenarios, conditions, --help, --version), the program has only
// succeeded if it reached its reader: a full disk or a closed pipe is a failure (70).
int main(int argc, char** argv) {
  const int code = runVerbs(argc, argv);
  std::cout.flush();
  if (!std::cout && code == wmr::exitcode::kOk) {
    std::cerr << "wmr-nmpc-cli: error while writing to standard output\n";
    return wmr::exitcode::kFailure;
  }
  return code;
}

namespace {

int runVerbs(int argc, char** argv) {
  using namespace wmr;
  CLI::App app("stabilizing NMPC for wheeled mobile robots, headless", "wmr-nmpc-cli");
  const std::string docs = cli::installedDocs();
  cli::Program program(
      app, {"stabilizing NMPC for wheeled mobile robots, headless",
            "The command-line front end of WMR-NMPC Lab: the paper's experiments by name, their "
            "stability conditions (17), closed loops on the embedded simulator or a Pioneer "
            "3-AT, the reproduction of section V and solve-time benchmarks. Each verb has its "
            "own options, listed below and by `wmr-nmpc-cli VERB --help`.",
            "wmr-nmpc(1), pioneer-emu(1); the command lines and exit codes in " + docs +
                "/cli.md, scenario files in " + docs + "/scenario-format.md, logs in " + docs +
                "/log-format.md, the reproduction in " + docs + "/reproduction.md",
            {{cli::installedScenarios(),
              "the example scenario files, NAME.wmr.json: one per catalogue name (what --scenario "
              "NAME runs) and more, to copy and edit (" + docs + "/scenario-format.md)"},
             {docs, "the documentation: the user guide, the theory as implemented, the command "
                    "lines, the formats, the measurements, the licensing"},
             {"./wmr-nmpc-reproduction",
              "where reproduce writes without --out (under $HOME when the current directory "
              "cannot be written)"}},
            {}});
  std::vector<std::pair<CLI::App*, cli::VerbAction>> actions;
  for (const cli::Verb& v : cli::verbs()) {
    CLI::App* sub = app.add_subcommand(v.name, v.summary);
    actions.emplace_back(sub, v.define(*sub));
  }
  // After the verbs, which would take it over otherwise.
  app.footer("NAME is a catalogue name (see `scenarios`) or the path of a scenario file.\n"
             "Run `wmr-nmpc-cli VERB --help` for one verb.");
  if (const int code = program.parse(argc, argv); code >= 0) return code;
  for (const auto& [sub, action] : actions) {
    if (!sub->parsed()) continue;
    const std::string name = "wmr-nmpc-cli " + sub->get_name();
    try {
      return action();
    } catch (const cli::UsageError& e) {
      return program.usageError(*sub, e.what());
    } catch (const ScenarioError& e) {
      std::cerr << name << ": scenario error: " << e.what() << "\n";
      return exitcode::kDataError;
    } catch (const std::exception& e) {
      std::cerr << name << ": " << e.what() << "\n";
      return exitcode::kFailure;
    }
  }
  std::cerr << app.help();
  return program.usageError(app, "no verb given");
}

}  // namespace
