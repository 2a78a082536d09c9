#pragma once
// A study's heat map: one cell per grid point coloured by the chosen metric (QCPColorMap),
// its colour bar, axes labelled with the swept parameters and their units, and the boundary
// of the region where (17a) and (17b) hold drawn over it. Cells fill in as they finish
// (setCell); the map redraws when asked (refresh), so a caller decides how often. Values
// that differ by less than the metric's noise floor are one colour and the caption says so;
// before any study the map says that there is none, and a map whose settings have changed
// since says that it shows the earlier study (setEarlier).
#include <QString>
#include <optional>
#include <qcustomplot.h>
#include <vector>

#include "core/experiment/study/study.hpp"
#include "core/experiment/study/study_spread.hpp"
#include "core/experiment/study/study_ticks.hpp"

namespace wmr::widgets {

class StudyMap : public QCustomPlot {
  Q_OBJECT
 public:
  explicit StudyMap(QWidget* parent = nullptr);

  // A new study: its axes, its (17) boundary, no cells yet.
  void setStudy(const study::StudyConfig& c);
  void setMetric(const QString& name);  // a name of study::metrics()
  void setLane(int lane);               // the design shown, in StudyConfig::designs() order
  void setCell(const study::CellResult& r);  // stored; shown at the next refresh()
  void setCells(const std::vector<study::CellResult>& cells);  // and refresh()
  void refresh();
  // Marks the map as an earlier study's (`why`: what changed since), or clears the mark.
  void setEarlier(const QString& why);
  bool earlier() const { return !earlier_.isEmpty(); }

  const study::StudyConfig& config() const { return config_; }
  const std::vector<study::CellResult>& cells() const { return cells_; }
  QString metric() const { return metric_; }
  int lane() const { return lane_; }
  // The cell under a widget position, if any; and a cell's values in words.
  std::optional<int> cellAt(const QPoint& pos) const;
  QString describeCell(int index) const;
  // The metric's value of a finished cell in the lane shown; NaN otherwise.
  double valueOf(int index) const;
  // The (17) boundary as drawn, in cell units; what the caption says of it.
  const std::vector<QCPCurve*>& boundaryCurves() const { return boundary_; }
  QString admissibilityText() const { return admissibilityText_; }
  // The colour range shown: the values' own, or cut at the 90th percentile when a few
  // outliers (a goal the design never reaches) would leave every other cell one colour.
  QCPRange colourRange() const { return map_->dataRange(); }
  bool colourRangeClipped() const { return clipped_; }
  int failedCellsMarked() const { return failed_->dataCount(); }
  // The shown metric's values against its noise floor; the caption when they are constant
  // (empty otherwise); and the title with its captions, as drawn.
  study::MetricSpread spread() const { return spread_; }
  QString constantText() const;
  QString titleText() const { return title_->text(); }
  // The axes' ticks as drawn: position in cell units and label.
  std::vector<study::AxisTick> ticks(Qt::Orientation o) const;

 signals:
  void cellHovered(int index);  // -1 when the pointer leaves the cells
  void cellClicked(int index);

 protected:
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void leaveEvent(QEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;

 private:
  void setAxisTicks(QCPAxis* axis, const study::StudyAxis& a);
  void updateTicks();  // as many tick labels as the axes' length has room for

  study::StudyConfig config_;
  std::vector<study::CellResult> cells_;
  QString metric_ = "e_mm";
  int lane_ = 0;
  QCPColorMap* map_ = nullptr;
  QCPColorScale* scale_ = nullptr;
  QCPTextElement* title_ = nullptr;
  QCPItemText* admissibleLabel_ = nullptr;
  QCPGraph* failed_ = nullptr;  // a cross on every cell whose solves failed
  std::vector<QCPCurve*> boundary_;
  QString admissibilityText_;
  int hovered_ = -1;
  bool clipped_ = false;
  study::MetricSpread spread_;
  QString earlier_;
};

}  // namespace wmr::widgets
