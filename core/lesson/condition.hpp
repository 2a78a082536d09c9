#pragma once
// A lesson's condition on the app's own state: a small tree of typed nodes that core
// evaluates (evaluate.hpp), never a text match. docs/lessons-format.md lists every node.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/experiment/study/study_param.hpp"
#include "core/problem/terminal_design.hpp"

namespace wmr::lesson {

// How a number is compared with a bound.
enum class Compare { Below, Above, AtMost, AtLeast };
std::string_view toString(Compare c);  // "below", "above", "at_most", "at_least"
std::string_view words(Compare c);     // as a sentence says it: "below", "at most", ...
bool compare(double value, Compare c, double bound);

struct Condition {
  enum class Kind {
    All, Any, Not,   // children
    Metric,          // a study metric of the last run
    Param,           // a setting of the current settings
    Stability,       // (17a) or (17b) on the current Q, R, alpha, beta
    Unchanged,       // params equal to their values at the step's start
    ChangedOnly,     // every other param equal to its value at the step's start
    Ran,             // a run with the current settings finished (or, with ran = false, not)
    Minimal,         // child holds at param and not at param - step (closed loops run by core)
  };
  Kind kind = Kind::All;
  std::vector<std::shared_ptr<const Condition>> children;  // All, Any; Not and Minimal: one

  // Metric
  std::string metric;                    // a name of study::metrics()
  std::optional<TerminalDesign> design;  // the lane, in a compare run
  bool anyRun = false;                   // also on a run of other settings than the current
  // Metric and Param
  Compare cmp = Compare::Below;
  double bound = 0.0;
  // Param, Minimal
  study::Param param = study::param("N");
  double step = 1.0;  // Minimal
  // Stability: "17a" or "17b"; Stability and Ran: what is asked for
  std::string which;
  bool holds = true;
  // Unchanged, ChangedOnly
  std::vector<study::Param> params;

  // One line that says what the condition asks, for the CLI and the report
  // ("e_mm (region) below 10", "all of: ...").
  std::string describe() const;
  // Whether it needs a finished run (a metric, ran, or a minimal node, anywhere in the tree).
  bool needsRun() const;
};

using ConditionPtr = std::shared_ptr<const Condition>;

}  // namespace wmr::lesson
