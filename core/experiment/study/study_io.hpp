#pragma once
// A study's table: CSV (one row per grid point and design, the finished cells only) and
// JSON, for the CLI's outputs and the app's export.
#include <ostream>
#include <string>
#include <vector>

#include "core/experiment/study/study.hpp"
#include "core/util/json_io.hpp"

namespace wmr::study {

std::vector<std::string> csvHeader(const StudyConfig& c);
void writeCsv(std::ostream& os, const StudyConfig& c, const std::vector<CellResult>& cells);
// Throws std::runtime_error naming the file when it cannot be written.
void writeCsv(const std::string& path, const StudyConfig& c, const std::vector<CellResult>& cells);

// Members in a fixed order (scenario, simulator, solver, axes, cells_total, cells_done,
// cells), each cell's as the CSV's columns.
json::Ordered toJson(const StudyConfig& c, const std::vector<CellResult>& cells);

}  // namespace wmr::study
