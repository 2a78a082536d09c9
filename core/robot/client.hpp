#pragma once
// A Pioneer client (ARCOS / P2OS, docs/protocol.md) for velocity control.
// The byte stream runs asynchronously on an io_context thread the client owns; the public
// methods may be called from any thread, except that connect() and close() must not race
// each other.
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <array>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "core/robot/byte_stream.hpp"
#include "core/robot/client_types.hpp"
#include "core/robot/sip_timing.hpp"
#include "core/robot/commands.hpp"
#include "core/robot/decoder.hpp"
#include "core/robot/odometry.hpp"
#include "core/robot/robot_info.hpp"

namespace wmr::pioneer {

class PioneerClient {
 public:
  explicit PioneerClient(PioneerClientOptions options = {});
  ~PioneerClient();  // close()s
  PioneerClient(const PioneerClient&) = delete;
  PioneerClient& operator=(const PioneerClient&) = delete;

  // §2: open the stream, SYNC0/1/2, OPEN, CONFIG, ENABLE 1, first SIP. Blocks until
  // connected; throws PioneerError with a message for the user otherwise.
  void connect(const RobotEndpoint& endpoint);
  // §2.7: zero velocities, ENABLE 0, CLOSE 1, close the stream. Idempotent.
  void close() noexcept;
  bool connected() const;

  // VEL/RVEL, rounded to whole mm/s and deg/s (§3) inside the command bounds. Sent at
  // once when it changes and re-sent by the keep-alive; must be renewed within
  // commandExpiry. Ignored (false) when not connected.
  bool commandVelocity(double v, double omega);
  bool commandVelocity(VelocityCommand c);
  // The box every command is clamped into before it leaves; the paper's (21) unless set.
  void setCommandBounds(const InputBounds& bounds);
  // VEL 0 + RVEL 0 now (ArRobot's stop(), §3), whatever was sent before.
  void stop() noexcept;
  void enableMotors(bool on);
  // SETO, then waits for a SIP that shows (0, 0, 0) and makes it the pose origin. Throws
  // PioneerError if the robot does not confirm within odometryTimeout.
  void resetOdometry();
  void setSipTimeout(milliseconds t);

  RobotSnapshot latest() const;
  // Waits until a SIP newer than `afterSequence` arrived, the link failed, or `deadline`.
  RobotSnapshot waitForSip(std::uint64_t afterSequence, Clock::time_point deadline) const;
  ClientStatistics statistics() const;
  std::string lastError() const;
  std::optional<RobotIdentity> identity() const;
  std::optional<RobotConfig> config() const;
  // The endpoint of the last connect() call, so that a plant can reconnect after a fault.
  std::optional<RobotEndpoint> endpoint() const;
  ConversionFactors factors() const;
  VelocityCommand lastCommandSent() const;
  const PioneerClientOptions& options() const { return opt_; }

 private:
  enum class Phase { Idle, Syncing, Opened };

  // client.cpp: the connection sequence, run on the caller's thread.
  void openStream(const RobotEndpoint& endpoint);
  RobotIdentity synchronize();
  std::optional<Packet> waitPacket(Clock::time_point deadline);
  void finishConnect(const RobotIdentity& id);
  void shutdownStream();
  bool setDesiredLocked(VelocityCommand c);  // mutex_ held
  void log(const std::string& line) const;

  // Any thread: queues bytes for the wire, in the order of the calls. `last`: the CLOSE
  // command, after which nothing more is sent until the next connect().
  void send(Bytes bytes);
  void post(Bytes bytes, bool last);

  // client_io.cpp: everything below runs on the io thread.
  void startRead(std::uint64_t generation);
  void writeNext(std::uint64_t generation);
  void onBytes(std::size_t n);
  void onPacket(const Packet& p, Clock::time_point now);
  void onSip(const Packet& p, Clock::time_point now);
  void sendVelocity(VelocityCommand c);
  void scheduleCycle();
  void onCycle();
  void linkDown(const std::string& why);

  const PioneerClientOptions opt_;
  boost::asio::io_context io_;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work_;

  // io thread only
  std::unique_ptr<ByteStream> stream_;
  std::uint64_t generation_ = 0;  // completions of an older stream are ignored
  PacketDecoder decoder_;
  std::array<std::uint8_t, 512> readBuffer_{};
  std::deque<Bytes> writeQueue_;
  bool writing_ = false;
  boost::asio::steady_timer cycleTimer_;
  Clock::time_point lastPacketAt_, lastSendAt_, lastVelocitySendAt_, lastAcceptedSipAt_;
  Clock::time_point rateWindowStart_;
  std::uint64_t rateWindowPackets_ = 0, rateWindowSips_ = 0;
  OdometryAccumulator odometry_;
  SipTiming timing_;
  int implausibleRun_ = 0;
  bool velocitySent_ = false;
  VelocityCommand sent_;

  // shared, under mutex_
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  Phase phase_ = Phase::Idle;
  bool linkUp_ = false;     // the stream is open
  bool connected_ = false;  // the sequence finished and the link is healthy
  bool closing_ = false;    // close() runs: the robot hanging up is expected, not an error
  bool closeSent_ = false;  // CLOSE is on its way: nothing is sent after it
  std::size_t pendingWrites_ = 0;
  std::deque<Packet> inbox_;  // packets during the sync exchange
  RobotSnapshot snapshot_;
  ClientStatistics stats_;
  std::optional<RobotIdentity> identity_;
  std::optional<RobotConfig> config_;
  std::optional<RobotEndpoint> endpoint_;
  ConversionFactors factors_;
  InputBounds bounds_;
  VelocityCommand desired_;
  bool velocityMode_ = false;  // a velocity was commanded since connect (else PULSE)
  Clock::time_point lastCommandCall_;
  VelocityCommand lastSent_;
  bool odometryResetPending_ = false, odometryResetDone_ = false;
  milliseconds sipTimeout_;

  std::thread thread_;  // last: starts after everything it touches exists
};

}  // namespace wmr::pioneer
