#include "core/lesson/condition_io.hpp"

#include <array>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/experiment/study/study_metrics.hpp"
#include "core/settings/json_reader.hpp"

namespace wmr::lesson {

namespace {

using Reader = JsonObjectReader;
using Kind = Condition::Kind;

constexpr limits::Range kAnyNumber{-1e300, 1e300};

constexpr std::array<const char*, 10> kKinds = {"all",       "any",          "not", "metric", "param",
                                                "stability", "unchanged", "changed_only", "ran", "minimal"};

std::string kindList() {
  std::string out;
  for (const char* k : kKinds) out += (out.empty() ? "" : ", ") + std::string(k);
  return out;
}

std::string mustBe(const char* what, const json::Document& v) {
  return std::string("must be ") + what + ", got " + v.type_name();
}

// Exactly one of below, above, at_most, at_least.
void readBound(Reader& r, const std::string& path, Condition& c) {
  static const std::array<std::pair<const char*, Compare>, 4> ops = {
      {{"below", Compare::Below}, {"above", Compare::Above}, {"at_most", Compare::AtMost}, {"at_least", Compare::AtLeast}}};
  int found = 0;
  for (const auto& [name, op] : ops)
    if (r.optional(name)) {
      c.cmp = op;
      c.bound = r.number(name, 0, true, kAnyNumber);
      ++found;
    }
  if (found != 1)
    throw ScenarioError(path, found == 0 ? "needs a bound: one of below, above, at_most, at_least"
                                         : "has more than one bound: give one of below, above, at_most, at_least");
}

std::vector<study::Param> readParams(const json::Document& v, const std::string& path) {
  if (!v.is_array()) throw ScenarioError(path, mustBe("an array of parameter names", v));
  if (v.empty()) throw ScenarioError(path, "must name at least one parameter");
  std::vector<study::Param> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(readParam(v[i], path + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<ConditionPtr> readList(const json::Document& v, const std::string& path) {
  if (!v.is_array()) throw ScenarioError(path, mustBe("an array of conditions", v));
  if (v.empty()) throw ScenarioError(path, "must hold at least one condition");
  std::vector<ConditionPtr> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(readCondition(v[i], path + "[" + std::to_string(i) + "]"));
  return out;
}

bool hasMinimal(const Condition& c) {
  if (c.kind == Kind::Minimal) return true;
  for (const ConditionPtr& k : c.children)
    if (hasMinimal(*k)) return true;
  return false;
}

}  // namespace

std::optional<TerminalDesign> readDesign(const json::Document& v, const std::string& path) {
  if (!v.is_string()) throw ScenarioError(path, mustBe("a string", v));
  const auto d = parseTerminalDesign(v.get<std::string>());
  if (!d) throw ScenarioError(path, "unknown design '" + v.get<std::string>() + "' (known: " + terminalDesignNames(", ") + ")");
  return d;
}

std::string readMetric(const json::Document& v, const std::string& path) {
  if (!v.is_string()) throw ScenarioError(path, mustBe("a string", v));
  const std::string name = v.get<std::string>();
  if (!study::findMetric(name))
    throw ScenarioError(path, "unknown metric '" + name + "' (known: " + study::metricNames() + ")");
  return name;
}

study::Param readParam(const json::Document& v, const std::string& path) {
  if (!v.is_string()) throw ScenarioError(path, mustBe("a string", v));
  const auto p = study::findParam(v.get<std::string>());
  if (!p)
    throw ScenarioError(path, "unknown parameter '" + v.get<std::string>() + "' (known: " + study::paramNames() + ")");
  return *p;
}

ConditionPtr readCondition(const json::Document& v, const std::string& path) {
  if (!v.is_object()) throw ScenarioError(path, mustBe("an object (a condition)", v));
  std::vector<std::string> named;
  for (const char* k : kKinds)
    if (v.contains(k)) named.push_back(k);
  if (named.empty()) throw ScenarioError(path, "names no condition (one of: " + kindList() + ")");
  if (named.size() > 1)
    throw ScenarioError(path, "names two conditions, '" + named[0] + "' and '" + named[1] +
                                  "' (one per object; put them in \"all\")");
  auto c = std::make_shared<Condition>();
  Reader r(v, path);
  const std::string& k = named[0];
  const std::string field = r.field(k);
  if (k == "all" || k == "any") {
    c->kind = k == "all" ? Kind::All : Kind::Any;
    c->children = readList(r.required(k), field);
  } else if (k == "not") {
    c->kind = Kind::Not;
    c->children = {readCondition(r.required(k), field)};
  } else if (k == "metric") {
    c->kind = Kind::Metric;
    c->metric = readMetric(r.required(k), field);
    if (const json::Document* d = r.optional("design")) c->design = readDesign(*d, r.field("design"));
    c->anyRun = r.boolean("any_run", false);
    readBound(r, path, *c);
  } else if (k == "param") {
    c->kind = Kind::Param;
    c->param = readParam(r.required(k), field);
    readBound(r, path, *c);
  } else if (k == "stability") {
    c->kind = Kind::Stability;
    c->which = r.string(k, "", true);
    if (c->which != "17a" && c->which != "17b")
      throw ScenarioError(field, "unknown condition '" + c->which + "' (known: 17a, 17b)");
    c->holds = r.boolean("holds", true);
  } else if (k == "unchanged" || k == "changed_only") {
    c->kind = k == "unchanged" ? Kind::Unchanged : Kind::ChangedOnly;
    c->params = readParams(r.required(k), field);
  } else if (k == "ran") {
    c->kind = Kind::Ran;
    c->holds = r.boolean(k, true);
  } else {
    c->kind = Kind::Minimal;
    Reader m(r.required(k), field);
    c->param = readParam(m.required("param"), m.field("param"));
    c->step = m.number("step", 1, false, limits::Range{0.0, 1e6, true});
    if (study::info(c->param).integer && c->step != std::floor(c->step))
      throw ScenarioError(m.field("step"), "must be a whole number: " + std::string(study::info(c->param).name) +
                                               " takes whole values");
    ConditionPtr holds = readCondition(m.required("holds"), m.field("holds"));
    if (!holds->needsRun())
      throw ScenarioError(m.field("holds"), "must be a condition on a run (a metric or ran): it is evaluated on "
                                            "the closed loops that minimal runs");
    if (hasMinimal(*holds)) throw ScenarioError(m.field("holds"), "must not hold another minimal");
    c->children = {holds};
    m.finish();
  }
  r.finish();
  return c;
}

}  // namespace wmr::lesson
