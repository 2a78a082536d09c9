#pragma once
// Numbers as a reader wants them: no "-0.0" for a value that rounds to zero, no 8.9e-16 for
// rounding noise, and a value picked with the mouse rounded to what a pixel can mean.
#include <QString>

namespace wmr::widgets {

// v with `decimals` digits after the point; a value that rounds to zero reads "0.0", unsigned.
QString fixedText(double v, int decimals);

// v with `digits` significant digits; below `zero` in magnitude (rounding noise of a
// quantity of order one) it reads "0".
QString significantText(double v, int digits = 6, double zero = 1e-12);

// A solve time in ms, without its unit: "45.23", "0.00142" (core/util/number_text.hpp).
QString millisecondsText(double ms);

// The shortest decimal in [lo, hi] near v with at most `resolution` / 10 of error: what a
// click on a bar `resolution` wide per pixel picks.
double roundToResolution(double v, double resolution, double lo, double hi);

}  // namespace wmr::widgets
