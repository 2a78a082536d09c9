#pragma once
// A robustness study: seeded random starts around a parking goal (in a box or a ring, any
// heading), each a closed loop under every design, solver and horizon compared, on the same
// simulator. The same starts for every combination, so that the comparison is paired: a start
// from which one combination fails and another does not is a finding, not noise.
//
// Its points are (start, combination) pairs, index = start * combinations + combination, run
// like a study's cells (point_pool.hpp) and kept as one line each (a journal, MPI).
#include <cstdint>
#include <optional>
#include <ostream>
#include <stop_token>
#include <string>
#include <vector>

#include "core/experiment/runner.hpp"
#include "core/experiment/run_verdict.hpp"
#include "core/scenario/scenario.hpp"
#include "core/simulation/simulator_options.hpp"

namespace wmr::study {

enum class StartRegion { Box, Ring };

struct RobustnessConfig {
  Scenario base;               // a parking scenario: its goal is the centre of the starts
  SimulatorOptions simulator;
  SolverSettings solver;        // tolerance, limits; `solver` replaced by each of `solvers`
  std::vector<TerminalDesign> designs{TerminalDesign::Region};
  std::vector<SolverKind> solvers{SolverKind::Riccati};
  std::vector<int> horizons{30};
  int starts = 100;
  std::uint64_t seed = 1;
  StartRegion region = StartRegion::Box;
  double inner = 0.0, outer = 3.0;  // m: a box's half side (outer), a ring's radii
  double away = 0.1;                // m: a loop that ends farther from the goal "ends away"

  struct Combination {
    TerminalDesign design;
    SolverKind solver;
    int N;
    std::string text() const;  // "region riccati N=30"
  };
  int combinations() const { return int(designs.size() * solvers.size() * horizons.size()); }
  Combination combination(int k) const;  // designs vary slowest, horizons fastest
  int points() const { return starts * combinations(); }
};

// The start poses, from the seed alone.
std::vector<Pose> robustnessStarts(const RobustnessConfig& c);

// Throws StudyError for a scenario that is not parking, no design, solver or horizon, an
// unknown solver, starts out of range.
void validate(const RobustnessConfig& c);

struct RobustnessLoop {
  RunVerdict verdict = RunVerdict::Completed;
  int steps = 0, failedSteps = 0;
  double finalError = 0.0;  // m, |(x_e, y_e)| at the end
  double gamma = 0.0;
  double cMedianMs = 0.0, loopS = 0.0;  // the wall clock's: left out of the compared tables
  bool failed() const { return failedSteps > 0; }
  bool endsAway(double away) const { return finalError > away; }
};

// Runs point `index` (nothing when `stop` ended it in its middle).
std::optional<RobustnessLoop> runRobustnessPoint(const RobustnessConfig& c, const std::vector<Pose>& starts,
                                                 int index, std::stop_token stop);
std::string encodeLoop(const RobustnessLoop& l);
RobustnessLoop decodeLoop(const std::string& line);  // StudyError for a line that is not one

// The outputs, from the loops by point index (an empty slot: not run). `timing` false leaves
// out the wall clock's columns, so that two runs write the same bytes.
void writeRobustnessCsv(std::ostream& os, const RobustnessConfig& c, const std::vector<Pose>& starts,
                        const std::vector<std::optional<RobustnessLoop>>& loops, bool timing);
// A markdown table, one row per combination.
void writeRobustnessSummary(std::ostream& os, const RobustnessConfig& c,
                            const std::vector<std::optional<RobustnessLoop>>& loops, bool timing);
// The starts from which exactly one combination failed (and every combination ran).
void writeOnlyOneFailed(std::ostream& os, const RobustnessConfig& c, const std::vector<Pose>& starts,
                        const std::vector<std::optional<RobustnessLoop>>& loops);
// What defines the points, for a journal's fingerprint.
std::string robustnessIdentity(const RobustnessConfig& c);

}  // namespace wmr::study
