#pragma once
// Numbers as a person reads them, in the CLI's output, the logs' comment lines and the app:
// no "-0.000" for a value that rounds to zero, no 8.9e-16 for rounding noise, and times
// with the digits that tell them apart. Machine-read cells (CSV values, JSON) keep their
// shortest round-trip form and do not pass through here.
#include <string>

namespace wmr {

// v with `decimals` digits after the point; a value that rounds to zero reads unsigned
// ("0.000", never "-0.000"). Not finite: "nan", "inf", "-inf".
std::string fixedText(double v, int decimals);

// v with at most `digits` significant digits (the shorter of fixed and exponent form); below
// `zero` in magnitude (rounding noise of a quantity of order one) it reads "0".
std::string significantText(double v, int digits = 6, double zero = 1e-12);

// A time in milliseconds, without its unit: two decimals from 1 ms up ("45.23"), three
// significant digits below ("0.142", "0.00142"), so that a time of microseconds never reads
// "0.00". The CLI's summary and the app's metrics show solve times C through it.
std::string millisecondsText(double ms);

}  // namespace wmr
