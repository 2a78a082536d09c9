#include "app/gui/dock_scroll.hpp"
#include "app/gui/lesson_dock.hpp"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QPageSize>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSettings>
#include <QStatusBar>
#include <QTextDocument>
#include <QThreadPool>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "app/gui/hand_drive.hpp"
#include "app/gui/help_pages.hpp"
#include "app/gui/lesson_library.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/robot_status_line.hpp"
#include "core/experiment/study/study_metrics.hpp"
#include "core/lesson/lesson_io.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/simulator_panel.hpp"
#include "widgets/lesson/highlight_frame.hpp"
#include "widgets/lesson/lesson_panel.hpp"
#include "widgets/map/map_view.hpp"
#include "widgets/plots/time_plot.hpp"
#include "widgets/plots/time_plots_panel.hpp"

namespace wmr::gui {

using widgets::DesignChoice;

namespace {
QString qs(const std::string& s) { return QString::fromStdString(s); }
// The step's Markdown with the docs' braced indices set as sub- and superscripts, as the help
// shows them.
QString rendered(const std::string& markdown) { return renderScripts(qs(markdown)); }
}  // namespace

LessonDock::LessonDock(MainWindow* window) : QDockWidget(tr("Lesson"), window), window_(window) {
  setObjectName("dock-lesson");
  panel_ = new widgets::LessonPanel;
  setWidget(dockScrollArea(panel_));
  hide();

  connect(panel_, &widgets::LessonPanel::backRequested, this, &LessonDock::back);
  connect(panel_, &widgets::LessonPanel::nextRequested, this, &LessonDock::next);
  connect(panel_, &widgets::LessonPanel::choiceAnswered, this, &LessonDock::answerChoice);
  connect(panel_, &widgets::LessonPanel::numberAnswered, this, &LessonDock::answerNumber);
  connect(panel_, &widgets::LessonPanel::checkRequested, this, &LessonDock::check);
  connect(panel_, &widgets::LessonPanel::restartRequested, this, &LessonDock::restart);
  connect(panel_, &widgets::LessonPanel::exportRequested, this, &LessonDock::exportDialog);
  connect(panel_, &widgets::LessonPanel::closeRequested, this, &LessonDock::closeLesson);

  menu_ = new QMenu(tr("&Lessons"), window);
  menu_->setObjectName("lessonsMenu");
  connect(menu_, &QMenu::aboutToShow, this, &LessonDock::rebuildMenu);
  rebuildMenu();

  connect(window->session(), &RunSession::stateChanged, this, &LessonDock::onSessionChanged);
}

LessonDock::~LessonDock() = default;

void LessonDock::rebuildMenu() {
  menu_->clear();
  const QStringList shipped = shippedLessons();
  for (const QString& dir : shipped) {
    QString title = QFileInfo(dir).fileName();
    try {
      title = qs(lesson::loadLesson(dir.toStdString()).title);
    } catch (const std::exception&) {
      title += tr(" (cannot be read: open it to see why)");
    }
    menu_->addAction(title, this, [this, dir] {
      if (const QString e = openLesson(dir); !e.isEmpty()) QMessageBox::warning(window_, tr("Lesson"), e);
    });
  }
  if (shipped.isEmpty()) menu_->addAction(tr("(no lessons installed)"))->setEnabled(false);
  menu_->addSeparator();
  menu_->addAction(tr("&Open lesson folder…"), this, &LessonDock::openFolderDialog)->setObjectName("openLessonAction");
  QAction* restartAct = menu_->addAction(tr("&Restart lesson"), this, &LessonDock::restart);
  QAction* closeAct = menu_->addAction(tr("&Close lesson"), this, &LessonDock::closeLesson);
  restartAct->setEnabled(hasLesson());
  closeAct->setEnabled(hasLesson());
  menu_->addSeparator();
  if (window_->handDrive()) menu_->addAction(window_->handDrive()->action());
}

void LessonDock::openFolderDialog() {
  QSettings settings;
  const QString dir = QFileDialog::getExistingDirectory(
      window_, tr("Open lesson folder"), settings.value("lessons/dir", QDir::homePath()).toString());
  if (dir.isEmpty()) return;
  settings.setValue("lessons/dir", dir);
  if (const QString e = openLesson(dir); !e.isEmpty()) QMessageBox::warning(window_, tr("Lesson"), e);
}

QString LessonDock::openLesson(const QString& dir) {
  lesson::Lesson l;
  try {
    l = lesson::loadLesson(dir.toStdString());
  } catch (const std::exception& e) {
    window_->statusBar()->showMessage(tr("Lesson not opened: %1").arg(qs(e.what())));
    return qs(e.what());
  }
  if (l.steps.empty()) return tr("%1: steps: a lesson needs at least one step").arg(dir);
  lesson::Progress p = lesson::startProgress(l);
  progressNote_.clear();
  const QString path = progressPath(qs(l.id));
  if (QFile f(path); f.exists() && f.open(QIODevice::ReadOnly)) {
    try {
      p = lesson::progressFromJson(f.readAll().toStdString(), l);
    } catch (const std::exception& e) {
      // Another version of the lesson, or a damaged file: set aside, never overwritten.
      f.close();
      const QString aside = path + ".unreadable";
      QFile::remove(aside);
      QFile::rename(path, aside);
      progressNote_ = tr("The saved progress could not be read (%1: %2); it is kept as %3, and the "
                         "lesson starts over.").arg(path, qs(e.what()), aside);
      p = lesson::startProgress(l);
    }
  }
  p.step = std::clamp(p.step, 0, int(l.steps.size()) - 1);
  clearHighlights();
  lesson_ = std::move(l);
  progress_ = std::move(p);
  answerWhy_.clear();
  state_ = {};
  runStart_.reset();
  if (isHidden()) {
    show();
    // The lesson is what the student reads: most of its column, the panels below it scroll
    // (once the window has laid the dock out: a first show sets the docks' sizes itself).
    QTimer::singleShot(100, this, [this] {
      auto* below = window_->findChild<QDockWidget*>("dock-stability");
      if (below && !below->isHidden() && window_->dockWidgetArea(below) == window_->dockWidgetArea(this))
        window_->resizeDocks({this, below}, {window_->height() * 6 / 10, window_->height() * 3 / 10}, Qt::Vertical);
    });
  }
  raise();
  panel_->setView({});  // a new lesson: its text and choices set anew
  goToStep(progress_.step);
  if (!progressNote_.isEmpty()) window_->statusBar()->showMessage(progressNote_);
  return {};
}

void LessonDock::goToStep(int k) {
  if (!lesson_ || k < 0 || k >= int(lesson_->steps.size())) return;
  // A run in progress ends first: the step's setup changes what it runs.
  if (window_->session()->active()) {
    window_->stop();
    connect(window_->session(), &RunSession::finished, this, [this, k] { goToStep(k); },
            Qt::SingleShotConnection);
    return;
  }
  enterStep(k);
}

void LessonDock::restart() {
  if (!lesson_) return;
  progress_ = lesson::startProgress(*lesson_);
  answerWhy_.clear();
  state_.lastRun.clear();
  state_.lastRunSettings.reset();
  panel_->setView({});
  goToStep(0);
}

void LessonDock::closeLesson() {
  clearHighlights();
  lesson_.reset();
  ++checkGeneration_;
  checking_ = false;
  hide();
}

study::CellSettings LessonDock::windowSettings() const {
  return {.scenario = window_->currentScenario(), .solver = window_->currentSolverOptions(),
          .simulator = window_->simulatorPanel()->options()};
}

void LessonDock::refreshState() {
  state_.current = windowSettings();
  state_.compare = window_->controllerPanel()->designChoice() == DesignChoice::Compare;
}

// Through the panels, as a user's edits or a study's cell go, so that they show the setup.
void LessonDock::applyToWindow(const lesson::LessonState& s) {
  window_->applyScenario(s.current.scenario);
  window_->simulatorPanel()->setOptions(s.current.simulator);
  const TerminalDesign d = s.current.scenario.design;
  window_->controllerPanel()->setDesignChoice(s.compare ? DesignChoice::Compare : DesignChoice::of(d));
  SolverSettings o = window_->currentSolverOptions();
  o.solver = s.current.solver.solver;
  o.riccati.realTimeIteration = s.current.solver.riccati.realTimeIteration;
  window_->controllerPanel()->setSolverOptions(o);
}

void LessonDock::enterStep(int k) {
  progress_.step = k;
  ++checkGeneration_;  // a check of the step left behind is not this one's
  checking_ = false;
  checkWhy_.clear();
  setupError_.clear();
  refreshState();
  lesson::LessonState s = state_;
  const lesson::Setup& setup = step().setup;
  // A step that sets nothing (text, a question on the settings as they are) leaves the
  // panels, the design choice included, as the student has them.
  const bool setsSomething = setup.scenario || setup.design || setup.compare || !setup.params.empty() ||
                             setup.solver || setup.realTimeIteration || setup.duration;
  try {
    lesson::applySetup(setup, s);
    if (setsSomething) applyToWindow(s);
  } catch (const std::exception& e) {
    setupError_ = tr("This step's setup cannot be applied: %1").arg(qs(e.what()));
  }
  // What the panels show now is the step's start (fields round what they are given).
  refreshState();
  state_.atStepStart = state_.current;
  highlight(step().setup.highlight);
  save();
  updateView();
  emit stepEntered();
}

void LessonDock::clearHighlights() {
  for (const auto& f : frames_)
    if (f) f->deleteLater();
  frames_.clear();
  highlighted_.clear();
}

void LessonDock::highlight(const std::vector<std::string>& ids) {
  clearHighlights();
  const auto dock = [this](const char* name) { return window_->findChild<QDockWidget*>(name); };
  // The time plots by their export names (TimePlotsPanel::plotNames(), in plots()' order).
  const auto plots = [this](std::initializer_list<const char*> which) {
    QList<QWidget*> out;
    const auto& names = widgets::TimePlotsPanel::plotNames();
    for (const char* n : which)
      for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == QLatin1String(n)) out << window_->timePlots()->plots().at(i);
    return out;
  };
  for (const std::string& id : ids) {
    QList<QWidget*> targets;
    QDockWidget* raiseDock = nullptr;
    if (id == "map") targets << window_->mapView();
    else if (id == "errors") targets = plots({"position-error", "heading-error"}), raiseDock = dock("dock-plots");
    else if (id == "controls") targets = plots({"v", "omega"}), raiseDock = dock("dock-plots");
    else if (id == "compute") targets = plots({"computation"}), raiseDock = dock("dock-plots");
    else if (id == "stability") raiseDock = dock("dock-stability");
    else if (id == "controller") raiseDock = dock("dock-controller");
    else if (id == "experiment") raiseDock = dock("dock-experiment");
    else if (id == "study") raiseDock = dock("dock-study");
    else if (id == "metrics") raiseDock = dock("dock-metrics");
    else if (id == "robot") targets << window_->robotStatusLine();
    else if (id == "drive") raiseDock = window_->handDrive()->dock();
    if (raiseDock) {
      raiseDock->show();
      raiseDock->raise();
      if (targets.isEmpty() && raiseDock->widget()) targets << raiseDock->widget();
    }
    for (QWidget* t : targets)
      if (t) frames_ << new widgets::HighlightFrame(t);
    if (!targets.isEmpty()) highlighted_ << qs(id);
  }
}

