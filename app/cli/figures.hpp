#pragma once
// The figures of `reproduce` are the CLI's only use of Qt. A build with the GUI draws them
// (figures_qt.cpp, through widgets/report); a headless build, on a robot's PC without Qt,
// links figures_none.cpp and still writes every table and log.
#include <string>
#include <vector>

#include "core/experiment/reproduction.hpp"

namespace wmr::cli {

// Why this build cannot draw figures, in words; empty when it can.
std::string figuresUnavailable();

// Writes the figures like Figs. 2-5 into `dir` and returns the files written. Throws
// std::runtime_error when one cannot be saved, or when figuresUnavailable() is not empty.
std::vector<std::string> renderFigures(const Reproduction& r, const std::string& dir);

}  // namespace wmr::cli
