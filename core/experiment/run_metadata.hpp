#pragma once
// The metadata a run log carries (docs/log-format.md): which program and version wrote it
// when, the scenario with all its controller settings, the solver's and the simulator's
// settings, the plant and how the run ended; and the way back from a log to those values.
#include <optional>
#include <string>
#include <vector>

#include "core/experiment/csv_log.hpp"
#include "core/settings/run_settings.hpp"
#include "core/settings/solver_settings.hpp"
#include "core/scenario/scenario.hpp"
#include "core/simulation/simulator_options.hpp"

namespace wmr {

inline constexpr const char* kLogFormat = "wmr-nmpc-log 1";

struct RunDescription {
  std::string app;      // "wmr-nmpc", "wmr-nmpc-cli"
  std::string version;  // the project's version (WMR_VERSION)
  // The run's settings, whole: the scenario with the lane's design, the solver, the model's
  // substeps and the simulator's effects, written into the metadata as they are.
  RunSettings settings;
  bool simulated = true;  // false: a robot run, whose log has no simulator section
  std::string plant;    // Plant::name(): "simulator (ideal)", "Pioneer at tcp:..."
  RunOutcome outcome;
  // What the loop knew of the link (docs/robot.md, "Timing of the link"), one line:
  // "grid packets, delay 0.2 s (measured), pose age on, rounding on"; empty: nothing.
  std::string link;
  // Controllers changed while the run was paused, in order (the settings above are the
  // run's start): the keys controller.change.1, .2, ...
  std::vector<ControllerChange> changes;
};

// One change as its metadata value: "k=12; t=3.6; design=region; N=20; Q=1 1 0.2; ...".
std::string describeChange(const ControllerChange& c);

// The metadata of `d`, dated now (UTC, ISO 8601) unless `date` is given.
CsvMetadata runMetadata(const RunDescription& d, const std::string& date = {});

// Back from a log's metadata: what runMetadata was given, read again. Throws CsvLogError
// (line 0) for metadata that names a key but holds a value the key cannot take; absent keys
// leave the defaults.
struct LoggedRun {
  // The run, its settings whole. The scenario is scenario.json's; a log without it (written
  // before metadata existed) gets forward-90 with the log's design, named after the file,
  // its dt and duration from the log's times. `simulated` says whether the log has a
  // simulator section (settings.simulator then holds it). The solver names no Ipopt options
  // file, whatever the log names: a log that is opened does not choose the next run's.
  // The outcome's end and message are the metadata's; its steps and final state the records'.
  RunDescription description;
  bool hasScenario = false;  // scenario.json was there
  // The Ipopt options file the run used and what it said (solver.ipopt_options and
  // solver.ipopt_options_content): for the reader to see, not applied to the solver.
  std::string ipoptOptionsFile, ipoptOptionsContent;
  std::string date;
  std::vector<int> changedAt;  // the steps k of controller.change.1, .2, ...

  const RunSettings& settings() const { return description.settings; }
};
LoggedRun describeLog(const CsvLog& log, const std::string& file = {});

}  // namespace wmr
