#pragma once
// Serves Ipopt's MA27 entry points with the KKT factorisation of core/nmpc/kkt_ldl.hpp.

namespace wmr::nmpc {

// Hands the MA27 routines to Ipopt's HSL loader (LSL_setMA27) once per process; after it
// Ipopt's linear_solver "ma27" runs on ldl:: instead of a shared HSL library.
void registerKktLdlAsMa27();

}  // namespace wmr::nmpc