QList<widgets::HighlightFrame*> LessonDock::highlightFrames() const {
  QList<widgets::HighlightFrame*> out;
  for (const auto& f : frames_)
    if (f) out << f.data();
  return out;
}

void LessonDock::answerChoice(int choice) {
  if (!lesson_ || !step().question || stepProgress().answered) return;
  if (choice < 0 || choice >= int(step().question->choices.size())) return;
  if (refuseDuringRun()) return;
  stepProgress().choice = choice;
  save();
  updateView();
}

void LessonDock::answerNumber(double value) {
  if (!lesson_ || !step().question || stepProgress().answered || !std::isfinite(value)) return;
  if (refuseDuringRun()) return;
  stepProgress().number = value;
  save();
  updateView();
}

// A prediction is made before the run that judges it, not while it shows the answer.
bool LessonDock::refuseDuringRun() {
  if (!window_->session()->active()) return false;
  window_->statusBar()->showMessage(tr("Predict before the run: stop this one (Esc), answer, then run."));
  return true;
}

// A run starts: its settings are what a metric of it is about. It ends: its metrics are the
// state's last run, and a prediction given before it is judged.
void LessonDock::onSessionChanged() {
  RunSession* s = window_->session();
  const bool active = s->active();
  if (active && !wasActive_) {
    refreshState();
    runStart_ = state_;
  }
  if (!active && wasActive_ && s->state() == RunSession::State::Finished && runStart_) onRunFinished();
  if (!active) runStart_.reset();
  wasActive_ = active;
}

