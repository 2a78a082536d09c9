#pragma once
// The lesson dock: a guided lesson (core/lesson) in the main window. It opens a lesson folder,
// applies each step's setup through the panels (so they show it), highlights what the step
// talks about, keeps the LessonState that core judges (the panels' settings, those at the
// step's start, the last finished run's metrics), judges a prediction on the run after it,
// evaluates a check when asked (off the GUI thread: a `minimal` check runs closed loops),
// saves the student's progress at every change and exports it as a report. The panel
// (widgets/lesson) only shows what this puts in its LessonView.
#include <QDockWidget>
#include <QList>
#include <QMap>
#include <QPointer>
#include <optional>

#include "core/lesson/evaluate.hpp"
#include "core/lesson/lesson.hpp"
#include "core/lesson/progress.hpp"
#include "core/lesson/state.hpp"
#include "widgets/lesson/lesson_view.hpp"

class QMenu;

namespace wmr::widgets {
class HighlightFrame;
class LessonPanel;
}  // namespace wmr::widgets

namespace wmr::gui {

class MainWindow;

class LessonDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit LessonDock(MainWindow* window);
  ~LessonDock() override;

  // Lessons: the shipped ones, "Open lesson folder…", restart, close.
  QMenu* menu() const { return menu_; }
  widgets::LessonPanel* panel() const { return panel_; }

  // Opens the lesson in `dir` at the step its saved progress left (the first on a first
  // visit). Empty when opened; otherwise core's "FILE: FIELD: reason", and the app (a lesson
  // already open included) is as it was.
  QString openLesson(const QString& dir);
  bool hasLesson() const { return lesson_.has_value(); }
  const lesson::Lesson& lesson() const { return *lesson_; }
  const lesson::Progress& progress() const { return progress_; }
  const lesson::LessonState& state() const { return state_; }
  // The step's setup was applied when it returns, unless a run had to end first: then once
  // the run has ended (stepEntered() says so either way).
  void goToStep(int step);
  void next() { goToStep(progress_.step + 1); }
  void back() { goToStep(progress_.step - 1); }
  void restart();
  void closeLesson();
  // The prediction, given before the run; the next finished run judges it.
  void answerChoice(int choice);
  void answerNumber(double value);
  // Evaluates the step's check on the app's state; checkFinished() when the verdict is in.
  void check();
  bool checking() const { return checking_; }
  // The report of the progress, as Markdown, or PDF when `path` ends in .pdf. Throws
  // std::runtime_error naming the file when it cannot be written.
  void exportReport(const QString& path, const QString& student) const;
  // The ids the step highlights (lesson::highlightIds()) and the frames drawn for them.
  QStringList highlighted() const { return highlighted_; }
  QList<widgets::HighlightFrame*> highlightFrames() const;
  // The message of the last saved progress that could not be read (set aside, not lost).
  QString progressNote() const { return progressNote_; }

 signals:
  void stepEntered();
  void checkFinished();
  void answerJudged();

 private:
  study::CellSettings windowSettings() const;
  void refreshState();  // current, compare and solver from the panels
  void applyToWindow(const lesson::LessonState& s);
  void enterStep(int step);
  void highlight(const std::vector<std::string>& ids);
  void clearHighlights();
  void onSessionChanged();
  void onRunFinished();
  void judgeAnswer();
  bool refuseDuringRun();
  void checkDone(int generation, const lesson::Verdict& v);
  void save();
  void updateView();
  void rebuildMenu();
  void openFolderDialog();
  void exportDialog();
  widgets::LessonView makeView() const;
  const lesson::Step& step() const { return lesson_->steps.at(std::size_t(progress_.step)); }
  lesson::StepProgress& stepProgress() { return progress_.steps.at(std::size_t(progress_.step)); }

  MainWindow* window_;
  widgets::LessonPanel* panel_;
  QMenu* menu_;
  std::optional<lesson::Lesson> lesson_;
  lesson::Progress progress_;
  lesson::LessonState state_;
  QString setupError_;
  QString checkWhy_;
  QMap<int, QString> answerWhy_;  // per step, this session's verdicts
  QStringList highlighted_;
  QList<QPointer<widgets::HighlightFrame>> frames_;
  std::optional<lesson::LessonState> runStart_;  // the state as the run in progress started
  bool wasActive_ = false;
  bool checking_ = false;
  int checkGeneration_ = 0;
  QString progressNote_;
};

}  // namespace wmr::gui
