#include "core/experiment/study/study_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>

namespace wmr::study {

namespace {

constexpr double kPi = std::numbers::pi;
const char* const kPiSign = "\u03c0";
const char* const kMinus = "\u2212";

std::string plain(double v, int digits) {
  if (std::abs(v) < 1e-12) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  std::string t = buf;
  if (t.front() == '-') t.replace(0, 1, kMinus);
  // "1e-05" -> "1e-5"
  if (const std::size_t e = t.find('e'); e != std::string::npos) {
    std::string exp = t.substr(e + 1);
    const bool neg = exp[0] == '-';
    exp.erase(0, 1);
    exp.erase(0, std::min(exp.find_first_not_of('0'), exp.size() - 1));
    t = t.substr(0, e) + "e" + (neg ? "-" : "") + exp;
  }
  return t;
}

// The multiples of `step` in [lo, hi], a little slack at the ends for rounding.
std::vector<double> multiples(double lo, double hi, double step) {
  std::vector<double> out;
  const double slack = 1e-9 * step;
  const double first = std::ceil((lo - slack) / step), last = std::floor((hi + slack) / step);
  if (last - first > 1000) return std::vector<double>(1001, 0.0);  // far too many: a count only
  for (double k = first; k <= last; ++k) out.push_back(k * step);
  return out;
}

// The finest 1-2-5 step whose multiples in [lo, hi] number at most `most`.
std::vector<double> roundLinear(double lo, double hi, int most, double smallest) {
  const double span = hi - lo;
  if (!(span > 0.0)) return {lo};
  double decade = std::pow(10.0, std::floor(std::log10(span / most)) - 1);
  for (int i = 0; i < 12; ++i, decade *= 10.0)
    for (double m : {1.0, 2.0, 5.0}) {
      const double step = m * decade;
      if (step < smallest) continue;
      std::vector<double> v = multiples(lo, hi, step);
      if (int(v.size()) <= most) return v;
    }
  return {lo, hi};
}

// Decades or 1-2-5 of each decade in [lo, hi] (lo > 0), at most `most`; fewer than three
// such values on a narrow range: round linear values.
std::vector<double> roundLog(double lo, double hi, int most, double smallest) {
  std::vector<double> v125, decades;
  for (int k = int(std::floor(std::log10(lo))) - 1; k <= int(std::ceil(std::log10(hi))) + 1; ++k)
    for (double m : {1.0, 2.0, 5.0}) {
      const double x = m * std::pow(10.0, k);
      if (x < lo * (1 - 1e-9) || x > hi * (1 + 1e-9) || x < smallest) continue;
      v125.push_back(x);
      if (m == 1.0) decades.push_back(x);
    }
  if (int(v125.size()) <= most) {
    if (v125.size() >= 3) return v125;
    std::vector<double> lin = roundLinear(lo, hi, most, smallest);
    return lin.size() > v125.size() ? lin : v125;
  }
  for (std::size_t stride = 1; stride <= decades.size(); ++stride) {
    std::vector<double> v;
    for (std::size_t i = 0; i < decades.size(); i += stride) v.push_back(decades[i]);
    if (int(v.size()) <= most) return v;
  }
  return {lo, hi};
}

// Headings: multiples of pi/d, the finest that fits; a span below pi/12 in round degrees
// (`degrees` set).
std::vector<double> roundAngles(double lo, double hi, int most, bool& degrees) {
  std::vector<double> best;
  for (double d : {0.5, 1.0, 2.0, 4.0, 6.0, 12.0}) {
    std::vector<double> v = multiples(lo, hi, kPi / d);
    if (int(v.size()) > most) break;
    best = std::move(v);
  }
  degrees = best.size() < 2;
  if (!degrees) return best;
  std::vector<double> deg = roundLinear(lo * 180 / kPi, hi * 180 / kPi, most, 0.0);
  for (double& x : deg) x *= kPi / 180;
  return deg;
}

std::string degreeText(double rad) { return plain(rad * 180 / kPi, 4) + "\u00b0"; }

}  // namespace

bool isAngle(Param p) { return info(p).unit == "rad"; }

std::string angleText(double rad) {
  const double twelfths = rad / (kPi / 12);
  const double k = std::round(twelfths);
  if (std::abs(twelfths - k) < 1e-9 * std::max(1.0, std::abs(k))) {
    if (k == 0) return "0";
    int num = int(std::abs(k)), den = 12;
    const int g = std::gcd(num, den);
    num /= g;
    den /= g;
    std::string t = k < 0 ? kMinus : "";
    if (num != 1) t += std::to_string(num);
    t += kPiSign;
    if (den != 1) {
      t += '/';
      t += std::to_string(den);
    }
    return t;
  }
  return degreeText(rad);
}

std::string valueText(Param p, double v) { return isAngle(p) ? angleText(v) : plain(v, 4); }

std::vector<AxisTick> axisTicks(const StudyAxis& a, int most) {
  most = std::max(2, most);
  std::vector<AxisTick> out;
  const int n = int(a.values.size());
  if (n == 0) return out;
  const auto [minIt, maxIt] = std::minmax_element(a.values.begin(), a.values.end());
  const double lo = *minIt, hi = *maxIt;
  // A short list: every value the user listed, at its own cell.
  if (n == 1 || (a.scale == AxisScale::List && n <= most)) {
    for (int i = 0; i < n; ++i) out.push_back({double(i), valueText(a.param, a.values[std::size_t(i)])});
    return out;
  }
  const double smallest = info(a.param).integer ? 1.0 : 0.0;
  std::vector<double> values;
  bool degrees = false;
  if (isAngle(a.param)) values = roundAngles(lo, hi, most, degrees);
  else if (a.scale == AxisScale::Log) values = roundLog(lo, hi, most, smallest);
  else values = roundLinear(lo, hi, most, smallest);
  if (values.size() < 2) values = {lo, hi};
  for (double v : values) out.push_back({a.indexOf(v), degrees ? degreeText(v) : valueText(a.param, v)});
  return out;
}

}  // namespace wmr::study
