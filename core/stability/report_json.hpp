#pragma once
// The stability report as JSON, for `wmr-nmpc-cli conditions --json` and run records.
#include "core/stability/conditions.hpp"
#include "core/util/json.hpp"

namespace wmr {

json::Value toJson(const StabilityReport& r);
json::Value toJson(const RegionMembership& m);

}  // namespace wmr
