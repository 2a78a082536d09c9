#include "core/lesson/progress.hpp"

#include <nlohmann/json.hpp>

#include "core/settings/json_reader.hpp"
#include "core/util/json_io.hpp"

namespace wmr::lesson {

namespace {

constexpr const char* kProgressFormat = "wmr-nmpc-lesson-progress/1";
using Reader = JsonObjectReader;

StepProgress readStep(const json::Document& v, const std::string& path, const Step& step) {
  Reader r(v, path);
  StepProgress p;
  if (r.optional("choice")) {
    const int n = step.question && step.question->kind == Question::Kind::Choice ? int(step.question->choices.size()) : 0;
    if (n == 0) throw ScenarioError(r.field("choice"), "step '" + step.id + "' has no multiple-choice question");
    p.choice = int(r.number("choice", 0, true, limits::Range{0, double(n - 1)}, true));
  }
  if (r.optional("number")) {
    if (!step.question || step.question->kind != Question::Kind::Number)
      throw ScenarioError(r.field("number"), "step '" + step.id + "' has no number question");
    p.number = r.number("number", 0, true, limits::Range{-1e300, 1e300});
  }
  p.answered = r.boolean("answered", false);
  p.correct = r.boolean("correct", false);
  p.checkPassed = r.boolean("check_passed", false);
  if (p.checkPassed && !step.check) throw ScenarioError(r.field("check_passed"), "step '" + step.id + "' has no check");
  p.tries = int(r.number("tries", 0, false, limits::Range{0, 1e9}, true));
  r.finish();
  return p;
}

}  // namespace

Progress startProgress(const Lesson& l) {
  Progress p;
  p.lessonId = l.id;
  p.steps.resize(l.steps.size());
  return p;
}

std::string toJson(const Progress& p) {
  json::Ordered steps = json::Ordered::array();
  for (const StepProgress& s : p.steps) {
    json::Ordered o = json::Ordered::object();
    if (s.choice) o["choice"] = *s.choice;
    if (s.number) o["number"] = *s.number;
    o["answered"] = s.answered;
    o["correct"] = s.correct;
    o["check_passed"] = s.checkPassed;
    o["tries"] = s.tries;
    steps.push_back(std::move(o));
  }
  return json::write(json::Ordered{{"format", kProgressFormat}, {"lesson", p.lessonId}, {"step", p.step}, {"steps", steps}}) + "\n";
}

Progress progressFromJson(std::string_view text, const Lesson& l) {
  try {
    const json::Document doc = json::parse(std::string(text));
    Reader r(doc, "");
    const std::string format = r.string("format", "", true);
    if (format != kProgressFormat)
      throw ScenarioError("format", "expected \"" + std::string(kProgressFormat) + "\", got \"" + format + "\"");
    Progress p;
    p.lessonId = r.string("lesson", "", true);
    if (p.lessonId != l.id) throw ScenarioError("lesson", "is '" + p.lessonId + "', not this lesson's '" + l.id + "'");
    p.step = int(r.number("step", 0, true, limits::Range{0, double(l.steps.size() - 1)}, true));
    const json::Document& steps = r.required("steps");
    if (!steps.is_array()) throw ScenarioError("steps", std::string("must be an array, got ") + steps.type_name());
    if (steps.size() != l.steps.size())
      throw ScenarioError("steps", "has " + std::to_string(steps.size()) + " entries; the lesson has " +
                                       std::to_string(l.steps.size()) + " steps");
    for (std::size_t i = 0; i < steps.size(); ++i)
      p.steps.push_back(readStep(steps[i], "steps[" + std::to_string(i) + "]", l.steps[i]));
    r.finish();
    return p;
  } catch (const json::ParseError& e) {
    throw LessonError("", e.path, e.reason);
  } catch (const ScenarioError& e) {
    throw LessonError("", e.field == "(document)" ? "" : e.field, e.reason);
  }
}

namespace {

std::string answerText(const Step& step, const StepProgress& p) {
  if (!step.question) return "";
  const Question& q = *step.question;
  std::string a = "- Question: " + q.prompt + "\n";
  if (!p.answered) return a + "- Answer: not answered\n";
  if (q.kind == Question::Kind::Choice && p.choice)
    a += "- Answer: " + q.choices[std::size_t(*p.choice)].text;
  else if (p.number)
    a += "- Answer: " + study::number(*p.number);
  return a + (p.correct ? " (right)\n" : " (wrong)\n");
}

}  // namespace

std::string reportMarkdown(const Lesson& l, const Progress& p, std::string_view student) {
  std::string out = "# " + l.title + "\n\n";
  out += "Student: " + (student.empty() ? std::string("(not given)") : std::string(student)) + "  \n";
  out += "Lesson: " + l.id + ", step " + std::to_string(p.step + 1) + " of " + std::to_string(l.steps.size()) + "\n";
  int answered = 0, right = 0, checks = 0, passed = 0;
  for (std::size_t i = 0; i < l.steps.size() && i < p.steps.size(); ++i) {
    const Step& s = l.steps[i];
    const StepProgress& sp = p.steps[i];
    out += "\n## " + std::to_string(i + 1) + ". " + s.title + "\n\n";
    out += answerText(s, sp);
    if (s.question) {
      answered += sp.answered;
      right += sp.answered && sp.correct;
    }
    if (s.check) {
      ++checks;
      passed += sp.checkPassed;
      out += "- Task: " + s.check->task + "\n- Check: " + (sp.checkPassed ? "passed" : "not passed") + " after " +
             std::to_string(sp.tries) + (sp.tries == 1 ? " try\n" : " tries\n");
    }
    if (!s.question && !s.check) out += "- Read\n";
  }
  out += "\n## Summary\n\n" + std::to_string(right) + " of " + std::to_string(answered) + " answers right, " +
         std::to_string(passed) + " of " + std::to_string(checks) + " checks passed.\n";
  return out;
}

}  // namespace wmr::lesson
