#include "widgets/editors/number_field.hpp"

#include <cerrno>
#include <cstdlib>

#include <QApplication>
#include <QLocale>
#include <cmath>

#include "widgets/common/view_style.hpp"
#include "widgets/editors/field_labels.hpp"

namespace wmr::widgets {

NumberField::NumberField(QString name, NumberRule rule, QWidget* parent)
    : QLineEdit(parent), name_(std::move(name)), rule_(std::move(rule)) {
  setObjectName(name_);
  setMinimumWidth(48);
  connect(this, &QLineEdit::textEdited, this, [this] {
    revalidate();
    emit edited();
  });
  revalidate();
}

// Shortest text that reads back as the same double, so that 0.125 stays "0.125".
static QString shortest(double v) {
  for (int p = 6; p <= 17; ++p) {
    const QString s = QString::number(v, 'g', p);
    if (s.toDouble() == v) return s;
  }
  return QString::number(v, 'g', 17);
}

void NumberField::setValue(double v) {
  setText(rule_.integer ? QString::number(std::llround(v)) : shortest(v));
  revalidate();
}

void NumberField::setExtraError(const QString& e) {
  if (e == extraError_) return;
  extraError_ = e;
  revalidate();
}

void NumberField::setHelp(const QString& help) {
  help_ = help;
  restyle();
}

// Why a text is no value, in the words of the problem: "1e-400" is a number, only too
// small for a double, and "nan" is one that is not finite.
QString NumberField::unreadable(const QString& text) {
  const QByteArray latin = text.toLatin1();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(latin.constData(), &end);
  const bool whole = end && *end == '\0' && end != latin.constData();
  if (whole && errno == ERANGE && std::abs(v) < 1.0)
    return tr("\"%1\" is too small for a double (below about 1e-308); type 0 for zero").arg(text);
  if (whole && errno == ERANGE)
    return tr("\"%1\" is too large for a double (above about 1.8e308)").arg(text);
  if (whole && !std::isfinite(v)) return tr("\"%1\" is not a finite number").arg(text);
  // Every number of the app takes the point, as files do, whatever the locale: a decimal
  // comma is said to be one, with the number it would have been.
  if (text.count(',') == 1 && !text.contains('.')) {
    QString pointed = text;
    pointed.replace(',', '.');
    bool ok = false;
    QLocale::c().toDouble(pointed, &ok);
    if (ok) return tr("\"%1\" has a decimal comma: use a point, %2").arg(text, pointed);
  }
  if (text.contains(','))
    return tr("\"%1\" is not a number: use a point for decimals and no separators").arg(text);
  return tr("\"%1\" is not a number").arg(text);
}

void NumberField::revalidate() {
  value_.reset();
  ruleError_.clear();
  const QString text = this->text().trimmed();
  bool ok = false;
  // The point, whatever the locale: a scenario typed as 0.125 means the same everywhere, and
  // "1,000" is refused rather than read as a thousand where it meant one.
  const double v = numberLocale().toDouble(text, &ok);
  if (text.isEmpty()) {
    ruleError_ = tr("empty");
  } else if (!ok || !std::isfinite(v)) {
    ruleError_ = unreadable(text);
  } else if (rule_.integer && v != std::round(v)) {
    ruleError_ = tr("must be a whole number");
  } else {
    switch (rule_.bound) {
      case NumberRule::Bound::None: break;
      case NumberRule::Bound::Positive:
        if (!(v > 0.0)) ruleError_ = tr("must be > 0");
        break;
      case NumberRule::Bound::NonNegative:
        if (v < 0.0) ruleError_ = tr("must be >= 0");
        break;
      case NumberRule::Bound::AtLeast:
        if (v < rule_.atLeast) ruleError_ = tr("must be >= %1").arg(rule_.atLeast);
        break;
      case NumberRule::Bound::Within: {
        const limits::Range& r = rule_.range;
        const double lo = r.lo * rule_.scale, hi = r.hi * rule_.scale;
        if (r.loOpen ? !(v > lo) : !(v >= lo))
          ruleError_ = (r.loOpen ? tr("must be > %1") : tr("must be >= %1")).arg(lo);
        else if (!(v <= hi))
          ruleError_ = tr("must be <= %1").arg(hi);
        break;
      }
    }
    if (!ruleError_.isEmpty() && !rule_.why.isEmpty()) ruleError_ += " (" + rule_.why + ")";
  }
  if (ruleError_.isEmpty()) value_ = v;
  const QString reason = !ruleError_.isEmpty() ? ruleError_ : extraError_;
  error_ = reason.isEmpty() ? QString() : fieldLabel(name_) + ": " + reason;
  restyle();
}

// A palette, not a style sheet: a sheet set before the first show and cleared later can
// leave its colour behind.
void NumberField::restyle() {
  QPalette p = QApplication::palette(this);
  if (!error_.isEmpty()) p.setColor(QPalette::Base, QColor(255, 224, 224));
  setPalette(p);
  QString tip = error_.isEmpty() ? help_ : help_ + "\n\n" + error_;
  if (!lockNote_.isEmpty()) tip += "\n\n" + lockNote_;
  setToolTip(tip);
}

void NumberField::setLockNote(const QString& note) {
  lockNote_ = note;
  restyle();
}

}  // namespace wmr::widgets
