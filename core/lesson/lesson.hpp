#pragma once
// A guided lesson as data: steps with a Markdown text, a setup the app applies, an optional
// question (a prediction that the run checks) and an optional check (a task on the app's own
// state). Read from a folder by lesson_io.hpp; docs/lessons-format.md is the format.
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/control/solver_options.hpp"
#include "core/experiment/study/study_param.hpp"
#include "core/lesson/condition.hpp"
#include "core/problem/terminal_design.hpp"

namespace wmr::lesson {

// A lesson that cannot be read or applied. what() is "FILE: FIELD: reason" (the parts that
// are known), e.g. "/x/lesson.json: steps[2].check.pass_when.metric: unknown metric 'e_m'".
struct LessonError : std::runtime_error {
  LessonError(std::string file, std::string field, std::string reason);
  std::string file, field, reason;
};

// The ids a step may highlight (what the step talks about), in the app's words.
const std::vector<std::string>& highlightIds();

struct Setup {                                 // what a step applies before the student acts
  std::optional<std::string> scenario;         // a catalogue name (core/scenario/catalogue.hpp)
  std::optional<TerminalDesign> design;        // "equality" | "region" | "none"
  bool compare = false;                        // run the equality and region designs side by side
  std::vector<std::pair<study::Param, double>> params;  // applied in order with study::apply
  std::optional<SolverKind> solver;
  std::optional<bool> realTimeIteration;
  std::optional<double> duration;              // s
  std::vector<std::string> highlight;          // ids of highlightIds()
};

struct Choice {
  std::string text;
  std::shared_ptr<const Condition> correctIf;  // on the run after answering
};

struct Question {
  enum class Kind { Choice, Number } kind = Kind::Choice;
  std::string prompt;
  std::vector<Choice> choices;                 // Kind::Choice: exactly one is correct on a given run
  std::string metric;                          // Kind::Number: a study metric of the run
  std::optional<TerminalDesign> design;        // which lane's metric, in a compare run
  double tolerance = 0;                        // |answer - value| <= tolerance is right
  std::string explanation;                     // Markdown shown once the run checked the answer
};

struct Check {
  std::string task;                            // Markdown: what to achieve
  std::shared_ptr<const Condition> passWhen;
  std::vector<std::string> hints;              // shown one more after each failed try
  std::string success;                         // Markdown shown when passed
};

struct Step {
  std::string id, title;
  std::string text;                            // Markdown, read from the step's file
  std::filesystem::path textFile;              // that file, inside the lesson's folder
  Setup setup;
  std::optional<Question> question;
  std::optional<Check> check;
};

struct Lesson {
  std::string id, title, summary;
  std::filesystem::path folder;                // images in texts are relative to it
  std::vector<Step> steps;
  std::vector<std::filesystem::path> images;   // every image the texts reference, checked to exist
};

}  // namespace wmr::lesson
