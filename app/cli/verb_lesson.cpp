// `lesson check DIR...` and `lesson list [ROOT]`: an instructor's lesson validated before a
// student opens it (docs/lessons-format.md), and the installed lessons listed.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "app/cli/lesson_paths.hpp"
#include "app/cli/verbs.hpp"
#include "app/common/command_line.hpp"
#include "app/common/exit_codes.hpp"
#include "core/lesson/evaluate.hpp"
#include "core/lesson/lesson_io.hpp"

namespace wmr::cli {

namespace fs = std::filesystem;

namespace {

struct LessonArgs {
  std::string action;
  std::vector<std::string> paths;
};

std::string laneText(const lesson::LessonState& s) {
  std::string out;
  for (const lesson::LaneResult& l : s.lastRun)
    out += (out.empty() ? "" : ", ") + std::string(toString(l.design)) + " e_mm = " +
           study::number(l.metrics.run.finalPositionError * 1000.0) + " mm (" + key(l.metrics.verdict) + ", " +
           std::to_string(l.metrics.run.failures) + " failed solves)";
  return out;
}

// A lesson error of a step's part, with the manifest's name and the step's path.
lesson::LessonError stepError(const lesson::Lesson& l, std::size_t i, const std::string& part,
                              const lesson::LessonError& e) {
  std::string field = "steps[" + std::to_string(i) + "]";
  if (!part.empty()) field += "." + part;
  if (!e.field.empty()) field += "." + e.field;
  return lesson::LessonError((l.folder / "lesson.json").string(), field, e.reason);
}

void checkStep(const lesson::Lesson& l, std::size_t i, lesson::LessonState& s) {
  const lesson::Step& step = l.steps[i];
  std::cout << "step " << i + 1 << " '" << step.id << "': " << step.title << "\n";
  try {
    lesson::applySetup(step.setup, s);
  } catch (const lesson::LessonError& e) {
    throw stepError(l, i, "", e);
  }
  const bool run = step.question || (step.check && step.check->passWhen->needsRun());
  if (run) {
    try {
      lesson::runCurrent(s);
    } catch (const lesson::LessonError& e) {
      throw stepError(l, i, "setup", e);
    }
    std::cout << "  run: " << laneText(s) << "\n";
  }
  if (step.question) {
    const lesson::Question& q = *step.question;
    if (q.kind == lesson::Question::Kind::Choice) {
      int right = 0;
      for (std::size_t k = 0; k < q.choices.size(); ++k) {
        lesson::Verdict v;
        try {
          v = lesson::evaluate(*q.choices[k].correctIf, s);
        } catch (const lesson::LessonError& e) {
          throw stepError(l, i, "question.choices[" + std::to_string(k) + "].correct_if", e);
        }
        right += v.holds;
        std::cout << "  choice " << k + 1 << ": " << (v.holds ? "right" : "wrong") << " (" << v.why << ")\n";
      }
      if (right != 1)
        throw lesson::LessonError((l.folder / "lesson.json").string(),
                                  "steps[" + std::to_string(i) + "].question.choices",
                                  std::to_string(right) + " choices are right on the step's own run; exactly one must be");
    } else {
      try {
        std::cout << "  answer: " << q.metric << " = " << study::number(lesson::numberAnswer(q, s)) << " (tolerance "
                  << study::number(q.tolerance) << ")\n";
      } catch (const lesson::LessonError& e) {
        throw stepError(l, i, "question.number", e);
      }
    }
  }
  if (step.check) {
    lesson::Verdict v;
    try {
      v = lesson::evaluate(*step.check->passWhen, s);
    } catch (const lesson::LessonError& e) {
      throw stepError(l, i, "check.pass_when", e);
    }
    std::cout << "  check: " << (v.holds ? "passes" : "not passed (the student's task)") << " on the step's setup: "
              << v.why << "\n";
  }
}

int check(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw UsageError("lesson check takes one or more lesson folders");
  int code = exitcode::kOk;
  for (const std::string& dir : dirs) {
    try {
      const lesson::Lesson l = lesson::loadLesson(dir);
      std::cout << "lesson '" << l.id << "': " << l.title << " (" << l.steps.size() << " steps, " << l.images.size()
                << " images, every file inside " << dir << ")\n";
      lesson::LessonState s;
      for (std::size_t i = 0; i < l.steps.size(); ++i) checkStep(l, i, s);
      std::cout << "lesson '" << l.id << "': well formed\n";
    } catch (const lesson::LessonError& e) {
      std::cerr << "wmr-nmpc-cli lesson: " << e.what() << "\n";
      code = exitcode::kDataError;
    }
  }
  return code;
}

int list(const std::vector<std::string>& roots) {
  if (roots.size() > 1) throw UsageError("lesson list takes at most one folder");
  const std::string root = roots.empty() ? lessonRoot() : roots.front();
  int code = exitcode::kOk;
  const auto folders = lesson::lessonFolders(root);
  if (folders.empty()) std::cout << "no lessons in " << root << "\n";
  for (const fs::path& f : folders) {
    try {
      const lesson::Lesson l = lesson::loadLesson(f);
      std::cout << f.filename().string() << "  " << l.title << " (" << l.steps.size() << " steps)\n";
    } catch (const lesson::LessonError& e) {
      std::cerr << "wmr-nmpc-cli lesson: " << e.what() << "\n";
      code = exitcode::kDataError;
    }
  }
  return code;
}

}  // namespace

VerbAction defineLesson(CLI::App& verb) {
  auto a = std::make_shared<LessonArgs>();
  verb.add_option("action", a->action, "check: validate each lesson folder; list: the lessons under a folder")
      ->required()
      ->type_name("check|list");
  verb.add_option("paths", a->paths,
                  "check: one or more lesson folders (DIR/lesson.json); list: the folder of lessons (default: the "
                  "installed ones)")
      ->type_name("DIR...");
  verb.footer("check loads each lesson, applies every step's setup, runs the step's settings as a closed loop "
              "(deterministic: the iteration limit ends a solve), evaluates every choice and every check on that "
              "run and prints each result and why. Exit 0 when every lesson is well formed (a check that the "
              "step's own setup does not pass is the student's task), 65 with FILE: FIELD: reason otherwise.");
  return [a] {
    if (a->action == "check") return check(a->paths);
    if (a->action == "list") return list(a->paths);
    throw UsageError("unknown action '" + a->action + "' (check or list)");
  };
}

}  // namespace wmr::cli
