#include "core/util/number_text.hpp"

#include <cmath>
#include <cstdio>

namespace wmr {

std::string fixedText(double v, int decimals) {
  char buf[352];  // 1e308 in fixed form with its decimals
  std::snprintf(buf, sizeof buf, "%.*f", decimals < 0 ? 0 : decimals, v);
  std::string s = buf;
  // "-0.000": the sign of a value that shows as zero tells the reader nothing.
  if (!s.empty() && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string significantText(double v, int digits, double zero) {
  if (std::abs(v) < zero) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits < 1 ? 1 : digits, v);
  return buf;
}

std::string millisecondsText(double ms) {
  if (!std::isfinite(ms) || std::abs(ms) >= 1.0 || ms == 0.0) return fixedText(ms, 2);
  // Three significant digits: the decimals that reach the third one.
  const int decimals = 2 - int(std::floor(std::log10(std::abs(ms))));
  return fixedText(ms, decimals);
}

}  // namespace wmr
