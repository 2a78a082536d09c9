#pragma once
// Evaluating a lesson's conditions and answers on a LessonState, and applying a step's setup.
// Every verdict says why, in one line a student reads.
#include <string>
#include <vector>

#include "core/lesson/condition.hpp"
#include "core/lesson/lesson.hpp"
#include "core/lesson/state.hpp"

namespace wmr::lesson {

struct Verdict {
  bool holds = false;
  std::string why;  // "e_mm = 12.3 mm, not below 10 mm"
};

// Throws LessonError (no file) for a condition that cannot be evaluated on this state
// (a metric without a design on a run of two lanes, a design the run did not have).
Verdict evaluate(const Condition& c, const LessonState& s);

// Applies a step's setup to `settings`: the catalogue scenario, the design, the duration,
// then params in order. Throws LessonError naming the setup's field for a value study::apply
// refuses.
study::CellSettings applySetup(const Setup& setup, study::CellSettings settings);
// Added: the whole of a step's start on a state: settings (as above), compare, solver and
// real-time iteration; atStepStart = current; the last run kept (it is of other settings
// unless the setup changed nothing).
void applySetup(const Setup& setup, LessonState& s);

// One closed loop of `settings` (both designs when `compare`) with its solver on the study's
// cell runner: unpaced, no wall-clock limit (the iteration limit ends a solve), so
// deterministic. Throws LessonError when the controller refuses the settings.
std::vector<LaneResult> runSettings(const study::CellSettings& settings, bool compare);
// runSettings on s.current, stored as the last run.
void runCurrent(LessonState& s);

// The answer to a question, checked against the last run (of the current settings).
struct AnswerResult {
  bool correct = false;
  std::string why;
};
AnswerResult checkChoice(const Question& q, int choice, const LessonState& s);
AnswerResult checkNumber(const Question& q, double answer, const LessonState& s);
// The value a Number question asks for, on the last run; throws LessonError when there is
// no run or no such lane.
double numberAnswer(const Question& q, const LessonState& s);

}  // namespace wmr::lesson
