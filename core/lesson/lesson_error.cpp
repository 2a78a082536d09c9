#include "core/lesson/lesson.hpp"

namespace wmr::lesson {

namespace {

std::string message(const std::string& file, const std::string& field, const std::string& reason) {
  std::string m;
  if (!file.empty()) m += file + ": ";
  if (!field.empty()) m += field + ": ";
  return m + reason;
}

}  // namespace

LessonError::LessonError(std::string file_, std::string field_, std::string reason_)
    : std::runtime_error(message(file_, field_, reason_)),
      file(std::move(file_)),
      field(std::move(field_)),
      reason(std::move(reason_)) {}

const std::vector<std::string>& highlightIds() {
  static const std::vector<std::string> ids = {"map",        "errors",  "controls", "compute",
                                               "stability",  "controller", "experiment", "study",
                                               "metrics",    "robot",   "drive"};
  return ids;
}

}  // namespace wmr::lesson
