#pragma once
// Scrubbing a finished or paused run: a time slider under the map, a click or a drag on
// any time plot, and the arrow keys (Home, End) move one StepCursor; the map's robots and
// their predicted horizons, the region view and a line on every time plot follow it. While
// the run goes, the cursor follows its latest step and the slider rests.
#include <QObject>

class QAction;
class QLabel;
class QMainWindow;
class QSlider;
class QToolBar;

namespace wmr::widgets {
class MapView;
class RegionView;
class StepCursor;
class TimePlotsPanel;
}  // namespace wmr::widgets

namespace wmr::gui {

class RunSession;

class Scrubber : public QObject {
  Q_OBJECT
 public:
  Scrubber(QMainWindow* window, RunSession* session, widgets::MapView* map,
           widgets::TimePlotsPanel* plots, widgets::RegionView* region);

  widgets::StepCursor* cursor() const { return cursor_; }
  QToolBar* toolBar() const { return bar_; }
  QSlider* slider() const { return slider_; }
  QLabel* label() const { return label_; }
  // The run can be scrubbed now: paused or finished, with at least one step.
  bool enabled() const;
  // After a frame, a state change or new traces: the range, the rest state, the views.
  void sync();

 private:
  void show(int step);
  void seekTime(double t);
  void updateLabel();

  QMainWindow* window_;
  RunSession* session_;
  widgets::MapView* map_;
  widgets::TimePlotsPanel* plots_;
  widgets::RegionView* region_;
  widgets::StepCursor* cursor_;
  QToolBar* bar_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* label_ = nullptr;
  QAction *back_ = nullptr, *forward_ = nullptr, *first_ = nullptr, *last_ = nullptr;
  int generation_ = -1;
};

}  // namespace wmr::gui
