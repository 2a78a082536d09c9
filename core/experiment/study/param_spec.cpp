#include "core/experiment/study/param_spec.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace wmr::study {

namespace {

double parseNumber(std::string_view s, std::string_view what, std::string_view whole) {
  double d = 0.0;
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, d);
  if (s.empty() || ec != std::errc() || p != end || !std::isfinite(d))
    throw StudyError(std::string("'") + std::string(whole) + "': " + std::string(what) +
                     " must be a number, got '" + std::string(s) + "'");
  return d;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = s.find(sep, start);
    out.push_back(s.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
    if (at == std::string_view::npos) return out;
    start = at + 1;
  }
}

}  // namespace

std::vector<double> rangeValues(double lo, double hi, int count, bool log) {
  std::vector<double> v(std::size_t(std::max(count, 0)));
  if (count == 1) v[0] = lo;
  for (int i = 0; i < count && count > 1; ++i) {
    const double f = double(i) / (count - 1);
    v[std::size_t(i)] = log ? std::exp(std::log(lo) + f * (std::log(hi) - std::log(lo)))
                            : lo + f * (hi - lo);
  }
  if (count > 1) {
    v.front() = lo;
    v.back() = hi;
  }
  return v;
}

StudyAxis parseAxis(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos)
    throw StudyError("'" + std::string(text) +
                     "': write NAME=LO:HI:COUNT, NAME=log:LO:HI:COUNT or NAME=V1,V2,...");
  const std::string_view name = text.substr(0, eq);
  const std::string_view spec = text.substr(eq + 1);
  const auto param = findParam(name);
  if (!param)
    throw StudyError("unknown parameter '" + std::string(name) + "'; the parameters are " +
                     paramNames());
  StudyAxis a;
  a.param = *param;
  const ParamInfo& pi = info(a.param);
  if (spec.empty()) throw StudyError("'" + std::string(text) + "': no values after '='");

  if (spec.find(':') != std::string_view::npos) {
    std::vector<std::string_view> parts = split(spec, ':');
    const bool log = parts.front() == "log";
    if (log) parts.erase(parts.begin());
    if (parts.size() != 3)
      throw StudyError("'" + std::string(text) + "': a range is LO:HI:COUNT or log:LO:HI:COUNT");
    const double lo = parseNumber(parts[0], "LO", text);
    const double hi = parseNumber(parts[1], "HI", text);
    const double countD = parseNumber(parts[2], "COUNT", text);
    if (countD != std::round(countD) || countD < 1 || countD > kMaxAxisPoints)
      throw StudyError("'" + std::string(text) + "': COUNT must be a whole number in [1, " +
                       std::to_string(kMaxAxisPoints) + "]");
    const int count = int(countD);
    if (log && !(lo > 0.0 && hi > 0.0))
      throw StudyError("'" + std::string(text) + "': a log range needs LO > 0 and HI > 0");
    if (count > 1 && lo == hi)
      throw StudyError("'" + std::string(text) + "': LO and HI are equal; a single value is NAME=V");
    a.scale = log ? AxisScale::Log : AxisScale::Linear;
    a.values = rangeValues(lo, hi, count, log);
    if (pi.integer) {
      for (double& v : a.values) v = std::round(v);
      for (std::size_t i = 1; i < a.values.size(); ++i)
        if (a.values[i] == a.values[i - 1])
          throw StudyError("'" + std::string(text) + "': " + std::string(pi.name) +
                           " takes whole numbers, and " + std::to_string(count) +
                           " of them do not fit between LO and HI (" + number(a.values[i]) +
                           " twice)");
    }
  } else {
    a.scale = AxisScale::List;
    for (std::string_view item : split(spec, ',')) a.values.push_back(parseNumber(item, "each value", text));
    if (int(a.values.size()) > kMaxAxisPoints)
      throw StudyError("'" + std::string(text) + "': more than " + std::to_string(kMaxAxisPoints) + " values");
    std::vector<double> sorted = a.values;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw StudyError("'" + std::string(text) + "': a value is listed twice");
    a.values = sorted;  // a map's axis runs one way
  }
  // Each value must be one the parameter can take; a base scenario's own checks (a goal
  // heading on a tracking scenario) come when the study is made.
  for (double v : a.values) {
    CellSettings probe;
    if (auto e = apply(probe, a.param, v))
      throw StudyError("'" + std::string(text) + "': " + *e);
  }
  return a;
}

std::string StudyAxis::text() const {
  const ParamInfo& pi = info(param);
  std::string out = std::string(pi.name) + "=";
  if (scale == AxisScale::List) {
    for (std::size_t i = 0; i < values.size(); ++i) out += (i ? "," : "") + number(values[i]);
    return out;
  }
  if (scale == AxisScale::Log) out += "log:";
  return out + number(values.front()) + ":" + number(values.back()) + ":" +
         std::to_string(values.size());
}

namespace {
double forward(const StudyAxis& a, double v) { return a.scale == AxisScale::Log ? std::log(v) : v; }
double backward(const StudyAxis& a, double u) { return a.scale == AxisScale::Log ? std::exp(u) : u; }
}  // namespace

double StudyAxis::indexOf(double value) const {
  const int n = int(values.size());
  if (n == 1) return 0.0;
  const double u = forward(*this, value);
  // The segment that holds u (the grid is monotone, increasing or decreasing).
  int i = 0;
  const bool up = values.back() > values.front();
  while (i < n - 2 && (up ? u > forward(*this, values[std::size_t(i) + 1])
                          : u < forward(*this, values[std::size_t(i) + 1])))
    ++i;
  const double u0 = forward(*this, values[std::size_t(i)]);
  const double u1 = forward(*this, values[std::size_t(i) + 1]);
  return i + (u - u0) / (u1 - u0);
}

double StudyAxis::valueAt(double index) const {
  const int n = int(values.size());
  if (n == 1) return values.front();
  const int i = std::clamp(int(std::floor(index)), 0, n - 2);
  const double u0 = forward(*this, values[std::size_t(i)]);
  const double u1 = forward(*this, values[std::size_t(i) + 1]);
  return backward(*this, u0 + (index - i) * (u1 - u0));
}

}  // namespace wmr::study
