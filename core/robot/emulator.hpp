#pragma once
// pioneer-emu's server: a TCP endpoint that speaks the Pioneer protocol like MobileSim or
// AMRISim (sync exchange, OPEN, SIPs every cycle, CLOSE) over the embedded simulator,
// and injects faults on request. In core so that tests run it in-process.
// Threads: the server runs on its own io_context thread; start() and stop() on the owner's
// thread, statistics() from any thread (under a mutex).
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/robot/emulated_robot.hpp"
#include "core/robot/protocol.hpp"

namespace wmr::pioneer {

struct EmulatorOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = kDefaultTcpPort;  // 0: any free port (read it back with port())
  std::string name = "pioneer-emu";      // SYNC2 robot name
  std::string subclass = "p3at";         // picks the conversion factors (§4)
  EmulatedRobotOptions robot;            // simulator, cycle, watchdog, ...; factors are
                                         // set from `subclass` by start()
  // Faults, each off by default.
  double dropRate = 0.0;        // probability that an outgoing packet is not sent
  double corruptRate = 0.0;     // probability that one byte of an outgoing packet flips
  std::chrono::milliseconds latency{0};          // every outgoing packet leaves this late
  std::chrono::milliseconds disconnectAfter{0};  // hang up this long after accepting
  std::chrono::milliseconds muteAfter{0};        // stop sending (link dead, socket open)
  bool answerSync = true;       // false: a server that never answers the sync exchange
  // false: as AMRISim, log CLOSE ("Closing connection") but keep the socket open, so that a
  // client that goes on sending after CLOSE is seen doing it (the journal records it).
  bool hangUpOnClose = true;
  std::uint32_t faultSeed = 1;
  // AMRISim's handshake limits (§2.2).
  std::chrono::milliseconds handshakeTimeout{10000};
  int handshakePackets = 10;
  std::function<void(const std::string&)> log;  // called from the emulator's thread
};

// One command as the emulator received it, in the order of the wire.
struct ReceivedCommand {
  std::uint8_t command = 0;
  int arg = 0;              // the integer argument, 0 without one
  double t = 0.0;           // s since the emulator started
};

struct EmulatorStatistics {
  std::uint64_t connections = 0, takeovers = 0, closedByClient = 0, disconnectsInjected = 0;
  std::uint64_t packetsReceived = 0, badChecksums = 0, droppedBytes = 0;
  std::uint64_t commands = 0, unknownCommands = 0, malformedCommands = 0;
  std::uint64_t velocityCommands = 0, droppedWhileDisabled = 0, odometryResets = 0;
  std::uint64_t watchdogStops = 0;
  std::uint64_t sipsSent = 0, packetsSent = 0, packetsDropped = 0, packetsCorrupted = 0;
  bool clientConnected = false, sipsFlowing = false, motorsEnabled = false;
  VelocityCommand command;   // what the robot executes now
  int maxAbsMmPerSecond = 0;  // largest |VEL| accepted over the emulator's life
  int maxAbsDegPerSecond = 0;  // largest |RVEL| accepted
  State truePose = State::Zero();
  Control trueVelocity = Control::Zero();
  double simTime = 0.0;  // s
  // The commands received after the handshake, the oldest first, the last kJournal kept:
  // what tests read the order of a stop from (zero, ENABLE 0, CLOSE).
  static constexpr std::size_t kJournal = 256;
  std::vector<ReceivedCommand> journal;
};

class EmulatorSession;

class PioneerEmulator {
 public:
  explicit PioneerEmulator(EmulatorOptions options = {});
  ~PioneerEmulator();  // stop()s
  PioneerEmulator(const PioneerEmulator&) = delete;
  PioneerEmulator& operator=(const PioneerEmulator&) = delete;

  // Binds and listens, then serves on the emulator's own thread. Throws
  // std::runtime_error naming the address when it cannot bind.
  void start();
  void stop() noexcept;

  std::uint16_t port() const;  // the bound port
  std::string address() const;  // "tcp:HOST:PORT", as parseRobotEndpoint() reads it
  EmulatorStatistics statistics() const;
  const EmulatorOptions& options() const { return opt_; }

 private:
  friend class EmulatorSession;
  void accept();
  void scheduleTick();
  void onTick();
  void sessionEnded(const EmulatorSession* s);
  void publish();  // copies the robot's state into the statistics
  void log(const std::string& line) const;
  template <class F>
  void count(F&& f) {
    std::lock_guard lock(statsMutex_);
    f(stats_);
  }

  EmulatorOptions opt_;
  boost::asio::io_context io_;
  std::optional<boost::asio::executor_work_guard<boost::asio::io_context::executor_type>> work_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer tick_;
  std::chrono::steady_clock::time_point nextTick_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::unique_ptr<EmulatedRobot> robot_;
  std::shared_ptr<EmulatorSession> session_;
  std::mt19937 faultRng_;
  std::uint64_t sessionCount_ = 0;
  std::uint16_t port_ = 0;
  std::atomic<bool> running_{false};

  mutable std::mutex statsMutex_;
  EmulatorStatistics stats_;
  std::thread thread_;
};

}  // namespace wmr::pioneer