void LessonDock::onRunFinished() {
  RunSession* s = window_->session();
  std::vector<lesson::LaneResult> lanes;
  for (int i = 0; i < s->laneCount(); ++i) {
    const Scenario& sc = s->scenario(i);
    lanes.push_back({sc.design, study::cellMetrics(sc, s->records(i), s->outcome(i))});
  }
  // Recorded as of the run's start: its settings, design choice and solver.
  lesson::LessonState ran = *runStart_;
  lesson::recordRun(ran, std::move(lanes));
  state_.lastRun = std::move(ran.lastRun);
  state_.lastRunSettings = std::move(ran.lastRunSettings);
  state_.lastRunCompare = ran.lastRunCompare;
  if (!lesson_) return;
  judgeAnswer();
  updateView();
}

void LessonDock::judgeAnswer() {
  if (!step().question) return;
  lesson::StepProgress& sp = stepProgress();
  if (sp.answered || (!sp.choice && !sp.number)) return;
  refreshState();
  const lesson::Question& q = *step().question;
  lesson::AnswerResult r;
  try {
    r = q.kind == lesson::Question::Kind::Number ? lesson::checkNumber(q, *sp.number, state_)
                                                 : lesson::checkChoice(q, *sp.choice, state_);
  } catch (const std::exception& e) {
    // Not judged (a run of other settings, say): the prediction waits for the next run.
    answerWhy_[progress_.step] = qs(e.what());
    return;
  }
  sp.answered = true;
  sp.correct = r.correct;
  answerWhy_[progress_.step] = qs(r.why);
  save();
  emit answerJudged();
}

