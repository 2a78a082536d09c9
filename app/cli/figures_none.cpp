// A build without Qt (WMR_BUILD_GUI=OFF): reproduce writes its tables and logs, no figures.
#include <stdexcept>

#include "app/cli/figures.hpp"

namespace wmr::cli {

std::string figuresUnavailable() {
  return "this wmr-nmpc-cli was built without Qt (WMR_BUILD_GUI=OFF), and Qt draws them";
}

std::vector<std::string> renderFigures(const Reproduction&, const std::string&) {
  throw std::runtime_error("no figures: " + figuresUnavailable());
}

void renderStudyMap(const study::StudyConfig&, const std::vector<study::CellResult>&,
                    const std::string&, int, const std::string&) {
  throw std::runtime_error("no map: " + figuresUnavailable());
}

void renderRobustnessMap(const study::RobustnessConfig&, const std::vector<Pose>&,
                         const std::vector<std::optional<study::RobustnessLoop>>&, const std::string&) {
  throw std::runtime_error("no map: " + figuresUnavailable());
}

}  // namespace wmr::cli
