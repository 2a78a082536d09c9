#pragma once
// The paper's figures of merit at the end of a run (Table I, section V), one column per
// design: final x_e in mm, mm, rad; computation per step C; control energy gamma; and for
// tracking the settling time and the steady-state bands.
#include <QTableWidget>
#include <vector>

#include "core/experiment/metrics.hpp"

namespace wmr::widgets {

struct MetricsColumn {
  QString label;
  QColor color;
  RunMetrics metrics;
  QString outcome;  // "completed", "failed: every solve failed (100 of 100)", ...
  bool hasMetrics = true;  // false: no step ran (could not connect), every metric a dash
};

class MetricsTable : public QTableWidget {
  Q_OBJECT
 public:
  enum Row {
    kOutcome, kFinalX, kFinalY, kFinalTheta, kFinalPosition, kSolveMedian, kSolveMean,
    kSolveMax, kIterations, kGamma, kDeadlineMisses, kFailures, kSettling, kPositionBand,
    kOrientationBand, kRowCount
  };
  explicit MetricsTable(QWidget* parent = nullptr);

  void setColumns(const std::vector<MetricsColumn>& cols);
  void clearColumns();
  QString text(Row r, int column) const;
  QString toolTipOf(Row r, int column) const;
};

}  // namespace wmr::widgets
