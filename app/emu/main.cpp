// pioneer-emu: a Pioneer 3-AT on a TCP port, speaking the ARCOS protocol over the embedded
// simulator, for trying clients (ours or ARIA's) without a robot, MobileSim or AMRISim.
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <charconv>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/robot/emulator.hpp"

namespace {

using wmr::pioneer::EmulatorOptions;
using wmr::pioneer::PioneerEmulator;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* const kHelp =
    "pioneer-emu: a Pioneer 3-AT emulator speaking the ARCOS/P2OS protocol over TCP\n"
    "\n"
    "usage: pioneer-emu [options]\n"
    "\n"
    "Serves one client at a time (a new connection takes over) with the sync exchange,\n"
    "OPEN, SIPs every cycle, ENABLE, SETO, VEL/RVEL, CONFIG, the watchdog and CLOSE.\n"
    "Connect with: wmr-nmpc-cli run --robot tcp:HOST:PORT (or any ARIA client: -rh HOST -rrtp PORT)\n"
    "\n"
    "  --host HOST           address to listen on (default 127.0.0.1)\n"
    "  --port PORT           TCP port (default 8101, as MobileSim/AMRISim; 0 = any free)\n"
    "  --subclass NAME       p3at (DistConv 0.465 mm) or p3at-sh (1.0 mm) (default p3at)\n"
    "  --name NAME           robot name in the SYNC2 reply (default pioneer-emu)\n"
    "  --cycle MS            SIP cycle (default 100)\n"
    "  --watchdog MS         stop after MS without a command, 0 = never (default 2000)\n"
    "simulator:\n"
    "  --noise               Gaussian noise on the reported pose (5 mm, 0.005 rad)\n"
    "  --delay               commands take effect one cycle late\n"
    "  --accel-limits        velocities ramp at 300 mm/s^2 and 100 deg/s^2\n"
    "  --slip                wheel slip (95 % of v, 90 % of omega, 2 % spread)\n"
    "  --quantize            report pose in whole mm and degrees, as AMRISim does\n"
    "  --seed N              seed of the simulator and of the faults (default 1)\n"
    "faults:\n"
    "  --drop-rate P         drop each outgoing packet with probability P\n"
    "  --corrupt-rate P      flip one byte of each outgoing packet with probability P\n"
    "  --latency MS          send every packet MS late\n"
    "  --disconnect-after S  hang up S seconds after a client connects\n"
    "  --mute-after S        stop sending S seconds after a client connects (socket stays open)\n"
    "  --silent              never answer the sync exchange\n"
    "\n"
    "  --quiet               no log lines on stderr\n"
    "  --help                this text\n";

class Options {
 public:
  Options(const std::vector<std::string>& args, const std::set<std::string>& valued,
          const std::set<std::string>& flags) {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (a.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + a + "'");
      const std::string name = a.substr(2);
      if (flags.count(name)) {
        flags_.insert(name);
      } else if (valued.count(name)) {
        if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
        values_[name] = args[++i];
      } else {
        throw UsageError("unknown option " + a);
      }
    }
  }
  bool flag(const std::string& n) const { return flags_.count(n) > 0; }
  std::string text(const std::string& n, const std::string& fallback) const {
    auto it = values_.find(n);
    return it == values_.end() ? fallback : it->second;
  }
  double number(const std::string& n, double fallback, double lo, double hi) const {
    auto it = values_.find(n);
    if (it == values_.end()) return fallback;
    const std::string& v = it->second;
    double d = 0.0;
    auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
    if (ec != std::errc() || p != v.data() + v.size() || !std::isfinite(d))
      throw UsageError("--" + n + " expects a number, got '" + v + "'");
    if (d < lo || d > hi)
      throw UsageError("--" + n + " must lie in [" + trim(lo) + ", " + trim(hi) + "], got " + v);
    return d;
  }

 private:
  static std::string trim(double d) {
    std::ostringstream os;
    os << d;
    return os.str();
  }
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

std::chrono::milliseconds ms(double v) { return std::chrono::milliseconds(std::llround(v)); }

EmulatorOptions parse(const Options& o) {
  EmulatorOptions e;
  e.host = o.text("host", e.host);
  const double port = o.number("port", e.port, 0, 65535);
  if (port != std::floor(port)) throw UsageError("--port must be a whole number, got " + o.text("port", ""));
  e.port = static_cast<std::uint16_t>(port);
  e.subclass = o.text("subclass", e.subclass);
  if (e.subclass != "p3at" && e.subclass != "p3at-sh")
    throw UsageError("--subclass must be p3at or p3at-sh, got '" + e.subclass + "'");
  e.name = o.text("name", e.name);
  if (e.name.empty() || e.name.size() > 60) throw UsageError("--name must have 1 to 60 characters");
  e.robot.cycle = ms(o.number("cycle", 100, 10, 255));  // CONFIG carries it in one byte
  e.robot.watchdog = ms(o.number("watchdog", 2000, 0, 65535));
  auto& s = e.robot.simulator;
  s.noise = o.flag("noise");
  s.actuationDelay = o.flag("delay");
  s.accelerationLimits = o.flag("accel-limits");
  s.slip = o.flag("slip");
  e.robot.reportQuantized = o.flag("quantize");
  s.quantization = e.robot.reportQuantized;
  s.seed = static_cast<std::uint32_t>(o.number("seed", 1, 0, 4294967295.0));
  e.faultSeed = s.seed;
  e.dropRate = o.number("drop-rate", 0, 0, 1);
  e.corruptRate = o.number("corrupt-rate", 0, 0, 1);
  e.latency = ms(o.number("latency", 0, 0, 60000));
  e.disconnectAfter = ms(1000.0 * o.number("disconnect-after", 0, 0, 86400));
  e.muteAfter = ms(1000.0 * o.number("mute-after", 0, 0, 86400));
  e.answerSync = !o.flag("silent");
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
  const std::vector<std::string> args(argv + 1, argv + argc);
  EmulatorOptions options;
  bool quiet = false;
  try {
    const Options o(args,
                    {"host", "port", "subclass", "name", "cycle", "watchdog", "seed", "drop-rate",
                     "corrupt-rate", "latency", "disconnect-after", "mute-after"},
                    {"noise", "delay", "accel-limits", "slip", "quantize", "silent", "quiet", "help"});
    if (o.flag("help")) {
      std::cout << kHelp;
      return 0;
    }
    options = parse(o);
    quiet = o.flag("quiet");
  } catch (const UsageError& e) {
    std::cerr << "pioneer-emu: " << e.what() << "\n(try --help)\n";
    return 64;
  }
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
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "pioneer-emu: " << e.what() << "\n";
    return 70;
  }
}