void LessonDock::check() {
  if (!lesson_ || checking_ || !step().check || !step().check->passWhen) return;
  refreshState();
  checking_ = true;
  updateView();
  const int generation = ++checkGeneration_;
  // A copy of what is judged: the closed loops of a `minimal` condition run off the GUI thread.
  QPointer<LessonDock> self(this);
  QThreadPool::globalInstance()->start([self, generation, condition = step().check->passWhen, state = state_] {
    lesson::Verdict v;
    try {
      v = lesson::evaluate(*condition, state);
    } catch (const std::exception& e) {
      v = {false, e.what()};
    }
    QMetaObject::invokeMethod(qApp, [self, generation, v] {
      if (self) self->checkDone(generation, v);
    }, Qt::QueuedConnection);
  });
}

void LessonDock::checkDone(int generation, const lesson::Verdict& v) {
  if (generation != checkGeneration_ || !lesson_) return;
  checking_ = false;
  lesson::StepProgress& sp = stepProgress();
  checkWhy_ = qs(v.why);
  if (!sp.checkPassed) {
    ++sp.tries;
    sp.checkPassed = v.holds;
  }
  save();
  updateView();
  emit checkFinished();
}

void LessonDock::save() {
  if (!lesson_) return;
  const QString path = progressPath(qs(lesson_->id));
  QDir().mkpath(QFileInfo(path).absolutePath());
  QSaveFile f(path);
  const std::string json = lesson::toJson(progress_);
  if (!f.open(QIODevice::WriteOnly) || f.write(json.data(), qint64(json.size())) != qint64(json.size()) ||
      !f.commit())
    window_->statusBar()->showMessage(tr("The lesson's progress cannot be saved to %1: %2").arg(path, f.errorString()));
}

