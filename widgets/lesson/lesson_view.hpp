#pragma once
// What the lesson panel shows, as plain data: the app fills it from core's lesson, progress
// and verdicts (app/gui/lesson_dock.*); the panel only draws it and reports clicks.
#include <QString>
#include <QStringList>
#include <optional>

namespace wmr::widgets {

struct LessonView {
  QString lessonTitle;
  int step = 0, steps = 0;  // "step step+1 of steps"
  QString stepTitle;
  QString markdown;         // the step's text, equations already set (sub/superscripts)
  QString folder;           // images in the texts are relative to it
  bool canBack = false, canNext = false;

  // The question: a prediction, given before the run and checked by it.
  bool hasQuestion = false;
  bool numberQuestion = false;
  QString prompt;
  QStringList choices;
  std::optional<int> choice;      // the prediction given
  std::optional<double> number;
  bool answered = false;          // checked on a run: locked
  bool correct = false;
  QString answerWhy;              // why it was right or wrong (empty until checked)
  QString explanation;            // Markdown, shown once answered
  QString answerNote;             // "Now run it (F5)": what to do next

  // The check: a task on the app's own state.
  bool hasCheck = false;
  QString task;                   // Markdown
  bool checking = false;          // a check's closed loops are running
  bool passed = false;
  QString checkWhy;               // the last try's verdict
  QStringList hints;              // shown so far, one more per failed try
  QString success;                // Markdown, shown when passed
  int tries = 0;

  QString error;                  // a setup the app could not apply, in core's words
};

}  // namespace wmr::widgets
