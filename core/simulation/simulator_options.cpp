#include "core/simulation/simulator_options.hpp"

#include <sstream>

namespace wmr {

std::string SimulatorOptions::describe() const {
  std::ostringstream os;
  const char* sep = "";
  const auto add = [&](bool on, const auto& what) {
    if (!on) return;
    os << sep << what;
    sep = ", ";
  };
  if (noise) {
    std::ostringstream n;
    n << "noise " << noisePosition * 1000 << " mm/" << noiseHeading << " rad";
    add(true, n.str());
  }
  add(actuationDelay, "one-step delay");
  add(accelerationLimits, "acceleration limits");
  add(slip, "slip");
  add(quantization, "quantisation");
  const std::string s = os.str();
  return s.empty() ? "ideal" : s;
}

}  // namespace wmr
