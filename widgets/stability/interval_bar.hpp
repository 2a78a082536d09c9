#pragma once
// A horizontal bar that shows the admissible interval of a gain (alpha from (17a), beta
// from (17b)) on an axis, with the current value as a marker: green inside, red outside.
#include <QWidget>
#include <algorithm>
#include <cmath>

namespace wmr::widgets {

// A gain as the stability panel writes it, in its labels and on its bars: six significant
// digits, one rounding everywhere.
inline constexpr int kGainDigits = 6;
QString gainText(double v);

class IntervalBar : public QWidget {
  Q_OBJECT
 public:
  explicit IntervalBar(QWidget* parent = nullptr);

  // An empty interval is drawn as a hatched axis with the words "no admissible value".
  void setInterval(bool empty, double lo, double hi);
  void setValue(double v);
  // No interval can be computed (a weight or gain is not a valid number): the bar shows
  // none rather than the last one, and takes no clicks.
  void setUnknown();
  bool known() const { return known_; }
  double value() const { return value_; }
  bool intervalEmpty() const { return empty_; }
  double lo() const { return lo_; }
  double hi() const { return hi_; }
  // With the same rounding allowance as wmr::Interval::contains(): the ends are computed roots.
  bool valueInside() const {
    const double tol = 1e-9 * std::max(1.0, std::abs(value_));
    return known_ && !empty_ && value_ >= lo_ - tol && value_ <= hi_ + tol;
  }

  QSize sizeHint() const override { return {240, 34}; }
  QSize minimumSizeHint() const override { return {120, 30}; }

 signals:
  // Emitted when the user clicks on the bar: the value under the cursor, so a click
  // inside the green part puts the gain inside its interval.
  void valuePicked(double v);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* e) override;

 private:
  void axisRange(double& a, double& b) const;
  bool known_ = true;
  bool empty_ = true;
  double lo_ = 0.0, hi_ = 0.0, value_ = 0.0;
};

}  // namespace wmr::widgets