widgets::LessonView LessonDock::makeView() const {
  widgets::LessonView v;
  if (!lesson_) return v;
  const int k = progress_.step;
  const lesson::Step& st = lesson_->steps.at(std::size_t(k));
  const lesson::StepProgress& sp = progress_.steps.at(std::size_t(k));
  v.lessonTitle = qs(lesson_->title);
  v.step = k;
  v.steps = int(lesson_->steps.size());
  v.stepTitle = qs(st.title);
  v.markdown = rendered(st.text);
  v.folder = QString::fromStdString(lesson_->folder.string());
  v.canBack = k > 0;
  v.canNext = k + 1 < v.steps;
  v.error = setupError_;
  if (st.question) {
    const lesson::Question& q = *st.question;
    v.hasQuestion = true;
    v.numberQuestion = q.kind == lesson::Question::Kind::Number;
    v.prompt = rendered(q.prompt);
    for (const lesson::Choice& c : q.choices) v.choices << qs(c.text);
    v.choice = sp.choice;
    v.number = sp.number;
    v.answered = sp.answered;
    v.correct = sp.correct;
    v.answerWhy = answerWhy_.value(k, tr("judged on an earlier run"));
    v.explanation = rendered(q.explanation);
    const bool given = sp.choice || sp.number;
    v.answerNote = !given ? tr("Predict first, then answer: the next run judges it.")
                          : tr("Your prediction is in. Now run it (F5): the run judges it.");
    if (given && answerWhy_.contains(k)) v.answerNote += QStringLiteral(" (") + answerWhy_.value(k) + ')';
  }
  if (st.check) {
    const lesson::Check& c = *st.check;
    v.hasCheck = true;
    v.task = rendered(c.task);
    v.checking = checking_;
    v.passed = sp.checkPassed;
    v.checkWhy = checkWhy_;
    v.tries = sp.tries;
    const int failed = sp.checkPassed ? sp.tries - 1 : sp.tries;
    for (int i = 0; i < std::min(failed, int(c.hints.size())); ++i) v.hints << rendered(c.hints[std::size_t(i)]);
    v.success = rendered(c.success);
  }
  return v;
}

void LessonDock::updateView() { panel_->setView(makeView()); }

void LessonDock::exportReport(const QString& path, const QString& student) const {
  if (!lesson_) throw std::runtime_error("no lesson is open");
  const std::string md = lesson::reportMarkdown(*lesson_, progress_, student.toStdString());
  if (path.endsWith(".pdf", Qt::CaseInsensitive)) {
    {
      QTextDocument doc;
      doc.setMarkdown(QString::fromStdString(md));
      QPdfWriter pdf(path);
      pdf.setTitle(qs(lesson_->title));
      pdf.setPageSize(QPageSize(QPageSize::A4));
      doc.print(&pdf);
    }
    if (QFileInfo(path).size() <= 0) throw std::runtime_error("cannot write " + path.toStdString());
    return;
  }
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(md.data(), qint64(md.size())) != qint64(md.size()) || !f.commit())
    throw std::runtime_error("cannot write " + path.toStdString() + ": " + f.errorString().toStdString());
}

void LessonDock::exportDialog() {
  if (!lesson_) return;
  QSettings settings;
  bool ok = false;
  const QString student = QInputDialog::getText(window_, tr("Export report"), tr("Your name:"), QLineEdit::Normal,
                                                settings.value("lessons/student").toString(), &ok);
  if (!ok) return;
  settings.setValue("lessons/student", student);
  const QString path = QFileDialog::getSaveFileName(window_, tr("Export report"), qs(lesson_->id) + "-report.md",
                                                    tr("Markdown (*.md);;PDF (*.pdf)"));
  if (path.isEmpty()) return;
  try {
    exportReport(path, student);
    window_->statusBar()->showMessage(tr("Wrote %1").arg(path), 10000);
  } catch (const std::exception& e) {
    QMessageBox::warning(window_, tr("Export failed"), qs(e.what()));
  }
}

}  // namespace wmr::gui
