#include "widgets/lesson/lesson_panel.hpp"

#include <QButtonGroup>
#include <QEvent>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QRadioButton>
#include <QTextBrowser>
#include <QToolButton>
#include <QVBoxLayout>

#include "widgets/common/number_format.hpp"
#include "widgets/common/view_style.hpp"

namespace wmr::widgets {

QLabel* LessonPanel::markdownLabel(const char* name) {
  auto* l = new QLabel;
  l->setObjectName(name);
  l->setTextFormat(Qt::MarkdownText);
  l->setWordWrap(true);
  l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return l;
}

LessonPanel::LessonPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("lessonPanel");
  auto* top = new QVBoxLayout(this);
  top->setContentsMargins(4, 4, 4, 4);
  title_ = new QLabel;
  title_->setObjectName("lessonTitle");
  title_->setWordWrap(true);
  QFont f = title_->font();
  f.setBold(true);
  title_->setFont(f);
  stepLabel_ = new QLabel;
  stepLabel_->setObjectName("lessonStepLabel");
  stepLabel_->setWordWrap(true);
  error_ = new QLabel;
  error_->setObjectName("lessonError");
  error_->setWordWrap(true);
  error_->setStyleSheet("color: #b71c1c;");
  top->addWidget(title_);
  top->addWidget(stepLabel_);
  top->addWidget(error_);

  text_ = new QTextBrowser;
  text_->setObjectName("lessonText");
  text_->setOpenExternalLinks(true);
  text_->setMinimumHeight(80);
  top->addWidget(text_, 1);

  question_ = new QGroupBox(tr("Predict"));
  question_->setObjectName("lessonQuestion");
  auto* q = new QVBoxLayout(question_);
  prompt_ = markdownLabel("lessonPrompt");
  q->addWidget(prompt_);
  choiceBox_ = new QWidget;
  choiceLayout_ = new QVBoxLayout(choiceBox_);
  choiceLayout_->setContentsMargins(0, 0, 0, 0);
  choices_ = new QButtonGroup(this);
  q->addWidget(choiceBox_);
  number_ = new QLineEdit;
  number_->setObjectName("lessonNumber");
  number_->setPlaceholderText(tr("your prediction"));
  q->addWidget(number_);
  answer_ = new QPushButton(tr("Answer"));
  answer_->setObjectName("lessonAnswer");
  answer_->setToolTip(tr("Give the prediction; the next run judges it"));
  q->addWidget(answer_, 0, Qt::AlignLeft);
  verdict_ = new QLabel;
  verdict_->setObjectName("lessonVerdict");
  verdict_->setWordWrap(true);
  q->addWidget(verdict_);
  explanation_ = markdownLabel("lessonExplanation");
  q->addWidget(explanation_);
  top->addWidget(question_);
  connect(answer_, &QPushButton::clicked, this, &LessonPanel::submitAnswer);
  connect(number_, &QLineEdit::returnPressed, this, &LessonPanel::submitAnswer);

  checkBox_ = new QGroupBox(tr("Your task"));
  checkBox_->setObjectName("lessonCheckBox");
  auto* c = new QVBoxLayout(checkBox_);
  task_ = markdownLabel("lessonTask");
  c->addWidget(task_);
  check_ = new QPushButton(tr("Check"));
  check_->setObjectName("lessonCheck");
  check_->setToolTip(tr("Check the task on the app's settings and its last run"));
  c->addWidget(check_, 0, Qt::AlignLeft);
  checkWhy_ = new QLabel;
  checkWhy_->setObjectName("lessonCheckWhy");
  checkWhy_->setWordWrap(true);
  c->addWidget(checkWhy_);
  hints_ = markdownLabel("lessonHints");
  c->addWidget(hints_);
  success_ = markdownLabel("lessonSuccess");
  c->addWidget(success_);
  top->addWidget(checkBox_);
  connect(check_, &QPushButton::clicked, this, &LessonPanel::checkRequested);

  auto* nav = new QHBoxLayout;
  back_ = new QPushButton(tr("◀ Back"));
  back_->setObjectName("lessonBack");
  next_ = new QPushButton(tr("Next ▶"));
  next_->setObjectName("lessonNext");
  auto* more = new QToolButton;
  more->setObjectName("lessonMore");
  more->setText(tr("Lesson"));
  more->setPopupMode(QToolButton::InstantPopup);
  auto* menu = new QMenu(more);
  menu->addAction(tr("Export report…"), this, &LessonPanel::exportRequested)->setObjectName("lessonExport");
  menu->addAction(tr("Restart lesson"), this, &LessonPanel::restartRequested)->setObjectName("lessonRestart");
  menu->addAction(tr("Close lesson"), this, &LessonPanel::closeRequested)->setObjectName("lessonClose");
  more->setMenu(menu);
  nav->addWidget(back_);
  nav->addWidget(next_);
  nav->addStretch(1);
  nav->addWidget(more);
  top->addLayout(nav);
  connect(back_, &QPushButton::clicked, this, &LessonPanel::backRequested);
  connect(next_, &QPushButton::clicked, this, &LessonPanel::nextRequested);
  setView(LessonView{});
}

