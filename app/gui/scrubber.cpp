#include "app/gui/scrubber.hpp"

#include <QAction>
#include <QLabel>
#include <QMainWindow>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolBar>

#include "app/gui/run_session.hpp"
#include "widgets/map/map_view.hpp"
#include "widgets/model/step_cursor.hpp"
#include "widgets/plots/time_plot.hpp"
#include "widgets/plots/time_plots_panel.hpp"
#include "widgets/stability/region_view.hpp"

namespace wmr::gui {

using namespace wmr::widgets;

namespace {
// The trace with the most steps: its times are every lane's (lock step), and longer.
const RunTrace* longest(const TraceSet& set) {
  const RunTrace* best = nullptr;
  for (const RunTrace& t : set.traces)
    if (!best || t.size() > best->size()) best = &t;
  return best;
}
}  // namespace

Scrubber::Scrubber(QMainWindow* window, RunSession* session, MapView* map, TimePlotsPanel* plots,
                   RegionView* region)
    : QObject(window), window_(window), session_(session), map_(map), plots_(plots), region_(region),
      cursor_(new StepCursor(this)) {
  bar_ = new QToolBar(tr("Scrub"), window);
  bar_->setObjectName("toolbar-scrub");
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setObjectName("scrubSlider");
  slider_->setToolTip(tr("The step shown on the map, in the region view and on the time plots "
                         "(a paused or finished run). Left/Right: one step, Home/End: the ends; "
                         "or click or drag on a time plot."));
  slider_->setMinimumWidth(200);
  label_ = new QLabel;
  label_->setObjectName("scrubLabel");
  // A fixed size: the text changes every frame of a run, and a label whose size hint moves
  // makes the whole window lay itself out again each time.
  label_->setFixedSize(label_->fontMetrics().horizontalAdvance("t = 0000.00 s   step 00000 / 00000  (latest)  "),
                       label_->sizeHint().height());
  bar_->addWidget(new QLabel(tr(" Step ")));
  bar_->addWidget(slider_);
  bar_->addWidget(label_);

  const auto action = [&](const QString& text, const QKeySequence& key, auto f) {
    auto* a = new QAction(text, window);
    a->setShortcut(key);
    // Window-wide; a focused line edit keeps its own arrows (it overrides the shortcut).
    a->setShortcutContext(Qt::WindowShortcut);
    connect(a, &QAction::triggered, this, f);
    window->addAction(a);
    return a;
  };
  back_ = action(tr("Step back"), QKeySequence(Qt::Key_Left), [this] { cursor_->stepBy(-1); });
  forward_ = action(tr("Step forward"), QKeySequence(Qt::Key_Right), [this] { cursor_->stepBy(1); });
  first_ = action(tr("First step"), QKeySequence(Qt::Key_Home), [this] { cursor_->seek(0); });
  last_ = action(tr("Last step"), QKeySequence(Qt::Key_End), [this] { cursor_->seek(cursor_->steps() - 1); });
  back_->setObjectName("scrubBackAction");
  forward_->setObjectName("scrubForwardAction");

  connect(slider_, &QSlider::valueChanged, this, [this](int k) {
    if (enabled()) cursor_->seek(k);
  });
  connect(cursor_, &StepCursor::stepChanged, this, &Scrubber::show);
  connect(cursor_, &StepCursor::liveChanged, this, [this] { show(cursor_->step()); });
  for (TimePlot* p : plots_->plots()) connect(p, &TimePlot::seekRequested, this, &Scrubber::seekTime);
  // A click on the map or a plot takes the focus from a text field, so the arrows scrub.
  map_->setFocusPolicy(Qt::ClickFocus);
  for (TimePlot* p : plots_->plots()) p->setFocusPolicy(Qt::ClickFocus);
  connect(session_, &RunSession::frame, this, &Scrubber::sync);
  connect(session_, &RunSession::stateChanged, this, &Scrubber::sync);
  connect(session_, &RunSession::finished, this, &Scrubber::sync);
  sync();
}

bool Scrubber::enabled() const {
  const auto st = session_->state();
  return (st == RunSession::State::Paused || st == RunSession::State::Finished) && cursor_->steps() > 0;
}

void Scrubber::sync() {
  const TraceSet& set = session_->traces();
  const int n = set.steps();
  // New steps (or new traces): show them, as the run does.
  const bool fresh = set.generation != generation_ || n > cursor_->steps();
  generation_ = set.generation;
  cursor_->setSteps(n);
  if (fresh) cursor_->follow();
  const bool on = enabled();
  for (QAction* a : {back_, forward_, first_, last_}) a->setEnabled(on);
  for (TimePlot* p : plots_->plots()) p->setSeeking(on);
  {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, std::max(0, n - 1));
    slider_->setValue(std::max(0, cursor_->step()));
  }
  slider_->setEnabled(on);
  if (fresh && cursor_->live()) show(cursor_->step());
  updateLabel();
}

void Scrubber::seekTime(double t) {
  if (!enabled()) return;
  if (const RunTrace* trace = longest(session_->traces())) cursor_->seek(trace->stepAt(t));
}

void Scrubber::show(int step) {
  const TraceSet& set = session_->traces();
  {
    const QSignalBlocker block(slider_);
    slider_->setValue(std::max(0, step));
  }
  updateLabel();
  if (cursor_->live() || step < 0) {
    // The views draw the latest step themselves; no line marks it.
    for (TimePlot* p : plots_->plots()) p->setStepLine(std::nullopt);
    if (step >= 0 && session_->state() != RunSession::State::Running) {
      map_->showStep(set, step);
      region_->showStep(set, step);
    }
    return;
  }
  map_->showStep(set, step);
  region_->showStep(set, step);
  const RunTrace* trace = longest(set);
  const double t = trace && step < trace->size() ? trace->t[step] : 0.0;
  for (TimePlot* p : plots_->plots()) p->setStepLine(t);
}

void Scrubber::updateLabel() {
  const int k = cursor_->step();
  const RunTrace* trace = longest(session_->traces());
  if (k < 0 || !trace || k >= trace->size()) {
    label_->setText(tr("no steps yet"));
    return;
  }
  label_->setText(tr("t = %1 s   step %2 / %3%4")
                      .arg(trace->t[k], 0, 'f', 2)
                      .arg(k + 1)
                      .arg(cursor_->steps())
                      .arg(cursor_->live() ? tr("  (latest)") : QString()));
}

}  // namespace wmr::gui
