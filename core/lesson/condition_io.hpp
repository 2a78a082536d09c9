#pragma once
// Reading a condition's JSON (docs/lessons-format.md, "Conditions"). Errors are
// ScenarioError (field path and reason, from the scenario reader this shares), which
// lesson_io.cpp gives the file's name.
#include <string>

#include "core/lesson/condition.hpp"
#include "core/util/json_io.hpp"

namespace wmr::lesson {

ConditionPtr readCondition(const json::Document& v, const std::string& path);
std::optional<TerminalDesign> readDesign(const json::Document& v, const std::string& path);
// A study metric by name, refused with the known names otherwise.
std::string readMetric(const json::Document& v, const std::string& path);
study::Param readParam(const json::Document& v, const std::string& path);

}  // namespace wmr::lesson
