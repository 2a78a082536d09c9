// pioneer-emu: a Pioneer 3-AT on a TCP port, speaking the ARCOS protocol over the embedded
// simulator, for trying clients (ours or ARIA's) without a robot, MobileSim or AMRISim.
#include <CLI/CLI.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>

#include "app/common/command_line.hpp"
#include "app/common/exit_codes.hpp"
#include "core/robot/emulator.hpp"

namespace {

using wmr::pioneer::EmulatorOptions;
using wmr::pioneer::PioneerEmulator;

// The command line: every option writes into EmulatorOptions (or a value converted into
// it after parsing); CLI11 checks the ranges, so the help, the man page and the checks are
// one list.
struct Arguments {
  EmulatorOptions e;
  double cycleMs = 100, headingStep = 0, watchdogMs = 2000, latencyMs = 0, disconnectAfterS = 0, muteAfterS = 0;
  std::uint32_t seed = 1;
  int commandLatency = 0;
  bool silent = false, quiet = false, keepOpen = false;
};

// A range check that leaves the help's value names alone (the range is in the text).
template <class T>
CLI::Validator range(T lo, T hi) {
  CLI::Validator v = CLI::Range(lo, hi);
  v.description("");
  return v;
}

std::chrono::milliseconds ms(double v) { return std::chrono::milliseconds(std::llround(v)); }

void define(CLI::App& app, Arguments& a) {
  EmulatorOptions& e = a.e;
  app.add_option("--host", e.host, "address to listen on (default 127.0.0.1)")->type_name("HOST");
  app.add_option("--port", e.port, "TCP port, 0-65535 (default 8101, as MobileSim/AMRISim; 0 = any free)")
      ->type_name("PORT")
      ->check(range(0, 65535));
  app.add_option("--subclass", e.subclass, "p3at (DistConv 0.465 mm) or p3at-sh (1.0 mm) (default p3at)")
      ->type_name("NAME")
      ->check(CLI::IsMember({"p3at", "p3at-sh"}).description(""));
  app.add_option("--name", e.name, "robot name in the SYNC2 reply (default pioneer-emu)")
      ->type_name("NAME")
      ->check([](const std::string& n) {
        return n.empty() || n.size() > 60 ? std::string("must have 1 to 60 characters") : std::string();
      });
  // CONFIG carries the cycle in one byte (rounded there); the SIPs keep the fraction.
  app.add_option("--cycle", a.cycleMs, "SIP cycle, 10-255, fractions allowed, e.g. 100.72 as\nAMRISim's (default 100)")
      ->type_name("MS")
      ->check(range(10.0, 255.0));
  app.add_option("--watchdog", a.watchdogMs, "stop after MS (up to 65535) without a command, 0 = never (default 2000)")
      ->type_name("MS")
      ->check(range(0, 65535));
  const std::string sim = "Simulator";
  auto& s = e.robot.simulator;
  app.add_flag("--noise", s.noise, "Gaussian noise on the reported pose (5 mm, 0.005 rad)")->group(sim);
  app.add_flag("--delay", s.actuationDelay, "commands take effect one cycle late")->group(sim);
  app.add_flag("--accel-limits", s.accelerationLimits, "velocities ramp at 300 mm/s^2 and 100 deg/s^2")
      ->group(sim);
  app.add_flag("--slip", s.slip, "wheel slip (95 % of v, 90 % of omega, 2 % spread)")->group(sim);
  app.add_flag("--quantize", e.robot.reportQuantized, "report pose in whole mm and degrees, as AMRISim does")
      ->group(sim);
  app.add_option("--command-latency", a.commandLatency,
                 "a VEL/RVEL takes effect N cycles (0-10) after the next one\n(default 0)")
      ->type_name("N")
      ->check(range(0, 10))
      ->group(sim);
  app.add_option("--heading-step", a.headingStep,
                 "report the heading in steps of RAD (0-0.1), e.g. 0.018\n(default 0: the SIP's own unit)")
      ->type_name("RAD")
      ->check(range(0.0, 0.1))
      ->group(sim);
  app.add_option("--seed", a.seed, "seed of the simulator and of the faults (default 1)")
      ->type_name("N")
      ->group(sim);
  const std::string faults = "Faults";
  app.add_option("--drop-rate", e.dropRate, "drop each outgoing packet with probability P (0-1)")
      ->type_name("P")
      ->check(range(0.0, 1.0))
      ->group(faults);
  app.add_option("--corrupt-rate", e.corruptRate, "flip one byte of each outgoing packet with probability P (0-1)")
      ->type_name("P")
      ->check(range(0.0, 1.0))
      ->group(faults);
  app.add_option("--latency", a.latencyMs, "send every packet MS late (up to 60000)")
      ->type_name("MS")
      ->check(range(0, 60000))
      ->group(faults);
  app.add_option("--disconnect-after", a.disconnectAfterS, "hang up S seconds (up to 86400) after a client connects")
      ->type_name("S")
      ->check(range(0, 86400))
      ->group(faults);
  app.add_option("--mute-after", a.muteAfterS, "stop sending S seconds (up to 86400) after a client connects\n(socket stays open)")
      ->type_name("S")
      ->check(range(0, 86400))
      ->group(faults);
  app.add_flag("--silent", a.silent, "never answer the sync exchange")->group(faults);
  app.add_flag("--keep-open-on-close", a.keepOpen,
               "as current AMRISim builds: on CLOSE stop the SIPs and the robot but\n"
               "keep the socket open (the client must hang up)")
      ->group(faults);
  app.add_flag("--quiet", a.quiet, "no log lines on stderr");
}

EmulatorOptions finish(Arguments a) {
  EmulatorOptions e = std::move(a.e);
  e.robot.cycle = std::chrono::microseconds(std::llround(1000.0 * a.cycleMs));
  e.robot.commandLatencyCycles = a.commandLatency;
  e.robot.headingStep = a.headingStep;
  e.robot.watchdog = ms(a.watchdogMs);
  e.robot.simulator.quantization = e.robot.reportQuantized;
  e.robot.simulator.seed = a.seed;
  e.faultSeed = a.seed;
  e.latency = ms(a.latencyMs);
  e.disconnectAfter = ms(1000.0 * a.disconnectAfterS);
  e.muteAfter = ms(1000.0 * a.muteAfterS);
  e.answerSync = !a.silent;
  e.hangUpOnClose = !a.keepOpen;
  return e;
}

std::mutex logMutex;

void logLine(const std::string& line) {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  localtime_r(&now, &tm);
  std::lock_guard lock(logMutex);
  std::cerr << std::put_time(&tm, "%H:%M:%S") << " pioneer-emu: " << line << "\n";
}

void summary(const wmr::pioneer::EmulatorStatistics& s) {
  std::ostringstream os;
  os << "connections " << s.connections << ", packets in " << s.packetsReceived
     << " (bad checksum " << s.badChecksums << "), SIPs out " << s.sipsSent << ", dropped "
     << s.packetsDropped << ", corrupted " << s.packetsCorrupted << ", watchdog stops "
     << s.watchdogStops << "; robot at (" << s.truePose(0) << " m, " << s.truePose(1) << " m, "
     << s.truePose(2) << " rad)";
  logLine(os.str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("a Pioneer 3-AT emulator speaking the ARCOS/P2OS protocol over TCP", "pioneer-emu");
  wmr::cli::Program program(
      app, {"a Pioneer 3-AT emulator speaking the ARCOS/P2OS protocol over TCP",
            "Serves one client at a time (a new connection takes over) with the sync exchange, "
            "OPEN, SIPs every cycle, ENABLE, SETO, VEL/RVEL, CONFIG, the watchdog and CLOSE, "
            "over the embedded simulator, for trying clients (ours or ARIA's) without a robot, "
            "MobileSim or AMRISim. SIGINT or SIGTERM stops it and logs a summary.",
            "wmr-nmpc-cli(1), wmr-nmpc(1); connecting a client in " + wmr::cli::installedDocs() +
                "/robot.md, the protocol in " + wmr::cli::installedDocs() + "/protocol.md",
            {{wmr::cli::installedDocs(), "the documentation, robot.md and protocol.md among it"}},
            {{"0", "stopped by SIGINT or SIGTERM, its summary logged"},
             {"64", "usage error: an unknown option, a value out of range"},
             {"70", "failure while running, e.g. the port could not be listened on"}}});
  app.footer("Serves one client at a time (a new connection takes over).\n"
             "Connect with: wmr-nmpc-cli run --robot tcp:HOST:PORT (or any ARIA client: -rh HOST -rrtp PORT)");
  Arguments args;
  define(app, args);
  if (const int code = program.parse(argc, argv); code >= 0) return code;
  const bool quiet = args.quiet;
  EmulatorOptions options = finish(args);
  if (!quiet) options.log = logLine;
  try {
    PioneerEmulator emulator(options);
    emulator.start();
    if (!quiet)
      logLine("simulator: " + wmr::Simulator(options.robot.simulator).name() + "; Ctrl-C stops");
    boost::asio::io_context signals;
    boost::asio::signal_set stopOn(signals, SIGINT, SIGTERM);
    stopOn.async_wait([](const boost::system::error_code&, int) {});
    signals.run();
    emulator.stop();
    if (!quiet) summary(emulator.statistics());
    return wmr::exitcode::kOk;
  } catch (const std::exception& e) {
    std::cerr << "pioneer-emu: " << e.what() << "\n";  // most often a port in use
    return wmr::exitcode::kFailure;
  }
}
