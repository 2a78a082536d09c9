#pragma once
// The lesson panel, docked beside the map: the step's text with its equations and images,
// back/next and "step 3 of 5", the question (answered before the run, judged after it, with
// its explanation), and the check (the task, a Check button, a hint more after each failed
// try, the success text). A view fed by LessonView; it holds no lesson logic.
#include <QWidget>

#include "widgets/lesson/lesson_view.hpp"

class QButtonGroup;
class QLabel;
class QLineEdit;
class QGroupBox;
class QPushButton;
class QTextBrowser;
class QVBoxLayout;

namespace wmr::widgets {

class LessonPanel : public QWidget {
  Q_OBJECT
 public:
  explicit LessonPanel(QWidget* parent = nullptr);
  void setView(const LessonView& v);
  const LessonView& view() const { return view_; }

  QTextBrowser* text() const { return text_; }
  QPushButton* backButton() const { return back_; }
  QPushButton* nextButton() const { return next_; }
  QPushButton* answerButton() const { return answer_; }
  QPushButton* checkButton() const { return check_; }
  QLineEdit* numberField() const { return number_; }
  QButtonGroup* choices() const { return choices_; }

 signals:
  void backRequested();
  void nextRequested();
  void choiceAnswered(int choice);
  void numberAnswered(double value);
  void checkRequested();
  void restartRequested();
  void exportRequested();
  void closeRequested();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;  // a choice's text selects it

 private:
  void submitAnswer();
  static QLabel* markdownLabel(const char* name);

  LessonView view_;
  QLabel* title_;
  QLabel* stepLabel_;
  QLabel* error_;
  QTextBrowser* text_;
  QGroupBox* question_;
  QLabel* prompt_;
  QWidget* choiceBox_;
  QVBoxLayout* choiceLayout_;
  QButtonGroup* choices_;
  QLineEdit* number_;
  QPushButton* answer_;
  QLabel* verdict_;
  QLabel* explanation_;
  QGroupBox* checkBox_;
  QLabel* task_;
  QPushButton* check_;
  QLabel* checkWhy_;
  QLabel* hints_;
  QLabel* success_;
  QPushButton* back_;
  QPushButton* next_;
  bool shown_ = false;
};

}  // namespace wmr::widgets
