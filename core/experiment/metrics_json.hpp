#pragma once
#include "core/experiment/metrics.hpp"
#include "core/util/json_io.hpp"

namespace wmr {

json::Ordered toJson(const Summary& s);
// The metrics of one run with its scenario's name and design, for --json outputs.
json::Ordered metricsToJson(const Scenario& s, const RunOutcome& out, const RunMetrics& m);

}  // namespace wmr
