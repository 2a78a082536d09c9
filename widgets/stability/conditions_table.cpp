#include "widgets/stability/conditions_table.hpp"

#include "widgets/common/number_format.hpp"

#include <QHeaderView>

namespace wmr::widgets {

ConditionsTable::ConditionsTable(QWidget* parent) : QTableWidget(2, 4, parent) {
  setObjectName("conditionsTable");
  setHorizontalHeaderLabels({tr("left side"), tr("right side"), tr("margin"), tr("status")});
  setVerticalHeaderLabels({tr("(17a)"), tr("(17b)")});
  verticalHeaderItem(k17a)->setToolTip(tr("(17a): alpha - q11 - r11 alpha^2 >= q22"));
  verticalHeaderItem(k17b)->setToolTip(tr("(17b): beta - q33 - r22 beta^2 >= 0"));
  setToolTip(tr("(17a) alpha - q11 - r11 alpha^2 >= q22 and (17b) beta - q33 - r22 beta^2 >= 0:\n"
                "with both, the terminal controller (15) makes the terminal cost (12) "
                "decrease at least as fast as the stage cost (7) grows inside region (18), "
                "which is (16) and makes the region design stabilizing."));
  horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  horizontalHeader()->setSectionResizeMode(kStatus, QHeaderView::ResizeToContents);
  verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionMode(QAbstractItemView::NoSelection);
  setFocusPolicy(Qt::NoFocus);
  setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 4; ++c) {
      auto* it = new QTableWidgetItem;
      it->setTextAlignment(Qt::AlignCenter);
      setItem(r, c, it);
    }
}

QSize ConditionsTable::sizeHint() const {
  const int h = horizontalHeader()->sizeHint().height() + verticalHeader()->length() + 2 * frameWidth();
  return {360, h};
}

static QString num(double v) {
  // Rounding noise shows as 0, not as 8.9e-16: the conditions' sides are of order one.
  return significantText(v, 6, 1e-12);
}

void ConditionsTable::setRow(Row r, const ConditionCheck& c) {
  item(r, kLhs)->setText(num(c.lhs));
  item(r, kRhs)->setText(num(c.rhs));
  item(r, kMargin)->setText(num(c.margin));
  QTableWidgetItem* s = item(r, kStatus);
  s->setToolTip(QString());
  s->setText(!c.satisfied ? tr("FAIL") : c.tight ? tr("pass (equality)") : tr("pass"));
  s->setBackground(c.satisfied ? QColor(200, 230, 201) : QColor(255, 205, 210));
  s->setForeground(c.satisfied ? QColor(27, 94, 32) : QColor(183, 28, 28));
  passed_[r] = c.satisfied;
  updateGeometry();  // the status text may have widened its column
}

void ConditionsTable::setReport(const StabilityReport& rep) {
  if (!rep.valid()) {
    setInvalid(QString::fromStdString(rep.summary()));
    return;
  }
  setRow(k17a, rep.c17a);
  setRow(k17b, rep.c17b);
}

void ConditionsTable::setInvalid(const QString& why) {
  for (int r = 0; r < 2; ++r) setRowInvalid(Row(r), why);
}

void ConditionsTable::setRowInvalid(Row r, const QString& why) {
  for (int c = 0; c < 3; ++c) item(r, c)->setText(QStringLiteral("—"));
  item(r, kStatus)->setText(tr("invalid input"));
  item(r, kStatus)->setBackground(QColor(255, 224, 178));
  item(r, kStatus)->setForeground(QColor(120, 60, 0));
  item(r, kStatus)->setToolTip(why);
  passed_[r] = false;
  updateGeometry();
}

QString ConditionsTable::text(Row r, Column c) const { return item(r, c)->text(); }

}  // namespace wmr::widgets
