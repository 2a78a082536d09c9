#pragma once
// (17a) and (17b) as a table: left side, right side, margin and pass/fail, from a
// StabilityReport. It shows numbers; checkStability() in core computes them.
#include <QTableWidget>

#include "core/stability/conditions.hpp"

namespace wmr::widgets {

class ConditionsTable : public QTableWidget {
  Q_OBJECT
 public:
  enum Row { k17a = 0, k17b = 1 };
  enum Column { kLhs = 0, kRhs, kMargin, kStatus };
  explicit ConditionsTable(QWidget* parent = nullptr);

  void setReport(const StabilityReport& r);
  // Weights that cannot be checked: the rows say so instead of showing stale numbers.
  void setInvalid(const QString& why);
  // One row that cannot be checked (its own weights or gain are wrong); the other stays.
  void setRowInvalid(Row r, const QString& why);
  // One row's numbers, whatever the other row shows.
  void setCheck(Row r, const ConditionCheck& c) { setRow(r, c); }

  QString text(Row r, Column c) const;
  bool passed(Row r) const { return passed_[r]; }

  QSize sizeHint() const override;

 private:
  void setRow(Row r, const ConditionCheck& c);
  bool passed_[2] = {false, false};
};

}  // namespace wmr::widgets
