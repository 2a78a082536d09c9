#pragma once
// What a user's Ipopt options file may set (docs/reliability.md, "Ipopt options files").
// A file may come from a scenario file or be named by hand, so it gets no more power than a
// setting of the app: it may tune how Ipopt solves the problem, never write a file, load a
// library, change where output goes, change the problem, make "solved" mean less, choose a
// linear solver this Ipopt does not have, or take a choice that core makes per solve.
#include <optional>
#include <string>

#include "core/nmpc/ipopt_options.hpp"

namespace wmr::nmpc {

// Why `option` (already known to Ipopt and typed) may not come from a user's file, in a
// phrase that follows "option NAME VALUE is refused: "; nullopt when it may.
std::optional<std::string> refusalOf(const IpoptOption& option);

// The largest convergence tolerance a file may set (tol and the feasibility and
// complementarity tolerances; dual_inf_tol keeps Ipopt's default of 1 as its bound).
inline constexpr double kLoosestFileTolerance = 1e-2;

}  // namespace wmr::nmpc
