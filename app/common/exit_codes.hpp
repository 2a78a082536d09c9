#pragma once
// The exit codes of wmr-nmpc-cli, pioneer-emu and wmr-nmpc: one set of numbers. kTable is
// wmr-nmpc-cli's, which has them all (its man page's EXIT STATUS, docs/cli.md); the other
// two programs' man pages list the few they exit with (their ManInfo). 64 and above are
// sysexits.h's.
#include <array>

namespace wmr::exitcode {

inline constexpr int kOk = 0;
// The run ran, but its controller never controlled it: every solve failed, and every step
// applied the fallback (RunVerdict::EverySolveFailed). Its log and metrics are written.
inline constexpr int kControlFailed = 1;
// A bad command line: an unknown verb or option, a value out of range, a missing option,
// an output that cannot be written (checked before anything runs).
inline constexpr int kUsage = 64;  // EX_USAGE
// A scenario that is not one: an unknown catalogue name, a file that is not a scenario,
// weights and gains that admit no stability report. (A report whose (17a) or (17b) fails
// is a report: `conditions` exits 0 and says FAIL.)
inline constexpr int kDataError = 65;  // EX_DATAERR
// The robot (or the emulator, MobileSim, AMRISim) could not be reached, or failed during
// the run: the run ended with a fault.
inline constexpr int kRobotFault = 69;  // EX_UNAVAILABLE
// wmr-nmpc only: no display to open a window on (EX_UNAVAILABLE, as a robot out of reach).
inline constexpr int kNoDisplay = 69;
// Anything else that failed while running, e.g. a write that did not reach the disk.
inline constexpr int kFailure = 70;  // EX_SOFTWARE
// Stopped by Ctrl-C (SIGINT) with what was finished written: `sweep` writes the cells that
// ran to their end. 128 + SIGINT, as a shell reports a program that the signal ended.
inline constexpr int kInterrupted = 130;
// Ended by SIGTERM, with what was finished written and the robot stopped, as for Ctrl-C.
inline constexpr int kTerminated = 143;

struct Entry {
  int code;
  const char* meaning;
};
inline constexpr std::array<Entry, 8> kTable = {{
    {kOk, "success"},
    {kControlFailed, "the run ran, but every solve failed: the robot got the fallback (a stop), not the design's control; the log and metrics are written"},
    {kUsage, "usage error: unknown verb or option, a value out of range, a missing option, an output that cannot be written"},
    {kDataError, "data error: an unknown scenario name, a file that is not a valid scenario, weights that admit no stability report, a lesson that is not well formed"},
    {kRobotFault, "robot fault: the robot could not be reached or failed during the run"},
    {kFailure, "failure while running, e.g. a write that did not complete"},
    {kInterrupted, "interrupted by Ctrl-C (SIGINT): a run stopped its robot and finished its log with the outcome interrupted, a sweep or robustness study wrote the points finished so far, which a resumed run keeps"},
    {kTerminated, "ended by SIGTERM, with the robot stopped and the log or the cells finished so far written, as for Ctrl-C"},
}};

}  // namespace wmr::exitcode
