#pragma once
// How far a map's values spread, against the metric's noise floor (study_metrics.hpp): a
// map whose cells differ by less than what the solver leaves unsolved shows one value, not
// bands of rounding noise. The map, the CLI's --png, its stderr and its JSON say so in the
// same words.
#include <string>
#include <vector>

#include "core/experiment/study/study.hpp"
#include "core/util/json_io.hpp"

namespace wmr::study {

struct MetricSpread {
  int cells = 0;   // finished cells with a finite value in the lane shown
  int total = 0;   // cells of the study
  double lo = 0.0, hi = 0.0;  // their smallest and largest value
  double floor = 0.0;         // the noise floor for the study's solver, in the metric's unit
  // Two or more cells, all within the noise floor of each other.
  bool constant() const { return cells >= 2 && hi - lo <= floor; }
};

MetricSpread spreadOf(const StudyConfig& c, const std::vector<CellResult>& cells, const MetricInfo& m,
                      int lane);

// "ye_mm: constant within 0.001 mm, the solver's tolerance (all 9 cells 6e-11 to 1.4e-10 mm)",
// "failures: the same in all 9 cells (0 steps)"; empty when the values are not constant.
std::string constantText(const MetricSpread& s, const MetricInfo& m);
// "ye_mm from -3.1 to 42 mm over 9 cells", or constantText when constant.
std::string spreadText(const MetricSpread& s, const MetricInfo& m);
// A value as a caption prints it: two significant digits, exponents without padding (1e-6).
std::string shortNumber(double v);

// {"cells", "lo", "hi", "noise_floor", "constant"}.
json::Ordered toJson(const MetricSpread& s);

}  // namespace wmr::study
