#pragma once
// The figures of `reproduce` and the maps of `sweep --png` and `robustness --png` are the CLI's only use of Qt. A build with the GUI draws them
// (figures_qt.cpp, through widgets/report); a headless build, on a robot's PC without Qt,
// links figures_none.cpp and still writes every table and log.
#include <string>
#include <vector>

#include "core/experiment/reproduction.hpp"
#include "core/experiment/study/robustness.hpp"
#include "core/experiment/study/study.hpp"

namespace wmr::cli {

// Why this build cannot draw figures, in words; empty when it can.
std::string figuresUnavailable();

// Writes the figures like Figs. 2-5 into `dir` and returns the files written. Throws
// std::runtime_error when one cannot be saved, or when figuresUnavailable() is not empty.
std::vector<std::string> renderFigures(const Reproduction& r, const std::string& dir);

// The heat map of a study's metric for the design in lane `lane`, with its colour bar, the
// axes' units and the boundary of (17), saved as a PNG at `path`. Throws std::runtime_error
// like renderFigures().
void renderStudyMap(const study::StudyConfig& c, const std::vector<study::CellResult>& cells,
                    const std::string& metric, int lane, const std::string& path);

// The map of a robustness study's starts, coloured by outcome (widgets/study/robustness_map).
void renderRobustnessMap(const study::RobustnessConfig& c, const std::vector<Pose>& starts,
                         const std::vector<std::optional<study::RobustnessLoop>>& loops, const std::string& path);

}  // namespace wmr::cli
