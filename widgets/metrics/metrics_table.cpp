#include "widgets/metrics/metrics_table.hpp"

#include "widgets/common/number_format.hpp"

#include <QHeaderView>

namespace wmr::widgets {

MetricsTable::MetricsTable(QWidget* parent) : QTableWidget(kRowCount, 0, parent) {
  setObjectName("metricsTable");
  const QStringList rows = {tr("outcome"),
                            tr("final x_e (mm)"),
                            tr("final y_e (mm)"),
                            tr("final theta_e (rad)"),
                            tr("final |(x_e, y_e)| (mm)"),
                            tr("C median (ms)"),
                            tr("C mean (ms)"),
                            tr("C max (ms)"),
                            tr("iterations, median"),
                            tr("gamma (control energy)"),
                            tr("deadline misses (C > dt)"),
                            tr("solver fallbacks"),
                            tr("settling time (s)"),
                            tr("position band (cm)"),
                            tr("orientation band (rad)")};
  setVerticalHeaderLabels(rows);
  const QString tips[] = {
      tr("How the run ended."),
      tr("Final error state (3) after the run, as in Table I."), tr("Final error state (3), Table I."),
      tr("Final error state (3), Table I (theta_e wrapped)."), tr("Distance to the reference at the end."),
      tr("Computation per control step C (Table I: 41-51 ms with ACADO)."), tr("Mean of C."),
      tr("Longest solve."), tr("Median solver iterations per solve (Ipopt or the Riccati interior point method)."),
      tr("Control energy gamma = sum over steps of ||u||^2 dt (Table I)."),
      tr("Steps whose solve took longer than dt."),
      tr("Steps that fell back to the previous plan or a stop."),
      tr("Tracking: the time after which the position error stays settled (section V)."),
      tr("Tracking, steady-state position band: max |(x_e, y_e)| after settling; paper: 2.5/3 cm circle, 3.5/5 cm eight."),
      tr("Tracking, steady-state orientation band: max |theta_e| after settling; paper: 0.02/0.03 rad circle, 0.075/0.085 rad eight.")};
  for (int r = 0; r < kRowCount; ++r) verticalHeaderItem(r)->setToolTip(tips[r]);
  horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setAlternatingRowColors(true);
  verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
}

void MetricsTable::clearColumns() { setColumnCount(0); }

void MetricsTable::setColumns(const std::vector<MetricsColumn>& cols) {
  setColumnCount(int(cols.size()));
  for (int c = 0; c < int(cols.size()); ++c) {
    const MetricsColumn& mc = cols[c];
    const RunMetrics& m = mc.metrics;
    auto* head = new QTableWidgetItem(mc.label);
    head->setForeground(mc.color);
    setHorizontalHeaderItem(c, head);
    const auto num = [](double v, int prec) { return fixedText(v, prec); };
    const QString dash = QStringLiteral("—");
    const QString cells[kRowCount] = {
        mc.outcome,
        num(m.finalError(0) * 1000.0, 1),
        num(m.finalError(1) * 1000.0, 1),
        num(m.finalError(2), 4),
        num(m.finalPositionError * 1000.0, 1),
        millisecondsText(m.solveMs.median),
        millisecondsText(m.solveMs.mean),
        millisecondsText(m.solveMs.max),
        num(m.iterations.median, 0),
        num(m.gamma, 3),
        QString::number(m.deadlineMisses),
        QString::number(m.failures),
        m.tracking ? num(m.settlingTime, 1) : dash,
        m.tracking ? num(m.positionBand * 100.0, 2) : dash,
        m.tracking ? num(m.orientationBand, 3) : dash};
    for (int r = 0; r < kRowCount; ++r) {
      auto* it = new QTableWidgetItem(r == kOutcome || mc.hasMetrics ? cells[r] : dash);
      it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (r == 0) {
        // The outcome is a sentence that a narrow column cuts: the whole of it on hover, and
        // a run that did not do what its design promises stands out.
        it->setToolTip(cells[r]);
        if (!mc.outcome.startsWith(QStringLiteral("completed")) || mc.metrics.failures > 0)
          it->setForeground(QColor(198, 40, 40));
      }
      setItem(r, c, it);
    }
  }
  // A new run's outcome is the first row: never left scrolled out of sight by the last one.
  scrollToTop();
}

QString MetricsTable::text(Row r, int column) const {
  const QTableWidgetItem* it = item(r, column);
  return it ? it->text() : QString();
}

QString MetricsTable::toolTipOf(Row r, int column) const {
  const QTableWidgetItem* it = item(r, column);
  return it ? it->toolTip() : QString();
}

}  // namespace wmr::widgets
