#pragma once
// (17a), (17b) and (18) as equations set in rich text (subscripts, superscripts and Unicode,
// no ASCII "alpha^2"), each with one sentence of what it means for the robot, the current
// margin with its sign, and the weight or gain to move when it fails (core's remedies).
#include <QLabel>
#include <optional>
#include <vector>

#include "core/stability/conditions.hpp"
#include "core/stability/remedies.hpp"

namespace wmr::widgets {

enum class Condition { C17a, C17b, C18 };

// The equation as HTML, e.g. "α − q<sub>11</sub> − r<sub>11</sub> α<sup>2</sup> ≥ q<sub>22</sub>".
QString equationHtml(Condition c);
// What the condition asks of the robot, in one plain sentence.
QString meaningText(Condition c);
// A margin with its sign: "+0.25", "−0.01", "0".
QString signedText(double v);
// "raise alpha to 4", "lower r11 to 0.1111", "lowering q33 alone cannot do it": each number
// rounded so that it makes the condition hold (a gain into `gainInterval`).
QString remedyText(const Remedy& r, const Interval& gainInterval);

class ConditionNote : public QLabel {
  Q_OBJECT
 public:
  explicit ConditionNote(Condition c, QWidget* parent = nullptr);

  // (17a) or (17b) evaluated, with the moves that make it hold when it fails.
  void setCheck(const ConditionCheck& check, const std::vector<Remedy>& remedies,
                const Interval& gainInterval = {});
  // The condition cannot be evaluated: `why` names the field that is wrong.
  void setUnknown(const QString& why);
  // (18) at the predicted terminal state of the latest solve of a region run; none before
  // a run or when the solve failed.
  void setRegion(const std::optional<RegionMembership>& m);

  Condition condition() const { return condition_; }

 private:
  void compose(const QString& status);
  Condition condition_;
};

}  // namespace wmr::widgets
