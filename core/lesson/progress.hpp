#pragma once
// A student's progress through a lesson: which step, the answers given, the checks passed;
// saved as JSON (read back strictly, against the lesson it belongs to) and exported as a
// Markdown report.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/lesson/lesson.hpp"

namespace wmr::lesson {

struct StepProgress {
  std::optional<int> choice;
  std::optional<double> number;
  bool answered = false, correct = false, checkPassed = false;
  int tries = 0;
};

struct Progress {
  std::string lessonId;
  int step = 0;
  std::vector<StepProgress> steps;
};

// A fresh progress for `l`: step 0, one StepProgress per step.
Progress startProgress(const Lesson& l);
std::string toJson(const Progress& p);
// Strict: an unknown member, a wrong type, another lesson's id, a step count that is not
// the lesson's or a choice out of range throws LessonError (field and reason; no file).
Progress progressFromJson(std::string_view text, const Lesson& l);
// The export: the lesson, the student, and per step the answer, whether it was right, the
// check and the tries.
std::string reportMarkdown(const Lesson& l, const Progress& p, std::string_view student);

}  // namespace wmr::lesson
