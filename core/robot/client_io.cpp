// PioneerClient, io-thread half: reading and decoding, the write queue, SIP handling and
// the 100 ms cycle that keeps the watchdog fed (§2.6).
#include <boost/asio/error.hpp>
#include <boost/asio/post.hpp>
#include <cmath>

#include "core/model/angle.hpp"
#include "core/robot/client.hpp"

namespace wmr::pioneer {

namespace asio = boost::asio;
using boost::system::error_code;

namespace {
double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

void PioneerClient::send(Bytes bytes) { post(std::move(bytes), false); }

void PioneerClient::post(Bytes bytes, bool last) {
  // Posted under the lock, so that the order of the posts is the order on the wire, and
  // nothing posted after CLOSE (a keep-alive of the cycle, say) can leave after it.
  std::lock_guard lock(mutex_);
  if (!linkUp_ || closeSent_) return;
  ++pendingWrites_;  // counted here, so close() cannot miss a write still being posted
  closeSent_ = last;
  asio::post(io_, [this, b = std::move(bytes)]() mutable {
    if (!stream_) {
      std::lock_guard lock(mutex_);
      if (pendingWrites_) --pendingWrites_;
      return;
    }
    lastSendAt_ = Clock::now();
    writeQueue_.push_back(std::move(b));
    if (!writing_) writeNext(generation_);
  });
}

void PioneerClient::writeNext(std::uint64_t generation) {
  if (writeQueue_.empty() || !stream_) {
    writing_ = false;
    return;
  }
  writing_ = true;
  stream_->asyncWriteAll(asio::buffer(writeQueue_.front()),
                         [this, generation](const error_code& ec, std::size_t n) {
                           if (generation != generation_) return;
                           writeQueue_.pop_front();
                           {
                             std::lock_guard lock(mutex_);
                             if (pendingWrites_) --pendingWrites_;
                             if (!ec) {
                               ++stats_.packetsSent;
                               stats_.bytesSent += n;
                             }
                           }
                           changed_.notify_all();
                           if (ec) {
                             writing_ = false;
                             linkDown("write error: " + ec.message());
                             return;
                           }
                           writeNext(generation);
                         });
}

// What a hang-up means depends on the peer that the handshake named (docs/robot.md): each
// simulator has its own reason to end a connection, and a robot on a serial line has none.
static std::string hangUpReason(const std::optional<RobotIdentity>& peer) {
  const std::string name = peer ? peer->name : std::string();
  if (name == "AMRISim")
    return "AMRISim closed the connection (it serves one client per process: after a client "
           "leaves it moves to the next port, 8102, and does not answer on 8101 again; start a "
           "fresh AMRISim for each run)";
  if (name == "pioneer-emu")
    return "pioneer-emu closed the connection (another client connected and took the robot "
           "over, or the emulator was stopped or told to hang up with --disconnect-after)";
  if (name == "MobileSim")
    return "MobileSim closed the connection (the robot was removed, MobileSim quit, or another "
           "client took the robot over)";
  return "the robot closed the connection" + (name.empty() ? std::string() : " ('" + name + "')");
}

void PioneerClient::startRead(std::uint64_t generation) {
  stream_->asyncReadSome(asio::buffer(readBuffer_), [this, generation](const error_code& ec,
                                                                       std::size_t n) {
    if (generation != generation_) return;
    if (ec) {
      std::optional<RobotIdentity> peer;
      {
        std::lock_guard lock(mutex_);
        peer = identity_;
      }
      linkDown(ec == asio::error::eof ? hangUpReason(peer) : "read error: " + ec.message());
      return;
    }
    onBytes(n);
    if (generation == generation_ && stream_) startRead(generation);
  });
}

void PioneerClient::onBytes(std::size_t n) {
  decoder_.feed(std::span<const std::uint8_t>(readBuffer_.data(), n));
  const auto now = Clock::now();
  const std::uint64_t generation = generation_;
  while (auto p = decoder_.next()) {
    onPacket(*p, now);
    if (generation != generation_) break;  // the packet took the link down
  }
  const DecoderStatistics& d = decoder_.statistics();
  std::lock_guard lock(mutex_);
  stats_.checksumErrors = d.checksumErrors;
  stats_.shortPackets = d.shortPackets;
  stats_.oversizedPackets = d.oversizedPackets;
  stats_.droppedBytes = d.droppedBytes;
}

void PioneerClient::onPacket(const Packet& p, Clock::time_point now) {
  lastPacketAt_ = now;
  {
    std::lock_guard lock(mutex_);
    ++stats_.packetsReceived;
    if (phase_ == Phase::Syncing) {
      inbox_.push_back(p);
      changed_.notify_all();
      return;
    }
    if (phase_ != Phase::Opened) return;
  }
  if (isSip(p.id)) {
    onSip(p, now);
  } else if (p.id == kConfigPacket) {
    auto c = decodeConfig(p);
    std::lock_guard lock(mutex_);
    if (c) config_ = std::move(c);
    else ++stats_.otherPackets;
    changed_.notify_all();
  } else if (p.id == 0xFF || p.id == 0xFE) {
    // §2: the controller reset; ARIA drops the connection too.
    linkDown("the robot's controller reset (packet " + std::to_string(p.id) + ")");
  } else {
    std::lock_guard lock(mutex_);
    ++stats_.otherPackets;
  }
}

void PioneerClient::onSip(const Packet& p, Clock::time_point now) {
  const auto sip = decodeSip(p);
  std::unique_lock lock(mutex_);
  ++stats_.sipsReceived;
  if (!sip) {
    ++stats_.malformedSips;
    return;
  }
  if (odometryResetPending_) {
    const double x = OdometryAccumulator::signed15(sip->xpos) * factors_.distConv / 1000.0;
    const double y = OdometryAccumulator::signed15(sip->ypos) * factors_.distConv / 1000.0;
    const double th = wrapAngle(sip->thpos * factors_.angleConv);
    // Seeding from the raw fields and adding raw deltas afterwards keeps the pose equal
    // to the robot's own odometry, so it does not matter whether this SIP left the robot
    // just before or just after it executed SETO; both are near zero.
    if (std::hypot(x, y) <= opt_.odometryZeroDistance && std::abs(th) <= opt_.odometryZeroAngle) {
      odometry_.seedAbsolute(*sip);
      odometryResetPending_ = false;
      odometryResetDone_ = true;
      implausibleRun_ = 0;
      snapshot_.odometryFault.clear();
      lastAcceptedSipAt_ = now;
    }
    // Otherwise the pose is held: these SIPs predate the reset (the robot stands still).
  } else {
    const double dt = std::max(seconds(now - lastAcceptedSipAt_), seconds(opt_.cycle));
    std::string why;
    if (odometry_.update(*sip, opt_.maxSipSpeed * dt, opt_.maxSipTurnRate * dt, &why)) {
      implausibleRun_ = 0;
      lastAcceptedSipAt_ = now;
    } else {
      ++stats_.implausibleSips;
      if (++implausibleRun_ >= opt_.implausibleLimit && snapshot_.odometryFault.empty()) {
        snapshot_.odometryFault = why + ", " + std::to_string(implausibleRun_) + " SIPs in a row";
        lock.unlock();
        log("odometry fault: " + why);
        lock.lock();
      }
    }
  }
  snapshot_.valid = true;
  ++snapshot_.sequence;
  snapshot_.received = now;
  timing_.arrived(now);
  snapshot_.period = timing_.period();
  snapshot_.jitter = timing_.jitter();
  snapshot_.pose = odometry_.pose();
  snapshot_.reading = readSip(*sip, factors_);
  snapshot_.raw = *sip;
  lock.unlock();
  changed_.notify_all();
}

void PioneerClient::sendVelocity(VelocityCommand c) {
  // ArRobot sends the pair together; a robot never sees a new v with a stale omega.
  send(velCommand(c.mmPerSecond));
  send(rotVelCommand(c.degPerSecond));
  velocitySent_ = true;
  sent_ = c;
  lastVelocitySendAt_ = Clock::now();
  std::lock_guard lock(mutex_);
  lastSent_ = c;
}

void PioneerClient::scheduleCycle() {
  const std::uint64_t generation = generation_;
  cycleTimer_.expires_after(opt_.cycle);
  cycleTimer_.async_wait([this, generation](const error_code& ec) {
    if (ec || generation != generation_) return;
    onCycle();
  });
}

void PioneerClient::onCycle() {
  const auto now = Clock::now();
  std::string lostLink, lostSips;
  bool expired = false;
  VelocityCommand desired;
  bool velocityMode = false;
  {
    std::lock_guard lock(mutex_);
    if (!linkUp_ || phase_ != Phase::Opened) return;
    if (const double window = seconds(now - rateWindowStart_); window >= 1.0) {
      stats_.packetsPerSecond = double(stats_.packetsReceived - rateWindowPackets_) / window;
      stats_.sipsPerSecond = double(stats_.sipsReceived - rateWindowSips_) / window;
      rateWindowStart_ = now;
      rateWindowPackets_ = stats_.packetsReceived;
      rateWindowSips_ = stats_.sipsReceived;
    }
    if (now - lastPacketAt_ > opt_.connectionTimeout) {
      lostLink = "no data from the robot for " +
                 std::to_string(std::chrono::duration_cast<milliseconds>(now - lastPacketAt_).count()) +
                 " ms";
    } else if (connected_ && sipTimeout_.count() > 0 && snapshot_.valid &&
               now - snapshot_.received > sipTimeout_) {
      const auto silence = std::chrono::ceil<milliseconds>(now - snapshot_.received);
      lostSips = "no SIP for " + std::to_string(silence.count()) + " ms (limit " +
                 std::to_string(sipTimeout_.count()) + " ms)";
      connected_ = false;
      stats_.lastError = lostSips;
      desired_ = VelocityCommand{};
    }
    if (velocityMode_ && opt_.commandExpiry.count() > 0 && !desired_.isZero() &&
        now - lastCommandCall_ > opt_.commandExpiry) {
      desired_ = VelocityCommand{};
      ++stats_.commandsExpired;
      expired = true;
    }
    desired = desired_;
    velocityMode = velocityMode_;
  }
  if (!lostLink.empty()) {
    linkDown(lostLink);
    return;
  }
  if (!lostSips.empty()) {
    changed_.notify_all();
    log(lostSips + "; stopping the robot");
    // §9: never rely on the robot's watchdog. The link may still carry these.
    sendVelocity(VelocityCommand{});
    send(enableCommand(false));
  } else {
    if (expired)
      log("velocity command not renewed for " + std::to_string(opt_.commandExpiry.count()) +
          " ms; commanding zero");
    if (velocityMode) {
      if (!velocitySent_ || desired != sent_ || now - lastVelocitySendAt_ >= opt_.keepAlive)
        sendVelocity(desired);
    } else if (now - lastSendAt_ >= opt_.keepAlive) {
      send(pulseCommand());
    }
  }
  scheduleCycle();
}

void PioneerClient::linkDown(const std::string& why) {
  ++generation_;
  cycleTimer_.cancel();
  if (stream_) stream_->close();
  writeQueue_.clear();
  writing_ = false;
  bool report = false;
  {
    std::lock_guard lock(mutex_);
    report = linkUp_ && !closing_;
    linkUp_ = connected_ = false;
    pendingWrites_ = 0;
    if (report) stats_.lastError = why;
  }
  changed_.notify_all();
  if (report) log("link down: " + why);
}

}  // namespace wmr::pioneer
