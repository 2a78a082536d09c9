#pragma once
// The step the views show, shared by all of them as a selection model is in Qt's
// model/view: the time slider, a click on a time plot and the arrow keys set it; the map,
// the region view and the time plots' cursor lines follow it. It either follows the
// run's latest step (live) or rests on one step that the user picked (scrubbing).
#include <QObject>

namespace wmr::widgets {

class StepCursor : public QObject {
  Q_OBJECT
 public:
  explicit StepCursor(QObject* parent = nullptr) : QObject(parent) {}

  int steps() const { return steps_; }
  // The step shown: the latest one while live; -1 before the first.
  int step() const { return live_ ? steps_ - 1 : step_; }
  bool live() const { return live_; }

  // The run has this many steps now. While live, the shown step moves with it.
  void setSteps(int n);
  // Rests on step k (clamped to the run's steps); emits stepChanged when it moves.
  void seek(int k);
  void stepBy(int delta) { seek(step() + delta); }
  // Back to the latest step, following the run.
  void follow();

 signals:
  void stepChanged(int step);
  void liveChanged(bool live);

 private:
  int steps_ = 0;
  int step_ = -1;
  bool live_ = true;
};

}  // namespace wmr::widgets
