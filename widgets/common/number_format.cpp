#include "widgets/common/number_format.hpp"

#include <algorithm>
#include <cmath>

namespace wmr::widgets {

QString fixedText(double v, int decimals) {
  QString s = QString::number(v, 'f', decimals);
  // "-0.0": the sign of a value that shows as zero tells the reader nothing.
  if (s.startsWith('-') && s.mid(1).toDouble() == 0.0) s.remove(0, 1);
  return s;
}

QString significantText(double v, int digits, double zero) {
  if (std::abs(v) < zero) return QStringLiteral("0");
  return QString::number(v, 'g', digits);
}

double roundToResolution(double v, double resolution, double lo, double hi) {
  if (!std::isfinite(v) || !(resolution > 0.0)) return v;
  // The coarsest power of ten at or below the resolution: the value keeps the digits a
  // pixel can tell apart, and no more.
  const int decimals = std::max(0, -int(std::floor(std::log10(resolution))));
  // Through the decimal text, so that 0.478 is the double nearest 0.478, not 0.478 + 4e-17.
  const double r = QString::number(v, 'f', decimals).toDouble();
  return std::clamp(r, std::min(lo, hi), std::max(lo, hi));
}

}  // namespace wmr::widgets
