#include "core/lesson/lesson_io.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "core/lesson/condition_io.hpp"
#include "core/lesson/lesson_files.hpp"
#include "core/settings/solver_settings.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/settings/json_reader.hpp"

namespace wmr::lesson {

namespace fs = std::filesystem;

namespace {

using Reader = JsonObjectReader;
constexpr std::size_t kMaxSteps = 50;

std::string index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string mustBe(const char* what, const json::Document& v) {
  return std::string("must be ") + what + ", got " + v.type_name();
}

// An id is a file and URL friendly word: lower case letters, digits, '-' and '_'.
void checkId(const std::string& id, const std::string& field) {
  if (id.empty()) throw ScenarioError(field, "must not be empty");
  for (char ch : id)
    if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '-' || ch == '_'))
      throw ScenarioError(field, "'" + id + "' may hold only a-z, 0-9, '-' and '_'");
}

std::string text(Reader& r, const std::string& key, bool required) {
  const std::string s = r.string(key, "", required);
  if (required && s.empty()) throw ScenarioError(r.field(key), "must not be empty");
  return s;
}

std::vector<std::string> strings(const json::Document& v, const std::string& path) {
  if (!v.is_array()) throw ScenarioError(path, mustBe("an array of strings", v));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string()) throw ScenarioError(index(path, i), mustBe("a string", v[i]));
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

