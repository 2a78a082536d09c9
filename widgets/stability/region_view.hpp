#pragma once
// Region (18) in the (x_e, y_e) plane: the cone |x_e| >= |y_e| shaded, its half where
// y_e theta_e < 0 for the current sign of theta_e shaded darker, and the predicted terminal
// error x_e(t+T) of each design's latest solve moving in it, with a trail. A banner says
// plainly when a predicted terminal state has left the region, and when a solve failed: a
// failed solve has no plan, so nothing of it is drawn or judged against (18).
#include <QPointF>
#include <QWidget>
#include <optional>
#include <vector>

#include "widgets/model/run_trace.hpp"

class QCustomPlot;
class QCPCurve;
class QLabel;

namespace wmr::widgets {
class ConditionNote;
}

namespace wmr::widgets {

class RegionView : public QWidget {
  Q_OBJECT
 public:
  explicit RegionView(QWidget* parent = nullptr);

  // New traces (or a reset): forgets the points and the axis range.
  void configure(const TraceSet& set);
  // Draws the latest terminal error of every trace.
  void refresh(const TraceSet& set);
  // Scrubbing (region_view_scrub.cpp): the terminal error that step k predicted, with the
  // trail that led to it.
  void showStep(const TraceSet& set, int k);
  // The point drawn for trace i, none before its first solve.
  std::optional<QPointF> shownTerminal(int trace) const;

  // For tests and the status line: the state shown for trace i.
  bool inside(int trace) const;   // false for a failed solve: it has no terminal state
  bool failed(int trace) const;   // the solve shown failed (StepResult::failed)
  int exits(int trace) const;  // steps so far whose terminal state was outside
  QString banner() const;
  QString signText() const;   // what the shading of y_eT theta_eT < 0 stands for
  // (18) as an equation with its meaning and the margins of the region design's terminal state.
  ConditionNote* note() const { return note_; }
  QCustomPlot* plot() const { return plot_; }

 private:
  struct Lane {
    QCPCurve* trail = nullptr;
    QCPCurve* point = nullptr;
    int drawn = 0;
    int exits = 0;
    int failures = 0;
    bool inside = true;
    bool failed = false;
    bool any = false;
  };
  // theta_eT of the solve that decides the shading; none when it failed.
  void shadeSign(std::optional<double> thetaE);
  // The note's margins: the terminal state of step `step` of rt when it runs the region design.
  void noteMargins(const RunTrace& rt, int step);
  // The banner's line for step `step` of rt, with the exits and failures of its first
  // `steps` steps (region_view_scrub.cpp).
  QString bannerLine(const RunTrace& rt, int step, int exits, int failures, int steps) const;
  // Lane l at step `step` of rt: its point (none for a failed solve) and its state.
  void drawPoint(const RunTrace& rt, Lane& l, int step);

  QCustomPlot* plot_ = nullptr;
  QCPCurve* halfRight_ = nullptr;
  QCPCurve* halfLeft_ = nullptr;
  QLabel* banner_ = nullptr;
  QLabel* sign_ = nullptr;
  ConditionNote* note_ = nullptr;
  std::vector<Lane> lanes_;
  double extent_ = 0.1;
  int generation_ = -1;
};

}  // namespace wmr::widgets
