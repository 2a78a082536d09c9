#pragma once
// The robot's unit conversion factors (§4 "P3-AT conversion factors"). Which column
// applies is decided by the subclass the robot names in its SYNC2 reply.
#include <optional>
#include <string>
#include <string_view>

namespace wmr::pioneer {

struct ConversionFactors {
  double distConv = 0.465;     // mm per position unit (p3at; 1.0 for p3at-sh)
  double angleConv = 0.001534;  // rad per angle unit, 4096 units per turn (§9)
  double velConv = 1.0;        // mm/s per wheel velocity unit
  double rangeConv = 1.0;      // mm per sonar unit
  double diffConv = 0.0034;    // rad/s per mm/s of (right - left)/2
  double vel2Divisor = 20.0;   // mm/s per VEL2 unit

  // The built-in factors for a subclass (compared lower-case, as ARIA does), nullopt for
  // a robot whose factors we do not know: the caller must then supply them.
  static std::optional<ConversionFactors> forSubclass(std::string_view subclass);
  // Throws std::invalid_argument naming the first factor that is not finite and > 0.
  void validate() const;
};

std::string toLower(std::string_view s);

}  // namespace wmr::pioneer
