#pragma once
// The Ipopt options every NMPC solve uses, set on an application before Initialize().
#include <IpIpoptApplication.hpp>

#include "core/nmpc/solver_options.hpp"

namespace wmr::nmpc {

void applyCommonOptions(Ipopt::IpoptApplication& app, const SolverOptions& options);

}  // namespace wmr::nmpc
