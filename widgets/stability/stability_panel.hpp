#pragma once
// The stability panel: (17a) and (17b) with their numbers, the admissible alpha and beta
// intervals as bars with the current values and a button each that moves the gain into
// its interval, and region (18) with the predicted terminal error of a run.
#include <QWidget>

#include "core/stability/conditions.hpp"

class QLabel;
class QPushButton;

namespace wmr::widgets {

class ConditionsTable;
class IntervalBar;
class RegionView;

// The gain a "Put ... inside" button puts: the point of iv nearest v with the digits that
// gainText() shows, and inside iv.
double shownInside(const Interval& iv, double v);

class StabilityPanel : public QWidget {
  Q_OBJECT
 public:
  explicit StabilityPanel(QWidget* parent = nullptr);

  void setReport(const StabilityReport& r, const TerminalGains& g);
  // Fields that do not parse: the conditions cannot be evaluated.
  void setInvalid(const QStringList& errors);

  ConditionsTable* conditions() const { return table_; }
  IntervalBar* alphaBar() const { return alphaBar_; }
  IntervalBar* betaBar() const { return betaBar_; }
  RegionView* region() const { return region_; }
  QPushButton* alphaFix() const { return alphaFix_; }
  QPushButton* betaFix() const { return betaFix_; }
  QString summary() const;

 signals:
  // A gain the user asked for (button or click on a bar); the window writes it into the
  // controller panel, which re-evaluates the conditions.
  void alphaSuggested(double alpha);
  void betaSuggested(double beta);

 private:
  ConditionsTable* table_ = nullptr;
  QLabel* summary_ = nullptr;
  IntervalBar* alphaBar_ = nullptr;
  IntervalBar* betaBar_ = nullptr;
  QLabel* alphaText_ = nullptr;
  QLabel* betaText_ = nullptr;
  QPushButton* alphaFix_ = nullptr;
  QPushButton* betaFix_ = nullptr;
  RegionView* region_ = nullptr;
  Interval alphaIv_, betaIv_;
  TerminalGains gains_;
};

}  // namespace wmr::widgets
