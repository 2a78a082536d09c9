#pragma once
// One client connection of pioneer-emu: the sync exchange, command handling and the SIP
// stream, with the fault injection of EmulatorOptions on everything it sends. Runs on
// the emulator's io thread only.
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <array>
#include <deque>
#include <memory>
#include <string>
#include <utility>

#include "core/robot/decoder.hpp"
#include "core/robot/emulator.hpp"

namespace wmr::pioneer {

class EmulatorSession : public std::enable_shared_from_this<EmulatorSession> {
 public:
  using Clock = std::chrono::steady_clock;
  EmulatorSession(PioneerEmulator& emulator, boost::asio::ip::tcp::socket socket, std::uint64_t id);

  void start();
  // Called every SIP cycle after the robot moved: sends a SIP once the client is open.
  void tick();
  // Ends the session; with `flush` the bytes already queued still go out first.
  void close(const std::string& why, bool flush = false);
  bool open() const { return open_ && !ended_; }
  std::uint64_t id() const { return id_; }

 private:
  void read();
  void onPacket(const Packet& p, Clock::time_point now);
  void handshake(const Packet& p);
  void command(const Packet& p, Clock::time_point now);
  void send(const Packet& p);
  void transmit(Bytes bytes);
  void writeNext();
  void releaseDelayed();
  void arm(boost::asio::steady_timer& timer, std::chrono::milliseconds after,
           void (EmulatorSession::*what)());
  void injectDisconnect();
  void injectMute();
  void handshakeExpired();

  PioneerEmulator& emu_;
  boost::asio::ip::tcp::socket socket_;
  std::uint64_t id_;
  PacketDecoder decoder_;
  DecoderStatistics seen_;  // decoder counts already added to the emulator's statistics
  std::array<std::uint8_t, 512> buffer_{};
  bool synced_ = false;  // SYNC2 answered: commands are handled from now on (§2.2)
  bool open_ = false;    // OPEN received: SIPs flow
  bool muted_ = false;
  bool ended_ = false;
  bool closeWhenFlushed_ = false;
  int syncPackets_ = 0;
  std::deque<Bytes> writeQueue_;
  bool writing_ = false;
  std::deque<std::pair<Clock::time_point, Bytes>> delayed_;
  boost::asio::steady_timer delayTimer_, disconnectTimer_, muteTimer_, handshakeTimer_;
};

}  // namespace wmr::pioneer