void LessonPanel::submitAnswer() {
  if (view_.numberQuestion) {
    bool ok = false;
    const double v = numberLocale().toDouble(number_->text().trimmed(), &ok);
    if (!ok) {
      verdict_->setText(tr("“%1” is no number").arg(number_->text()));
      verdict_->setStyleSheet("color: #b71c1c;");
      return;
    }
    emit numberAnswered(v);
  } else if (choices_->checkedId() >= 0) {
    emit choiceAnswered(choices_->checkedId());
  }
}

void LessonPanel::setView(const LessonView& v) {
  // The text and the radio buttons are set anew on a new step only, so that a verdict
  // keeps the student's scroll position and focus.
  const bool newStep = !shown_ || v.lessonTitle != view_.lessonTitle || v.folder != view_.folder ||
                       v.step != view_.step || v.markdown != view_.markdown || v.choices != view_.choices;
  shown_ = true;
  view_ = v;
  title_->setText(v.lessonTitle);
  stepLabel_->setText(v.steps > 0 ? tr("Step %1 of %2: %3").arg(v.step + 1).arg(v.steps).arg(v.stepTitle)
                                  : QString());
  error_->setText(v.error);
  error_->setVisible(!v.error.isEmpty());
  if (newStep) {
    text_->setSearchPaths({v.folder});
    text_->setMarkdown(v.markdown);
  }
  back_->setEnabled(v.canBack);
  next_->setEnabled(v.canNext);

  question_->setVisible(v.hasQuestion);
  if (v.hasQuestion) {
    prompt_->setText(v.prompt);
    if (newStep) {
      for (QAbstractButton* b : choices_->buttons()) {
        choices_->removeButton(b);
        QWidget* row = b->parentWidget();
        row->hide();
        row->setParent(nullptr);  // gone from the panel now (findChild, the layout), deleted later
        row->deleteLater();
      }
      // A radio button's own text never wraps: a long choice would widen the panel past its
      // dock and cut the text. The text is a wrapping label beside the button instead.
      for (int i = 0; i < v.choices.size(); ++i) {
        auto* row = new QWidget;
        auto* h = new QHBoxLayout(row);
        h->setContentsMargins(0, 0, 0, 0);
        auto* r = new QRadioButton;
        r->setObjectName(QStringLiteral("lessonChoice%1").arg(i));
        r->setAccessibleName(v.choices[i]);
        auto* text = new QLabel(v.choices[i]);
        text->setObjectName(QStringLiteral("lessonChoiceText%1").arg(i));
        text->setWordWrap(true);
        text->setProperty("lessonChoice", i);
        text->installEventFilter(this);
        h->addWidget(r, 0, Qt::AlignTop);
        h->addWidget(text, 1);
        choices_->addButton(r, i);
        choiceLayout_->addWidget(row);
      }
      number_->setText(v.number ? significantText(*v.number) : QString());
    }
    if (v.choice && choices_->button(*v.choice)) {
      choices_->button(*v.choice)->setChecked(true);
    } else if (!v.choice) {  // a restarted step: no prediction yet
      choices_->setExclusive(false);
      for (QAbstractButton* b : choices_->buttons()) b->setChecked(false);
      choices_->setExclusive(true);
    }
    choiceBox_->setVisible(!v.numberQuestion);
    number_->setVisible(v.numberQuestion);
    for (QAbstractButton* b : choices_->buttons()) b->parentWidget()->setEnabled(!v.answered);
    number_->setEnabled(!v.answered);
    answer_->setEnabled(!v.answered);
    QString verdict = v.answerNote;
    QString colour;
    if (v.answered) {
      verdict = (v.correct ? tr("Right: %1") : tr("Not quite: %1")).arg(v.answerWhy);
      colour = v.correct ? "color: #1b5e20;" : "color: #b71c1c;";
    }
    verdict_->setText(verdict);
    verdict_->setStyleSheet(colour);
    explanation_->setText(v.answered ? v.explanation : QString());
    explanation_->setVisible(v.answered && !v.explanation.isEmpty());
  }

  checkBox_->setVisible(v.hasCheck);
  if (v.hasCheck) {
    task_->setText(v.task);
    check_->setEnabled(!v.checking);
    check_->setText(v.checking ? tr("Checking…") : v.passed ? tr("Check again") : tr("Check"));
    checkWhy_->setText(v.checkWhy);
    checkWhy_->setStyleSheet(v.passed ? "color: #1b5e20;" : "color: #b71c1c;");
    QStringList hints;
    for (int i = 0; i < v.hints.size(); ++i) hints << tr("**Hint %1.** %2").arg(i + 1).arg(v.hints[i]);
    hints_->setText(hints.join("\n\n"));
    hints_->setVisible(!v.hints.isEmpty() && !v.passed);
    success_->setText(v.passed ? v.success : QString());
    success_->setVisible(v.passed && !v.success.isEmpty());
  }
}

bool LessonPanel::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::MouseButtonRelease) {
    const QVariant i = watched->property("lessonChoice");
    if (QAbstractButton* b = i.isValid() ? choices_->button(i.toInt()) : nullptr; b && b->isEnabled()) b->click();
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace wmr::widgets
