#pragma once
// The ticks of a study map's axis: round values (1-2-5 steps; decades or 1-2-5 on a log
// axis) placed where they fall between the cells, headings in fractions of pi (or degrees
// on a span narrower than pi/12), and a list of a few values labelled cell by cell, since
// those are the values the user chose. Plain text (UTF-8), so that the app's map and the
// CLI's --png label the same ticks.
#include <string>
#include <vector>

#include "core/experiment/study/param_spec.hpp"

namespace wmr::study {

struct AxisTick {
  double index = 0.0;  // in cell units (StudyAxis::indexOf)
  std::string label;
};

// At most `most` ticks (at least 2), inside the grid's values.
std::vector<AxisTick> axisTicks(const StudyAxis& a, int most);

// A parameter in radians (a heading): its ticks and values read in pi or degrees.
bool isAngle(Param p);
// "3π/4" for a multiple of π/12, "87.5°" otherwise: an angle as a map labels it.
std::string angleText(double rad);
// A value of `p` as a tick or a readout shows it: angles by angleText, others in at most
// four significant digits.
std::string valueText(Param p, double v);

}  // namespace wmr::study
