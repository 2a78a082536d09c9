#pragma once
// The one table of a run's numeric parameters. A row gives a quantity its one spelling (the
// file's member, the log's key, the flag, the study's axis and the Controller panel's field
// are all `name`, the first two after the row's section), its unit, its range, its help and
// its get and set on a RunSettings. The scenario files' reader and writer, the log's
// metadata, the CLI's flags and their --help (and so the man pages), the studies, the
// Controller panel and `wmr-nmpc-cli parameters` (docs/parameters.md) iterate it, so that a
// new weight is a row, not twenty edits (docs/architecture.md, "Adding a weight").
#include <deque>
#include <optional>
#include <string>
#include <string_view>

#include "core/problem/terminal_design.hpp"
#include "core/scenario/limits.hpp"

namespace wmr {
struct RunSettings;
struct Scenario;
}

namespace wmr::settings {

// What a parameter belongs to: the object of a scenario file that holds it, and the prefix of
// its log key ("controller.q11"). Start and Goal are the file's "start" and "reference.goal";
// Run is the file's top level (duration); Solver is the "solver" object of a file saved with
// its solver (scenario_document.hpp) and the log's solver.* keys; Simulator rows are a
// study's knobs over the simulator's effects, no file member of their own.
enum class Section { Controller, Bounds, Start, Goal, Run, Solver, Simulator };
std::string_view toString(Section s);  // "controller", "bounds", "start", "reference.goal", "", "solver", "simulator"

struct Parameter {
  std::string_view name{};  // the one spelling; the flag is "--" + name
  Section section = Section::Controller;
  std::string_view unit{};  // "" for a pure number
  limits::Range range{0.0, 0.0};
  std::string_view help{};  // one line: --help, the docs' table, the panel's tooltip
  // Typed access to the member; both null for a registered row, whose value lives in
  // Scenario::extra under its name (`initial` where nothing set it).
  double (*get)(const RunSettings&) = nullptr;
  void (*set)(RunSettings&, double) = nullptr;
  double initial = 0.0;
  bool integer = false;     // whole values only (N)
  bool conditions = false;  // enters the stability conditions (17a)/(17b)
  std::string_view key{};     // the member's name in its file object when not `name` ("x" of "start")
  std::string_view label{};   // an axis's label when "name (unit)" is not the right one
  std::string_view alias{};   // an older name that flags and studies still accept ("goal_x", "max-iter")
  bool sizesRun = false;      // enters the size of a run (limits::runSizeError): dt, N, duration
  // A terminal design's own parameter: it applies, is written and logged, and its field is
  // shown, only where a run uses that design (core/ocp/terminal_designs.hpp).
  std::optional<TerminalDesign> design{};

  // The file member and the log key: "controller.q11", "start.x", "duration".
  std::string path() const;
  std::string flag() const { return "--" + std::string(name); }
  std::string fileKey() const { return std::string(key.empty() ? name : key); }
  // "q11", "dt (s)", or the label given.
  std::string axisLabel() const;
  // A member of scenario files and logs (the Simulator rows are not).
  bool inFile() const { return section != Section::Simulator; }
  // Whether the scenario has this quantity: a parking goal's coordinates are not a
  // trajectory's, and a design's parameter is not another design's.
  bool appliesTo(const Scenario& s) const { return !whyNotFor(s); }
  // Why it does not, in words that name the row ("x_r is a parking goal's, and eight tracks
  // a trajectory"); nothing where it does.
  std::optional<std::string> whyNotFor(const Scenario& s) const;

  double value(const RunSettings& s) const;
  // Sets v as it is: for a reader that has checked it against `range` already.
  void assign(RunSettings& s, double v) const;
  // Sets v. Returns what is wrong with it instead (outside the range, not a whole number, a
  // parking goal's coordinate for a trajectory, a run grown past limits::runSizeError), in
  // words that name the parameter and the range; nothing when v was set.
  std::optional<std::string> apply(RunSettings& s, double v) const;
};

// Every row: the built-in ones in the order of docs/parameters.md, then the registered ones.
// The rows' addresses stay valid while more are registered.
const std::deque<Parameter>& parameters();
// The row of that name or alias, case ignored; null when there is none.
const Parameter* findParameter(std::string_view name);
// The same for a name fixed in code (the panel's layout, the lessons' N, a test's q22):
// throws std::invalid_argument, naming the table's rows, when there is none.
const Parameter& parameter(std::string_view name);
// "dt, N, q11, ...": every name, for messages and help.
std::string parameterNames();

// Adds a row (a terminal design's parameter, a test's weight) and returns it; every reader,
// writer, flag, study and field that iterates the table sees it from then on. Throws
// std::invalid_argument for a name that is taken, empty, or not [a-z_0-9], or a range that
// does not hold `initial`. Rows are registered before any run starts (not thread-safe).
const Parameter& registerParameter(Parameter p);

// A value as logs and files print it: the shortest text that reads back exactly.
std::string numberText(double v);
// A value as the messages of flags, studies and lessons print it: six significant digits.
std::string messageNumber(double v);

}  // namespace wmr::settings
