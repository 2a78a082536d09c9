#pragma once
// The workspace: the reference path (2), the goal pose of point stabilization, and for
// every design the path travelled, the robot as an oriented shape and the predicted
// horizon of the latest solve (N + 1 states, the terminal one marked). Zoom with the
// wheel, pan by dragging, fit with a double click; the goal can be dragged (Shift turns it).
#include <optional>
#include <vector>

#include <qcustomplot.h>

#include "core/model/types.hpp"
#include "widgets/model/run_trace.hpp"

namespace wmr::widgets {

class MapView : public QCustomPlot {
  Q_OBJECT
 public:
  explicit MapView(QWidget* parent = nullptr);
  // Its own minimum: a 1024 x 600 screen at scale 2 is 512 x 300. The window raises it on
  // larger screens (MainWindow::keepMapRoom) and never lowers it below this.
  static constexpr QSize kOwnMinimum{160, 90};

  void setReferencePath(const QVector<double>& x, const QVector<double>& y);
  void setGoal(const std::optional<Pose>& goal);
  void setStart(const Pose& start);
  void setGoalEditable(bool on) { goalEditable_ = on; }

  // One set of curves per trace; robots at the start pose, nothing travelled yet.
  void configure(const TraceSet& set);
  // Appends what is new in every trace and moves robot and horizon to the latest step.
  void refresh(const TraceSet& set);
  void fitAll();
  // Scrubbing (map_view_scrub.cpp): every robot, its predicted horizon and the reference
  // point at step k (each trace's last step when it has fewer), the paths left whole.
  void showStep(const TraceSet& set, int k);

  int travelledPoints(int trace) const;
  int horizonPoints(int trace) const;
  bool terminalMarked(int trace) const;
  QVector<QPointF> horizon(int trace) const;  // the horizon drawn for trace i
  std::optional<Pose> goal() const { return goal_; }

 signals:
  void goalDragged(const wmr::Pose& goal);

 protected:
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  struct Lane {
    QCPCurve* path = nullptr;
    QCPCurve* robot = nullptr;
    QCPCurve* horizon = nullptr;
    QCPCurve* terminal = nullptr;
    int drawn = 0;
  };
  void drawGoal();
  void drawRobot(Lane& l, double x, double y, double theta);
  void keepInView(double x, double y);
  void applyAspect();

  QCPCurve* reference_ = nullptr;
  QCPCurve* refPoint_ = nullptr;
  QCPCurve* goalArrow_ = nullptr;
  QCPCurve* goalDot_ = nullptr;
  std::vector<Lane> lanes_;
  std::optional<Pose> goal_;
  Pose start_;
  int generation_ = -1;
  bool goalEditable_ = true;
  bool dragging_ = false;
  bool userMoved_ = false;  // after a zoom or pan the view no longer follows the robot
};

}  // namespace wmr::widgets
