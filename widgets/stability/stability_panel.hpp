#pragma once
// The stability panel: (17a) and (17b) with their numbers, the admissible alpha and beta
// intervals as bars with the current values and a button each that moves the gain into
// its interval, and region (18) with the predicted terminal error of a run.
#include <QWidget>

#include "core/stability/conditions.hpp"

class QLabel;
class QPushButton;

namespace wmr::widgets {

class ConditionNote;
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

  // The weights and gains as the fields read, NaN for a field that does not parse, with the
  // fields' own errors: each condition and interval is shown when its own inputs are valid,
  // and one that is not blames the field that is wrong (`fieldErrors` starts with its name).
  void evaluate(const Weights& w, const TerminalGains& g, const QStringList& fieldErrors = {});
  void setReport(const StabilityReport& r, const TerminalGains& g);
  // Nothing can be evaluated (no value at all): both conditions and bars say so.
  void setInvalid(const QStringList& errors);

  ConditionsTable* conditions() const { return table_; }
  IntervalBar* alphaBar() const { return alphaBar_; }
  IntervalBar* betaBar() const { return betaBar_; }
  RegionView* region() const { return region_; }
  QPushButton* alphaFix() const { return alphaFix_; }
  QPushButton* betaFix() const { return betaFix_; }
  QString summary() const;
  ConditionNote* note17a() const { return note17a_; }
  ConditionNote* note17b() const { return note17b_; }
  QString alphaText() const;
  QString betaText() const;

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
  ConditionNote* note17a_ = nullptr;
  ConditionNote* note17b_ = nullptr;
  Interval alphaIv_, betaIv_;
  TerminalGains gains_;
};

}  // namespace wmr::widgets
