#pragma once
// The live time plots of a run: the error state (3), the controls with their references
// and bounds (21), computation per step with the deadline dt and Ipopt's iterations, and
// the cost (7). One colour per design.
#include <QWidget>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "widgets/model/run_trace.hpp"

class QLabel;

namespace wmr::widgets {

class TimePlot;

class TimePlotsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TimePlotsPanel(QWidget* parent = nullptr);

  // Series for every trace of `set`; levels from dt and the bounds (21).
  void configure(const TraceSet& set, double dt, const InputBounds& bounds, bool tracking);
  // Appends new samples. While running the time axis follows `now`.
  void refresh(const TraceSet& set, double now, bool running);
  // The run is over: fit everything, allow zoom, pan and hover.
  void finish();

  const std::vector<TimePlot*>& plots() const { return plots_; }
  // File-name stems for export, in the order of plots().
  static const std::vector<QString>& plotNames();
  int seriesPoints(int plot, int series) const;

 private:
  enum Plot { kPosition, kHeading, kV, kOmega, kSolver, kCost, kCount };
  struct Lane {
    int drawn = 0;
  };
  QLabel* key_ = nullptr;  // colour and line-style key, for cells too small for legends
  std::vector<TimePlot*> plots_;
  std::vector<Lane> lanes_;
  int generation_ = -1;
  bool tracking_ = false;
  double window_ = 15.0;  // s of history shown while running
};

}  // namespace wmr::widgets
