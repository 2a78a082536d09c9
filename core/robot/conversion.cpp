#include "core/robot/conversion.hpp"

#include <cctype>
#include <cmath>
#include <stdexcept>

namespace wmr::pioneer {

std::string toLower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::optional<ConversionFactors> ConversionFactors::forSubclass(std::string_view subclass) {
  const std::string s = toLower(subclass);
  ConversionFactors f;  // the p3at column
  if (s == "p3at") return f;
  if (s == "p3at-sh") {
    f.distConv = 1.0;  // ARCOS P3-AT counts whole millimetres
    return f;
  }
  return std::nullopt;
}

void ConversionFactors::validate() const {
  const auto check = [](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0.0))
      throw std::invalid_argument(std::string("conversion factor ") + name +
                                  " must be a positive number");
  };
  check(distConv, "DistConvFactor");
  check(angleConv, "AngleConvFactor");
  check(velConv, "VelConvFactor");
  check(rangeConv, "RangeConvFactor");
  check(diffConv, "DiffConvFactor");
  check(vel2Divisor, "Vel2Divisor");
}

}  // namespace wmr::pioneer
