#pragma once
// A line edit for one number that validates as the user types. Its rule says what the
// number means (Q must be positive definite, so q11 > 0); an invalid entry turns the field
// red and error() says why in words, so that the window can disable Run and show it.
#include <QLineEdit>
#include <optional>

#include "core/scenario/limits.hpp"

namespace wmr::widgets {

struct NumberRule {
  enum class Bound { None, Positive, NonNegative, AtLeast, Within };
  Bound bound = Bound::None;
  double atLeast = 0.0;  // for Bound::AtLeast
  bool integer = false;
  QString why;           // appended to the message, e.g. "Q positive definite (13)"
  limits::Range range{0, 0};  // for Bound::Within: one of core's limits (limits.hpp)
  double scale = 1.0;         // the field shows range * scale (ms for a limit in s)

  static NumberRule any() { return {}; }
  static NumberRule positive(QString why) { return {Bound::Positive, 0.0, false, std::move(why)}; }
  static NumberRule nonNegative(QString why) {
    return {Bound::NonNegative, 0.0, false, std::move(why)};
  }
  static NumberRule integerAtLeast(int n, QString why) {
    return {Bound::AtLeast, double(n), true, std::move(why)};
  }
  // Inside one of core's limits, the same table the scenario files are read with.
  static NumberRule within(const limits::Range& r, QString why, bool integer = false,
                           double scale = 1.0) {
    return {Bound::Within, 0.0, integer, std::move(why), r, scale};
  }
};

class NumberField : public QLineEdit {
  Q_OBJECT
 public:
  NumberField(QString name, NumberRule rule, QWidget* parent = nullptr);

  // Shows v without emitting edited().
  void setValue(double v);
  // The parsed value, or nullopt when the text is not a valid entry.
  std::optional<double> value() const { return value_; }
  double valueOr(double fallback) const { return value_.value_or(fallback); }
  bool valid() const { return error_.isEmpty(); }
  QString error() const { return error_; }  // "q11: must be > 0 (...)", empty when valid
  const QString& name() const { return name_; }
  // A second check that needs other fields (v_min < v_max); empty clears it.
  void setExtraError(const QString& e);
  // The equation this field belongs to, kept in front of the error in the tooltip.
  void setHelp(const QString& help);
  // Why the field cannot be edited now (a paused run keeps dt): in the tooltip after the help;
  // empty clears it.
  void setLockNote(const QString& note);

 signals:
  void edited();  // every keystroke, valid or not

 private:
  void revalidate();
  void restyle();
  static QString unreadable(const QString& text);

  QString name_;
  NumberRule rule_;
  QString help_;
  QString lockNote_;
  QString ruleError_;
  QString extraError_;
  QString error_;
  std::optional<double> value_;
};

}  // namespace wmr::widgets