Setup readSetup(const json::Document& v, const std::string& path) {
  Reader r(v, path);
  Setup s;
  if (const json::Document* m = r.optional("scenario")) {
    if (!m->is_string()) throw ScenarioError(r.field("scenario"), mustBe("a string", *m));
    s.scenario = m->get<std::string>();
    if (!findScenario(*s.scenario)) {
      std::string names;
      for (const Scenario& c : paperScenarios()) names += (names.empty() ? "" : ", ") + c.name;
      throw ScenarioError(r.field("scenario"), "no catalogue scenario '" + *s.scenario + "' (catalogue: " + names + ")");
    }
  }
  if (const json::Document* m = r.optional("design")) s.design = readDesign(*m, r.field("design"));
  s.compare = r.boolean("compare", false);
  if (s.compare && s.design)
    throw ScenarioError(r.field("design"), "a compare step runs both equality and region; leave design out");
  if (const json::Document* m = r.optional("params")) {
    if (!m->is_object()) throw ScenarioError(r.field("params"), mustBe("an object of parameter: value", *m));
    std::vector<std::pair<study::Param, double>> given;
    for (const auto& [name, value] : m->items()) {
      const std::string f = r.field("params") + "." + name;
      const study::Param p = readParam(json::Document(name), f);
      given.emplace_back(p, Reader::checkNumber(value, f, limits::Range{-1e300, 1e300}));
    }
    // JSON objects have no order: the table's order (study_param.hpp) is the one applied.
    std::sort(given.begin(), given.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    s.params = std::move(given);
  }
  if (const json::Document* m = r.optional("solver")) {
    if (!m->is_string()) throw ScenarioError(r.field("solver"), mustBe("a string", *m));
    const std::string name = m->get<std::string>();
    s.solver = solverKind(name);
    if (!s.solver) throw ScenarioError(r.field("solver"), "unknown solver '" + name + "' (known: riccati, ipopt)");
  }
  if (const json::Document* m = r.optional("real_time_iteration")) {
    if (!m->is_boolean()) throw ScenarioError(r.field("real_time_iteration"), mustBe("true or false", *m));
    s.realTimeIteration = m->get<bool>();
    if (*s.realTimeIteration && s.solver == SolverKind::Ipopt)
      throw ScenarioError(r.field("real_time_iteration"), "the real-time iteration is the riccati solver's, not ipopt's");
  }
  if (r.optional("duration")) s.duration = r.number("duration", 0, true, limits::kDuration);
  if (const json::Document* m = r.optional("highlight")) {
    s.highlight = strings(*m, r.field("highlight"));
    const auto& ids = highlightIds();
    for (std::size_t i = 0; i < s.highlight.size(); ++i)
      if (std::find(ids.begin(), ids.end(), s.highlight[i]) == ids.end()) {
        std::string known;
        for (const std::string& id : ids) known += (known.empty() ? "" : ", ") + id;
        throw ScenarioError(index(r.field("highlight"), i), "unknown id '" + s.highlight[i] + "' (known: " + known + ")");
      }
  }
  r.finish();
  return s;
}

Question readQuestion(const json::Document& v, const std::string& path) {
  Reader r(v, path);
  Question q;
  q.prompt = text(r, "prompt", true);
  q.explanation = text(r, "explanation", true);
  const json::Document* choices = r.optional("choices");
  const json::Document* number = r.optional("number");
  if (!choices == !number) throw ScenarioError(path, "needs exactly one of choices and number");
  if (choices) {
    q.kind = Question::Kind::Choice;
    const std::string f = r.field("choices");
    if (!choices->is_array()) throw ScenarioError(f, mustBe("an array of choices", *choices));
    if (choices->size() < 2) throw ScenarioError(f, "needs at least two choices");
    for (std::size_t i = 0; i < choices->size(); ++i) {
      Reader c((*choices)[i], index(f, i));
      Choice ch;
      ch.text = text(c, "text", true);
      ch.correctIf = readCondition(c.required("correct_if"), c.field("correct_if"));
      c.finish();
      q.choices.push_back(std::move(ch));
    }
  } else {
    q.kind = Question::Kind::Number;
    Reader n(*number, r.field("number"));
    q.metric = readMetric(n.required("metric"), n.field("metric"));
    if (const json::Document* d = n.optional("design")) q.design = readDesign(*d, n.field("design"));
    q.tolerance = n.number("tolerance", 0, true, limits::Range{0.0, 1e300});
    n.finish();
  }
  r.finish();
  return q;
}

Check readCheck(const json::Document& v, const std::string& path) {
  Reader r(v, path);
  Check c;
  c.task = text(r, "task", true);
  c.passWhen = readCondition(r.required("pass_when"), r.field("pass_when"));
  if (const json::Document* h = r.optional("hints")) c.hints = strings(*h, r.field("hints"));
  c.success = text(r, "success", true);
  r.finish();
  return c;
}

void checkImages(const fs::path& folder, const std::string& markdown, const std::string& field, Lesson& l) {
  for (const std::string& name : imageReferences(markdown)) {
    try {
      const fs::path p = lessonFile(folder, name);
      readLessonFile(p, kMaxImageBytes);
      l.images.push_back(p);
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(field, std::string("image: ") + e.what());
    }
  }
}

Step readStep(const json::Document& v, const std::string& path, const fs::path& folder, Lesson& l) {
  Reader r(v, path);
  Step s;
  s.id = text(r, "id", true);
  checkId(s.id, r.field("id"));
  s.title = text(r, "title", true);
  const std::string file = text(r, "text", true);
  try {
    s.textFile = lessonFile(folder, file);
    s.text = readLessonFile(s.textFile, kMaxTextBytes);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(r.field("text"), e.what());
  }
  checkImages(folder, s.text, r.field("text"), l);
  if (const json::Document* m = r.optional("setup")) s.setup = readSetup(*m, r.field("setup"));
  if (const json::Document* m = r.optional("question")) {
    s.question = readQuestion(*m, r.field("question"));
    checkImages(folder, s.question->explanation, r.field("question") + ".explanation", l);
  }
  if (const json::Document* m = r.optional("check")) s.check = readCheck(*m, r.field("check"));
  r.finish();
  return s;
}

Lesson readManifest(const json::Document& doc, const fs::path& folder) {
  Lesson l;
  l.folder = folder;
  Reader r(doc, "");
  const std::string format = r.string("format", "", true);
  if (format != kFormat) throw ScenarioError("format", "expected \"" + std::string(kFormat) + "\", got \"" + format + "\"");
  l.id = text(r, "id", true);
  checkId(l.id, "id");
  l.title = text(r, "title", true);
  l.summary = text(r, "summary", true);
  const json::Document& steps = r.required("steps");
  if (!steps.is_array()) throw ScenarioError("steps", mustBe("an array of steps", steps));
  if (steps.empty() || steps.size() > kMaxSteps)
    throw ScenarioError("steps", "must hold 1 to " + std::to_string(kMaxSteps) + " steps, not " + std::to_string(steps.size()));
  std::set<std::string> ids;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    l.steps.push_back(readStep(steps[i], index("steps", i), folder, l));
    if (!ids.insert(l.steps.back().id).second)
      throw ScenarioError(index("steps", i) + ".id", "'" + l.steps.back().id + "' is the id of an earlier step");
  }
  // A lesson starts from settings of its own, not from whatever the app had.
  if (!l.steps.front().setup.scenario)
    throw ScenarioError("steps[0].setup.scenario", "missing: the first step names the catalogue scenario the lesson starts from");
  r.finish();
  return l;
}

}  // namespace

Lesson loadLesson(const fs::path& dir) {
  const fs::path manifest = dir / "lesson.json";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw LessonError(dir.string(), "", "no such lesson folder");
  if (!fs::exists(manifest, ec)) throw LessonError(manifest.string(), "", "missing: a lesson folder holds lesson.json");
  try {
    const std::string text = readLessonFile(lessonFile(dir, "lesson.json"), kMaxManifestBytes);
    return readManifest(json::parse(text), dir);
  } catch (const std::invalid_argument& e) {
    throw LessonError(manifest.string(), "", e.what());
  } catch (const json::ParseError& e) {
    throw LessonError(manifest.string(), e.path, e.reason);
  } catch (const ScenarioError& e) {
    throw LessonError(manifest.string(), e.field == "(document)" ? "" : e.field, e.reason);
  }
}

std::vector<fs::path> lessonFolders(const fs::path& root) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return out;
  for (const fs::directory_entry& e : fs::directory_iterator(root, ec))
    if (e.is_directory(ec) && fs::exists(e.path() / "lesson.json", ec)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace wmr::lesson
