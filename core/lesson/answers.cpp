#include <cmath>

#include "core/experiment/study/study_metrics.hpp"
#include "core/lesson/evaluate.hpp"
#include "core/lesson/lane.hpp"

namespace wmr::lesson {

namespace {

constexpr const char* kNoRun = "no run of the current settings yet: run the step, and the run checks the answer";

}  // namespace

AnswerResult checkChoice(const Question& q, int choice, const LessonState& s) {
  if (q.kind != Question::Kind::Choice) return {false, "this question asks for a number"};
  if (choice < 0 || choice >= int(q.choices.size()))
    return {false, "no choice " + std::to_string(choice + 1) + " (there are " + std::to_string(q.choices.size()) + ")"};
  if (!ranCurrent(s)) return {false, kNoRun};
  const Verdict v = evaluate(*q.choices[std::size_t(choice)].correctIf, s);
  return {v.holds, v.why};
}

double numberAnswer(const Question& q, const LessonState& s) {
  if (q.kind != Question::Kind::Number) throw LessonError("", "question", "asks for a choice, not a number");
  if (!ranCurrent(s)) throw LessonError("", "", kNoRun);
  std::string why;
  const LaneResult* lane = laneFor(s, q.design, why);
  if (!lane) throw LessonError("", "question.number.design", why);
  return study::findMetric(q.metric)->value(lane->metrics);
}

AnswerResult checkNumber(const Question& q, double answer, const LessonState& s) {
  if (q.kind != Question::Kind::Number) return {false, "this question asks for a choice"};
  if (!ranCurrent(s)) return {false, kNoRun};
  const double v = numberAnswer(q, s);
  const study::MetricInfo& m = *study::findMetric(q.metric);
  const std::string u = m.unit.empty() ? "" : " " + std::string(m.unit);
  const double off = std::abs(answer - v);
  const bool right = std::isfinite(answer) && off <= q.tolerance;
  return {right, "the run gave " + sentenceName(m) + " = " + study::number(v) + u + "; " + study::number(answer) +
                     (right ? " is within " : " is off by " + study::number(off) + u + ", more than ") +
                     study::number(q.tolerance) + u};
}

}  // namespace wmr::lesson
