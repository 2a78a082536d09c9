#include "core/experiment/study/study_spread.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

namespace wmr::study {

MetricSpread spreadOf(const StudyConfig& c, const std::vector<CellResult>& cells, const MetricInfo& m,
                      int lane) {
  MetricSpread s;
  s.total = c.cells();
  for (const CellResult& r : cells) {
    if (!r.done || !r.error.empty() || lane < 0 || lane >= int(r.lanes.size())) continue;
    const double v = m.value(r.lanes[std::size_t(lane)]);
    if (!std::isfinite(v)) continue;
    s.lo = s.cells == 0 ? v : std::min(s.lo, v);
    s.hi = s.cells == 0 ? v : std::max(s.hi, v);
    ++s.cells;
  }
  s.floor = noiseFloor(m, c.base.solver.tolerance, std::max(std::abs(s.lo), std::abs(s.hi)));
  return s;
}

std::string shortNumber(double v) {
  if (v == 0.0) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", v);
  // Hundreds to a million as plain numbers (350, not 3.5e+02), still two digits' precision.
  if (std::abs(v) >= 100.0 && std::abs(v) < 1e6) std::snprintf(buf, sizeof buf, "%.0f", std::strtod(buf, nullptr));
  std::string t = buf;
  // "1e-06" -> "1e-6", "2e+07" -> "2e7"
  const std::size_t e = t.find('e');
  if (e == std::string::npos) return t;
  std::string mant = t.substr(0, e), exp = t.substr(e + 1);
  const bool neg = exp[0] == '-';
  exp.erase(0, exp[0] == '-' || exp[0] == '+' ? 1 : 0);
  exp.erase(0, std::min(exp.find_first_not_of('0'), exp.size() - 1));
  return mant + "e" + (neg ? "-" : "") + exp;
}

namespace {

std::string withUnit(const std::string& number, const MetricInfo& m) {
  return m.unit.empty() ? number : number + " " + std::string(m.unit);
}

std::string cellsText(const MetricSpread& s) {
  return s.cells == s.total ? "all " + std::to_string(s.cells) + " cells"
                            : "the " + std::to_string(s.cells) + " cells so far";
}

}  // namespace

std::string constantText(const MetricSpread& s, const MetricInfo& m) {
  if (!s.constant()) return {};
  const std::string name(m.name);
  if (s.hi == s.lo) return name + ": the same in " + cellsText(s) + " (" + withUnit(shortNumber(s.lo), m) + ")";
  return name + ": constant within " + withUnit(shortNumber(s.floor), m) +
         (m.perTolerance > 0.0 ? ", the solver's tolerance" : ", rounding") + " (" + cellsText(s) + " " +
         shortNumber(s.lo) + " to " + withUnit(shortNumber(s.hi), m) + ")";
}

std::string spreadText(const MetricSpread& s, const MetricInfo& m) {
  if (s.cells == 0) return std::string(m.name) + ": no finished cell";
  if (s.constant()) return constantText(s, m);
  return std::string(m.name) + " from " + shortNumber(s.lo) + " to " + withUnit(shortNumber(s.hi), m) +
         " over " + std::to_string(s.cells) + (s.cells == 1 ? " cell" : " cells");
}

json::Ordered toJson(const MetricSpread& s) {
  json::Ordered j = {{"cells", s.cells}};
  if (s.cells > 0) {
    j["lo"] = s.lo;
    j["hi"] = s.hi;
  }
  j["noise_floor"] = s.floor;
  j["constant"] = s.constant();
  return j;
}

}  // namespace wmr::study
