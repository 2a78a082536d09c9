#pragma once
// A study's table: CSV (one row per grid point and design, the finished cells only) and
// JSON, for the CLI's outputs and the app's export.
#include <ostream>
#include <string>
#include <vector>

#include "core/experiment/study/study.hpp"
#include "core/util/json_io.hpp"

namespace wmr::study {

// `timing` false leaves out the metrics read off the wall clock (MetricInfo::timing), so that
// two runs of a study, on one process or many, resumed or not, write the same bytes.
std::vector<std::string> csvHeader(const StudyConfig& c, bool timing = true);
void writeCsv(std::ostream& os, const StudyConfig& c, const std::vector<CellResult>& cells, bool timing = true);
// Throws std::runtime_error naming the file when it cannot be written.
void writeCsv(const std::string& path, const StudyConfig& c, const std::vector<CellResult>& cells,
              bool timing = true);

// Members in a fixed order (scenario, simulator, solver, axes, cells_total, cells_done,
// cells), each cell's as the CSV's columns.
json::Ordered toJson(const StudyConfig& c, const std::vector<CellResult>& cells);

}  // namespace wmr::study
