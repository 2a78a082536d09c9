#include "core/robot/emulator_session.hpp"

#include <boost/asio/write.hpp>
#include <cstdlib>

namespace wmr::pioneer {

namespace asio = boost::asio;
using boost::system::error_code;

EmulatorSession::EmulatorSession(PioneerEmulator& emulator, asio::ip::tcp::socket socket,
                                 std::uint64_t id)
    : emu_(emulator),
      socket_(std::move(socket)),
      id_(id),
      delayTimer_(socket_.get_executor()),
      disconnectTimer_(socket_.get_executor()),
      muteTimer_(socket_.get_executor()),
      handshakeTimer_(socket_.get_executor()) {}

void EmulatorSession::arm(asio::steady_timer& timer, std::chrono::milliseconds after,
                          void (EmulatorSession::*what)()) {
  timer.expires_after(after);
  timer.async_wait([self = shared_from_this(), what](const error_code& ec) {
    if (!ec && !self->ended_) ((*self).*what)();
  });
}

void EmulatorSession::start() {
  error_code ec;
  socket_.set_option(asio::ip::tcp::no_delay(true), ec);
  const auto& o = emu_.opt_;
  if (o.disconnectAfter.count() > 0) arm(disconnectTimer_, o.disconnectAfter, &EmulatorSession::injectDisconnect);
  if (o.muteAfter.count() > 0) arm(muteTimer_, o.muteAfter, &EmulatorSession::injectMute);
  if (o.answerSync) arm(handshakeTimer_, o.handshakeTimeout, &EmulatorSession::handshakeExpired);
  read();
}

void EmulatorSession::injectDisconnect() {
  emu_.count([](EmulatorStatistics& s) { ++s.disconnectsInjected; });
  close("injected disconnect after " + std::to_string(emu_.opt_.disconnectAfter.count()) + " ms");
}

void EmulatorSession::injectMute() {
  muted_ = true;
  delayed_.clear();
  emu_.log("session " + std::to_string(id_) + ": injected mute, nothing is sent any more");
}

void EmulatorSession::handshakeExpired() {
  if (!synced_)
    close("sync exchange not finished within " +
          std::to_string(emu_.opt_.handshakeTimeout.count()) + " ms");
}

void EmulatorSession::read() {
  socket_.async_read_some(asio::buffer(buffer_), [self = shared_from_this()](const error_code& ec,
                                                                             std::size_t n) {
    if (self->ended_) return;
    if (ec) {
      self->close(ec == asio::error::eof ? "the client hung up" : "read error: " + ec.message());
      return;
    }
    PacketDecoder& d = self->decoder_;
    d.feed(std::span<const std::uint8_t>(self->buffer_.data(), n));
    const auto now = Clock::now();
    while (auto p = d.next()) {
      self->onPacket(*p, now);
      if (self->ended_) return;
    }
    const DecoderStatistics total = d.statistics(), was = self->seen_;
    self->seen_ = total;
    self->emu_.count([&](EmulatorStatistics& s) {
      s.badChecksums += total.checksumErrors - was.checksumErrors;
      s.droppedBytes += total.droppedBytes - was.droppedBytes;
    });
    self->read();
  });
}

void EmulatorSession::onPacket(const Packet& p, Clock::time_point now) {
  emu_.count([](EmulatorStatistics& s) { ++s.packetsReceived; });
  if (!synced_) handshake(p);
  else command(p, now);
  emu_.publish();
}

// §2.2 from the robot's side: echo SYNC0 and SYNC1, answer SYNC2 with name, class and
// subclass. Like AMRISim we follow the client's sequence number even out of order.
void EmulatorSession::handshake(const Packet& p) {
  if (!emu_.opt_.answerSync || p.id > 2) return;
  if (++syncPackets_ > emu_.opt_.handshakePackets) {
    close("sync exchange not finished within " + std::to_string(emu_.opt_.handshakePackets) +
          " packets");
    return;
  }
  if (p.id < 2) {
    send(Packet{p.id, {}});
    return;
  }
  send(encodeIdentity({emu_.opt_.name, "Pioneer", emu_.opt_.subclass}));
  synced_ = true;
  handshakeTimer_.cancel();
  emu_.log("session " + std::to_string(id_) + ": synchronised");
}

void EmulatorSession::command(const Packet& p, Clock::time_point now) {
  EmulatedRobot& robot = *emu_.robot_;
  robot.commandReceived(now);  // a valid packet feeds the watchdog (§2.6)
  const auto arg = parseArgument(p.data);
  const bool hasInt = arg && arg->kind == Argument::Kind::Int;
  const double t = std::chrono::duration<double>(now - emu_.started_).count();
  emu_.count([&](EmulatorStatistics& s) {
    if (s.journal.size() == EmulatorStatistics::kJournal) s.journal.erase(s.journal.begin());
    s.journal.push_back({p.id, hasInt ? int(arg->value) : 0, t});
  });
  bool counted = true, malformed = false, dropped = false, velocity = false;
  switch (static_cast<Command>(p.id)) {
    case Command::Pulse: break;
    case Command::Open:
      if (!open_) emu_.log("session " + std::to_string(id_) + ": OPEN, SIPs start");
      open_ = true;
      break;
    case Command::Close:
      emu_.count([](EmulatorStatistics& s) { ++s.closedByClient; });
      if (!emu_.opt_.hangUpOnClose) {
        // Current AMRISim builds: SIPs stop, the socket stays open (§6).
        emu_.log("session " + std::to_string(id_) + ": CLOSE; Closing connection (socket kept open)");
        open_ = false;
        robot.stopMotion();
        robot.setEnabled(false);
        return;
      }
      // §6: AMRISim stops sending SIPs at once and ends the connection.
      close("CLOSE from the client", true);
      return;
    case Command::Enable:
      if (hasInt) robot.setEnabled(arg->value != 0);
      else malformed = true;
      break;
    case Command::SetAccel:
    case Command::SetRotAccel:
      // Accepted; the simulator's own acceleration limits (--accel-limits) apply.
      malformed = !hasInt;
      break;
    case Command::SetVelMax:
      if (hasInt) robot.setVelMax(arg->value);
      else malformed = true;
      break;
    case Command::SetRotVelMax:
      if (hasInt) robot.setRotVelMax(arg->value);
      else malformed = true;
      break;
    case Command::SetOdometry:
      robot.resetOdometry();
      emu_.count([](EmulatorStatistics& s) { ++s.odometryResets; });
      break;
    case Command::Vel:
      if (!hasInt) malformed = true;
      else if (robot.setVelocity(arg->value)) velocity = true;
      else dropped = true;
      break;
    case Command::Rotate:
    case Command::RotVel:
      if (!hasInt) malformed = true;
      else if (robot.setRotVelocity(arg->value)) velocity = true;
      else dropped = true;
      break;
    case Command::Config: send(encodeConfig(robot.config(emu_.opt_.name, emu_.opt_.subclass))); break;
    case Command::Stop:
    case Command::EStop:
    case Command::EStopAlt: robot.stopMotion(); break;
    default: counted = false; break;
  }
  const VelocityCommand c = robot.command();
  emu_.count([&](EmulatorStatistics& s) {
    ++s.commands;
    if (!counted) ++s.unknownCommands;
    if (malformed) ++s.malformedCommands;
    if (dropped) ++s.droppedWhileDisabled;
    if (velocity) ++s.velocityCommands;
    s.maxAbsMmPerSecond = std::max(s.maxAbsMmPerSecond, std::abs(c.mmPerSecond));
    s.maxAbsDegPerSecond = std::max(s.maxAbsDegPerSecond, std::abs(c.degPerSecond));
  });
}

void EmulatorSession::tick() {
  if (!open_ || ended_) return;
  send(encodeSip(emu_.robot_->sip()));
}

void EmulatorSession::send(const Packet& p) {
  if (ended_ || muted_) return;
  const auto& o = emu_.opt_;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (o.dropRate > 0.0 && unit(emu_.faultRng_) < o.dropRate) {
    emu_.count([](EmulatorStatistics& s) { ++s.packetsDropped; });
    return;
  }
  Bytes b = frame(p);
  if (o.corruptRate > 0.0 && unit(emu_.faultRng_) < o.corruptRate) {
    std::uniform_int_distribution<std::size_t> where(0, b.size() - 1);
    std::uniform_int_distribution<int> mask(1, 255);
    b[where(emu_.faultRng_)] ^= static_cast<std::uint8_t>(mask(emu_.faultRng_));
    emu_.count([](EmulatorStatistics& s) { ++s.packetsCorrupted; });
  }
  emu_.count([&](EmulatorStatistics& s) {
    ++s.packetsSent;
    if (isSip(p.id)) ++s.sipsSent;
  });
  if (o.latency.count() <= 0) {
    transmit(std::move(b));
    return;
  }
  const bool idle = delayed_.empty();
  delayed_.emplace_back(Clock::now() + o.latency, std::move(b));
  if (idle) {
    delayTimer_.expires_at(delayed_.front().first);
    delayTimer_.async_wait([self = shared_from_this()](const error_code& ec) {
      if (!ec && !self->ended_) self->releaseDelayed();
    });
  }
}

void EmulatorSession::releaseDelayed() {
  const auto now = Clock::now();
  while (!delayed_.empty() && delayed_.front().first <= now) {
    transmit(std::move(delayed_.front().second));
    delayed_.pop_front();
  }
  if (delayed_.empty() || muted_) return;
  delayTimer_.expires_at(delayed_.front().first);
  delayTimer_.async_wait([self = shared_from_this()](const error_code& ec) {
    if (!ec && !self->ended_) self->releaseDelayed();
  });
}

void EmulatorSession::transmit(Bytes bytes) {
  writeQueue_.push_back(std::move(bytes));
  if (!writing_) writeNext();
}

void EmulatorSession::writeNext() {
  if (writeQueue_.empty()) {
    writing_ = false;
    if (closeWhenFlushed_) {
      error_code ec;
      socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ec);
      socket_.close(ec);
    }
    return;
  }
  writing_ = true;
  asio::async_write(socket_, asio::buffer(writeQueue_.front()),
                    [self = shared_from_this()](const error_code& ec, std::size_t) {
                      self->writeQueue_.pop_front();
                      if (ec) {
                        self->writing_ = false;
                        self->close("write error: " + ec.message());
                        return;
                      }
                      self->writeNext();
                    });
}

void EmulatorSession::close(const std::string& why, bool flush) {
  if (ended_) return;
  const auto self = shared_from_this();  // sessionEnded() drops the emulator's reference
  ended_ = true;
  open_ = false;
  delayed_.clear();
  delayTimer_.cancel();
  disconnectTimer_.cancel();
  muteTimer_.cancel();
  handshakeTimer_.cancel();
  if (flush && writing_) {
    closeWhenFlushed_ = true;
  } else {
    error_code ec;
    socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ec);
    socket_.close(ec);
  }
  emu_.log("session " + std::to_string(id_) + " ended: " + why);
  emu_.sessionEnded(this);
}

}  // namespace wmr::pioneer
