#include "core/lesson/evaluate.hpp"

#include <algorithm>
#include <optional>

#include "core/experiment/study/study_metrics.hpp"
#include "core/lesson/lane.hpp"
#include "core/stability/conditions.hpp"

namespace wmr::lesson {

namespace {

using Kind = Condition::Kind;

std::string num(double v) { return study::number(v); }

// "= 12.3 mm, below 10 mm" or "= 12.3 mm, not below 10 mm".
std::string against(double v, const Condition& c, std::string_view unit, bool holds) {
  const std::string u = unit.empty() ? "" : " " + std::string(unit);
  return " = " + num(v) + u + ", " + (holds ? "" : "not ") + std::string(words(c.cmp)) + " " + num(c.bound) + u;
}

// A yes-or-no metric (its label ends "(1 yes, 0 no)", such as at_rest) is said as yes or no,
// with the answer the condition asks for; nullopt when the bound accepts both or neither.
std::optional<std::string> asYesOrNo(const study::MetricInfo& m, double v, const Condition& c) {
  constexpr std::string_view flag = " (1 yes, 0 no)";
  if (!m.label.ends_with(flag) || (v != 0.0 && v != 1.0)) return std::nullopt;
  const bool yesPasses = compare(1.0, c.cmp, c.bound), noPasses = compare(0.0, c.cmp, c.bound);
  if (yesPasses == noPasses) return std::nullopt;
  const std::string_view stem = m.label.substr(0, m.label.size() - flag.size());
  return std::string(stem) + ": " + (v == 1.0 ? "yes" : "no") + " (asked: " + (yesPasses ? "yes" : "no") + ")";
}

Verdict metric(const Condition& c, const LessonState& s) {
  if (s.lastRun.empty()) return {false, "no run yet"};
  if (!c.anyRun && !ranCurrent(s)) return {false, "the settings changed since the last run"};
  std::string why;
  const LaneResult* lane = laneFor(s, c.design, why);
  if (!lane) return {false, why};
  const study::MetricInfo& m = *study::findMetric(c.metric);
  const double v = m.value(lane->metrics);
  const bool holds = compare(v, c.cmp, c.bound);
  // Which design's run, where the run had two or the condition names one.
  const std::string which = s.lastRun.size() > 1 || c.design ? std::string(toString(lane->design)) + " design" : "";
  if (const std::optional<std::string> yesNo = asYesOrNo(m, v, c))
    return {holds, *yesNo + (which.empty() ? "" : ", " + which)};
  return {holds, sentenceName(m) + (which.empty() ? "" : " (" + which + ")") + against(v, c, m.unit, holds)};
}

Verdict param(const Condition& c, const LessonState& s) {
  const double v = study::valueOf(s.current, c.param);
  const bool holds = compare(v, c.cmp, c.bound);
  const study::ParamInfo& pi = study::info(c.param);
  return {holds, std::string(pi.name) + against(v, c, pi.unit, holds)};
}

Verdict stability(const Condition& c, const LessonState& s) {
  const StabilityReport r = checkStability(s.current.scenario.weights, s.current.scenario.gains);
  const bool a = c.which == "17a";
  if (!(a ? r.has17a : r.has17b)) return {false, "(" + c.which + ") cannot be computed: " + r.summary()};
  const ConditionCheck& k = a ? r.c17a : r.c17b;
  const std::string form = a ? "alpha - q11 - r11 alpha^2 = " + num(k.lhs) + " against q22 = " + num(k.rhs)
                             : "beta - q33 - r22 beta^2 = " + num(k.lhs) + " against 0";
  const std::string said = "(" + c.which + ") " + (k.satisfied ? "holds" : "fails") + ": " + form + ", margin " + num(k.margin);
  return {k.satisfied == c.holds, said};
}

std::vector<study::Param> changedParams(const LessonState& s) {
  std::vector<study::Param> out;
  for (const study::ParamInfo& p : study::params())
    if (study::valueOf(s.current, &p) != study::valueOf(s.atStepStart, &p)) out.push_back(&p);
  return out;
}

std::string changedText(const std::vector<study::Param>& ps, const LessonState& s) {
  std::string out;
  for (study::Param p : ps)
    out += (out.empty() ? "" : ", ") + std::string(study::info(p).name) + " " + num(study::valueOf(s.atStepStart, p)) +
           " -> " + num(study::valueOf(s.current, p));
  return out;
}

Verdict unchanged(const Condition& c, const LessonState& s, bool only) {
  std::vector<study::Param> bad;
  for (study::Param p : changedParams(s)) {
    const bool listed = std::find(c.params.begin(), c.params.end(), p) != c.params.end();
    if (listed != only) bad.push_back(p);
  }
  if (bad.empty()) {
    const std::vector<study::Param> ch = changedParams(s);
    return {true, ch.empty() ? "nothing changed since the step's start" : "changed: " + changedText(ch, s)};
  }
  return {false, (only ? "changed outside what the task allows: " : "changed: ") + changedText(bad, s)};
}

Verdict ran(const Condition& c, const LessonState& s) {
  const bool r = ranCurrent(s);
  const std::string why = r ? "a run of the current settings finished"
                            : s.lastRun.empty() ? "no run yet" : "the settings changed since the last run";
  return {r == c.holds, why};
}

Verdict minimal(const Condition& c, const LessonState& s) {
  const Condition& inner = *c.children.at(0);
  const study::ParamInfo& pi = study::info(c.param);
  const double v = study::valueOf(s.current, c.param);
  LessonState at = s;
  recordRun(at, runSettings(s.current, s.compare));
  const Verdict here = evaluate(inner, at);
  const std::string name = std::string(pi.name);
  if (!here.holds) return {false, "at " + name + " = " + num(v) + ": " + here.why};
  study::CellSettings below = s.current;
  if (const auto refused = study::apply(below, c.param, v - c.step))
    return {true, "at " + name + " = " + num(v) + ": " + here.why + "; and " + *refused};
  at.current = below;
  recordRun(at, runSettings(below, s.compare));
  const Verdict less = evaluate(inner, at);
  if (less.holds)
    return {false, "not the smallest: at " + name + " = " + num(v - c.step) + " too, " + less.why};
  return {true, "at " + name + " = " + num(v) + ": " + here.why + "; at " + num(v - c.step) + ": " + less.why};
}

}  // namespace

Verdict evaluate(const Condition& c, const LessonState& s) {
  switch (c.kind) {
    case Kind::All: {
      std::string whys;
      for (const ConditionPtr& k : c.children) {
        const Verdict v = evaluate(*k, s);
        if (!v.holds) return {false, v.why};
        whys += (whys.empty() ? "" : "; ") + v.why;
      }
      return {true, whys};
    }
    case Kind::Any: {
      std::string whys;
      for (const ConditionPtr& k : c.children) {
        const Verdict v = evaluate(*k, s);
        if (v.holds) return {true, v.why};
        whys += (whys.empty() ? "" : "; ") + v.why;
      }
      return {false, "none holds: " + whys};
    }
    case Kind::Not: {
      const Verdict v = evaluate(*c.children.at(0), s);
      return {!v.holds, v.why};
    }
    case Kind::Metric: return metric(c, s);
    case Kind::Param: return param(c, s);
    case Kind::Stability: return stability(c, s);
    case Kind::Unchanged: return unchanged(c, s, false);
    case Kind::ChangedOnly: return unchanged(c, s, true);
    case Kind::Ran: return ran(c, s);
    case Kind::Minimal: return minimal(c, s);
  }
  return {false, "unknown condition"};
}

}  // namespace wmr::lesson
