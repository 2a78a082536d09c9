#include "core/lesson/condition.hpp"

#include "core/experiment/study/study_param.hpp"

namespace wmr::lesson {

std::string_view toString(Compare c) {
  switch (c) {
    case Compare::Below: return "below";
    case Compare::Above: return "above";
    case Compare::AtMost: return "at_most";
    case Compare::AtLeast: return "at_least";
  }
  return "below";
}

bool compare(double value, Compare c, double bound) {
  switch (c) {
    case Compare::Below: return value < bound;
    case Compare::Above: return value > bound;
    case Compare::AtMost: return value <= bound;
    case Compare::AtLeast: return value >= bound;
  }
  return false;
}

std::string_view words(Compare c) {
  switch (c) {
    case Compare::Below: return "below";
    case Compare::Above: return "above";
    case Compare::AtMost: return "at most";
    case Compare::AtLeast: return "at least";
  }
  return "";
}

namespace {

std::string names(const std::vector<study::Param>& ps) {
  std::string out;
  for (study::Param p : ps) out += (out.empty() ? "" : ", ") + std::string(study::info(p).name);
  return out;
}

std::string joined(const std::vector<ConditionPtr>& cs, const char* sep) {
  std::string out;
  for (const ConditionPtr& c : cs) out += (out.empty() ? "" : sep) + c->describe();
  return out;
}

}  // namespace

std::string Condition::describe() const {
  switch (kind) {
    case Kind::All: return "all of (" + joined(children, "; ") + ")";
    case Kind::Any: return "any of (" + joined(children, "; ") + ")";
    case Kind::Not: return "not (" + children.at(0)->describe() + ")";
    case Kind::Metric:
      return metric + (design ? " (" + std::string(toString(*design)) + ")" : "") + " " + std::string(words(cmp)) + " " +
             study::number(bound) + (anyRun ? " on the last run" : "");
    case Kind::Param: return std::string(study::info(param).name) + " " + std::string(words(cmp)) + " " + study::number(bound);
    case Kind::Stability: return "(" + which + ") " + (holds ? "holds" : "fails");
    case Kind::Unchanged: return names(params) + " unchanged";
    case Kind::ChangedOnly: return "only " + names(params) + " changed";
    case Kind::Ran: return holds ? "a run of the current settings finished" : "no run of the current settings yet";
    case Kind::Minimal:
      return std::string(study::info(param).name) + " is the smallest (in steps of " + study::number(step) +
             ") at which " + children.at(0)->describe();
  }
  return "";
}

bool Condition::needsRun() const {
  if (kind == Kind::Metric || kind == Kind::Ran || kind == Kind::Minimal) return true;
  for (const ConditionPtr& c : children)
    if (c->needsRun()) return true;
  return false;
}

}  // namespace wmr::lesson
