#pragma once
// Options shared by the verbs that run closed loops (run, reproduce, bench).
#include <memory>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "app/cli/args.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/metrics_json.hpp"
#include "core/experiment/runner.hpp"
#include "core/scenario/scenario.hpp"
#include "core/simulation/plant.hpp"
#include "core/simulation/simulator_options.hpp"

namespace wmr::cli {

std::set<std::string> withSimulatorOptions(std::set<std::string> valued);
std::set<std::string> withSimulatorFlags(std::set<std::string> flags);
// --sim-noise, --sim-delay, --sim-accel, --sim-slip, --sim-quantize, --sim-seed
SimulatorOptions simulatorOptionsFromArgs(const Args& args);

// --scenario NAME|FILE with --design, --N, --dt, --duration overrides: one scenario, or
// two with --design compare (equality, then region), which run as two lanes in lock step.
std::vector<Scenario> scenariosFromArgs(const Args& args);
// --paced, --speed, --tol, --max-iter, --substeps
RunOptions runOptionsFromArgs(const Args& args);
// The embedded simulator, or a robot given by --robot tcp:HOST:PORT | serial:DEV[:BAUD].
std::unique_ptr<Plant> makePlant(const Args& args, const Scenario& s, const SimulatorOptions& o);

void printMetrics(std::ostream& os, const Scenario& s, const RunOutcome& out, const RunMetrics& m);

extern const char* const kSimulatorHelp;

}  // namespace wmr::cli
