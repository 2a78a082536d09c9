#pragma once
// One CSV log per run: a header row, SI units, one row per step. pandas reads it with
// read_csv(); PlotJuggler opens it with its CSV loader and `t` as the time column.
#include <ostream>
#include <string>
#include <vector>

#include "core/experiment/step_record.hpp"

namespace wmr {

// The header's column names, in order.
const std::vector<std::string>& csvColumns();
void writeCsvLog(std::ostream& os, const std::vector<StepRecord>& records);
// Throws std::runtime_error naming the path when it cannot be written.
void writeCsvLog(const std::string& path, const std::vector<StepRecord>& records);

}  // namespace wmr
