#include "widgets/common/number_format.hpp"

#include <algorithm>
#include <cmath>

#include "core/util/number_text.hpp"

namespace wmr::widgets {

// core's, so that the app and the CLI print a number alike.
QString fixedText(double v, int decimals) { return QString::fromStdString(wmr::fixedText(v, decimals)); }

QString significantText(double v, int digits, double zero) {
  return QString::fromStdString(wmr::significantText(v, digits, zero));
}

QString millisecondsText(double ms) { return QString::fromStdString(wmr::millisecondsText(ms)); }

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
