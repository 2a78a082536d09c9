#pragma once
// One swept parameter as a user writes it: "q22=log:0.5:20:16" (16 values spaced evenly
// in log between 0.5 and 20), "alpha=1:30:16" (16 values spaced evenly, ends included) or a
// list "N=10,20,30" (a single value is a list of one).
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/experiment/study/study_param.hpp"

namespace wmr::study {

// A study that cannot be made as written; what() names the parameter and what is wrong,
// in words the CLI prints after the flag.
struct StudyError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

enum class AxisScale { List, Linear, Log };

struct StudyAxis {
  Param param = study::param("q22");
  AxisScale scale = AxisScale::List;
  std::vector<double> values;  // the grid, strictly monotone for ranges

  std::string text() const;    // back to "q22=log:0.5:20:16"
  // Position of a value on the axis in cell units (cell i spans [i - 0.5, i + 0.5]):
  // linear between neighbouring grid values (in log for a log axis), extrapolated from the
  // ends; and back. For drawing a curve of parameter values over a map of cells.
  double indexOf(double value) const;
  double valueAt(double index) const;
};

inline constexpr int kMaxAxisPoints = 1000;
inline constexpr int kMaxStudyCells = 100000;

// Parses "name=spec". Throws StudyError for an unknown name (listing the known ones), a
// malformed spec, fewer than one or more than kMaxAxisPoints values, a log range with an
// end <= 0, repeated values, and values outside what the parameter may take (checked
// against limits::, the table of the scenario files).
StudyAxis parseAxis(std::string_view text);

// The grid values of a range: `count` values from lo to hi, evenly spaced (in log when
// `log`), the ends exact.
std::vector<double> rangeValues(double lo, double hi, int count, bool log);

}  // namespace wmr::study
