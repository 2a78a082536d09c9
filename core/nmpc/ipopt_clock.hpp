#pragma once
// Core provides the CPU clock that Ipopt 3.11 reads around every task (Ipopt::CpuTime and
// Ipopt::SysTime, defined in ipopt_options.cpp, the file every solve links): libipopt's own
// versions make a getrusage system call each, 14-18 % of the median solve.
#include <cstdint>

namespace wmr::nmpc {

// How often Ipopt has read core's clock: a test checks that Ipopt's calls reach it.
std::uint64_t ipoptClockCalls();

}  // namespace wmr::nmpc
