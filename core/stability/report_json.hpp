#pragma once
// The stability report as JSON, for `wmr-nmpc-cli conditions --json` and run records.
#include "core/stability/conditions.hpp"
#include "core/util/json_io.hpp"

namespace wmr {

json::Ordered toJson(const StabilityReport& r);
json::Ordered toJson(const RegionMembership& m);

}  // namespace wmr
