// PioneerClient: lifecycle and the connection sequence of §2, run on the caller's thread
// against packets the io thread collects. The io-thread half is in client_io.cpp.
#include "core/robot/client.hpp"

#include <boost/asio/post.hpp>
#include <future>
#include <sstream>

namespace wmr::pioneer {

namespace asio = boost::asio;
using namespace std::chrono_literals;

PioneerClient::PioneerClient(PioneerClientOptions options)
    : opt_(std::move(options)),
      work_(asio::make_work_guard(io_)),
      cycleTimer_(io_),
      sipTimeout_(opt_.sipTimeout),
      thread_([this] {
        // A handler that throws must not take the link's thread down with it.
        for (;;) {
          try {
            io_.run();
            return;
          } catch (const std::exception& e) {
            log(std::string("internal error on the robot link thread: ") + e.what());
          }
        }
      }) {}

PioneerClient::~PioneerClient() {
  close();
  work_.reset();
  io_.stop();
  thread_.join();
}

void PioneerClient::log(const std::string& line) const {
  if (opt_.log) opt_.log(line);
}

void PioneerClient::connect(const RobotEndpoint& endpoint) {
  {
    std::lock_guard lock(mutex_);
    if (phase_ != Phase::Idle)
      throw PioneerError("already connected to " + stats_.endpoint + "; close() first");
    stats_ = ClientStatistics{};
    stats_.endpoint = endpoint.describe();
    endpoint_ = endpoint;
    snapshot_ = RobotSnapshot{};
    timing_.clear();  // the io thread serves no stream now
    inbox_.clear();
    identity_.reset();
    config_.reset();
    desired_ = lastSent_ = VelocityCommand{};
    velocityMode_ = false;
    odometryResetPending_ = odometryResetDone_ = false;
    closing_ = closeSent_ = false;
  }
  try {
    openStream(endpoint);
    finishConnect(synchronize());
  } catch (const std::exception& e) {
    close();
    std::lock_guard lock(mutex_);
    stats_.lastError = e.what();
    throw PioneerError(e.what());
  }
}

void PioneerClient::openStream(const RobotEndpoint& endpoint) {
  std::promise<std::string> opened;
  auto result = opened.get_future();
  asio::post(io_, [this, endpoint, &opened] {
    if (stream_) stream_->close();
    stream_.reset();
    ++generation_;
    writeQueue_.clear();
    writing_ = false;
    decoder_ = PacketDecoder();
    implausibleRun_ = 0;
    velocitySent_ = false;
    sent_ = VelocityCommand{};
    asyncOpenStream(io_, endpoint, opt_.connectTimeout,
                    [this, &opened](std::string error, std::unique_ptr<ByteStream> s) {
                      if (!error.empty()) {
                        opened.set_value(error);
                        return;
                      }
                      stream_ = std::move(s);
                      const auto now = Clock::now();
                      lastPacketAt_ = lastSendAt_ = rateWindowStart_ = now;
                      rateWindowPackets_ = rateWindowSips_ = 0;
                      {
                        std::lock_guard lock(mutex_);
                        linkUp_ = true;
                        phase_ = Phase::Syncing;
                        pendingWrites_ = 0;
                      }
                      startRead(generation_);
                      opened.set_value({});
                    });
  });
  if (const std::string error = result.get(); !error.empty()) throw PioneerError(error);
  if (endpoint.kind == RobotEndpoint::Kind::Serial) {
    // §2.1: ARIA wakes an old radio modem, then flushes whatever was waiting.
    send(Bytes{'W', 'M', 'S', '2', '\r'});
    std::this_thread::sleep_for(opt_.cycle);
    asio::post(io_, [this] { decoder_.clear(); });
  }
}

std::optional<Packet> PioneerClient::waitPacket(Clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  changed_.wait_until(lock, deadline, [&] { return !inbox_.empty() || !linkUp_; });
  if (!inbox_.empty()) {
    Packet p = std::move(inbox_.front());
    inbox_.pop_front();
    return p;
  }
  if (!linkUp_)
    throw PioneerError("connection to " + stats_.endpoint + " lost during the sync exchange: " +
                       stats_.lastError);
  return std::nullopt;
}

namespace {

Bytes syncPacket(int step) { return step == 0 ? sync0() : step == 1 ? sync1() : sync2(); }

std::string silentPeerMessage(const std::string& where, int tries, milliseconds wait) {
  std::ostringstream os;
  os << "no robot responding at " << where << ": " << tries << " sync tries in a row got no "
     << "answer within " << wait.count() << " ms each. Check that a robot, pioneer-emu, "
     << "MobileSim or AMRISim listens there. AMRISim serves only one client per process: "
     << "after a client has left it no longer answers on this port, so start a fresh "
     << "AMRISim for each run.";
  return os.str();
}

}  // namespace

// §2.2, as ARIA does it: SYNC0, SYNC1, SYNC2, each reply awaited for syncTimeout; a wrong
// reply restarts from SYNC0; a SIP means an old connection is still open, so CLOSE it
// first; after repeated silence one OPEN "to dislodge" a robot that is connected but not
// open. Serial baud hunting (CLOSE at several rates) is not done: the endpoint's rate is
// used as given.
RobotIdentity PioneerClient::synchronize() {
  const std::string where = statistics().endpoint;
  int tries = 0, silent = 0, step = 0;
  bool dislodged = false;
  for (;;) {
    if (tries >= opt_.maxSyncTries)
      throw PioneerError("no valid sync exchange with " + where + " after " +
                         std::to_string(tries) +
                         " tries: the replies did not follow SYNC0, SYNC1, SYNC2");
    ++tries;
    {
      std::lock_guard lock(mutex_);
      inbox_.clear();  // late replies to an earlier try would be taken for this one's
      ++stats_.syncTries;
    }
    send(syncPacket(step));
    const auto reply = waitPacket(Clock::now() + opt_.syncTimeout);
    if (!reply) {
      ++silent;
      log("Syncing " + std::to_string(step) + ": no packet");
      if (silent >= opt_.maxSilentTries)
        throw PioneerError(silentPeerMessage(where, silent, opt_.syncTimeout));
      if (silent == 2 && !dislodged) {
        send(openCommand());
        dislodged = true;
      }
      step = 0;
      continue;
    }
    silent = 0;
    if (isSip(reply->id)) {
      log("the robot still sends SIPs from an earlier connection; sending CLOSE first");
      send(closeCommand());
      std::this_thread::sleep_for(opt_.cycle * 2);
      step = 0;
      continue;
    }
    if (reply->id != step) {
      log("Syncing " + std::to_string(step) + ": got packet " + std::to_string(reply->id) +
          " instead; starting again from SYNC0");
      step = 0;
      continue;
    }
    if (step < 2) {
      ++step;
      continue;
    }
    if (auto id = decodeIdentity(*reply)) return *id;
    log("SYNC2 reply without name, class and subclass; starting again from SYNC0");
    step = 0;
  }
}

void PioneerClient::finishConnect(const RobotIdentity& id) {
  const std::string where = statistics().endpoint;
  ConversionFactors f;
  if (opt_.factors) {
    f = *opt_.factors;
  } else if (auto builtIn = ConversionFactors::forSubclass(id.subclass)) {
    f = *builtIn;
  } else {
    throw PioneerError("robot '" + id.name + "' at " + where + " reports subclass '" +
                       id.subclass +
                       "', which has no built-in conversion factors (known: p3at, p3at-sh); "
                       "give them in PioneerClientOptions::factors");
  }
  f.validate();
  {
    std::lock_guard lock(mutex_);
    identity_ = id;
    factors_ = f;
    phase_ = Phase::Opened;
  }
  // Posted before OPEN goes out, so the first SIP already meets the right factors.
  asio::post(io_, [this, f] { odometry_ = OdometryAccumulator(f); });

  std::this_thread::sleep_for(opt_.cycle);  // §2.3: ARIA waits one cycle before OPEN
  send(openCommand());
  if (opt_.requestConfig) {
    const auto until = Clock::now() + opt_.configTimeout;
    std::unique_lock lock(mutex_);
    while (!config_ && linkUp_ && Clock::now() < until) {
      lock.unlock();
      send(configRequest());
      lock.lock();
      changed_.wait_until(lock, std::min(until, Clock::now() + opt_.configRetry),
                          [&] { return config_.has_value() || !linkUp_; });
    }
    if (config_) {
      log("CONFIG: " + config_->robotClass + " " + config_->subclass + ", SIP cycle " +
          std::to_string(config_->sipCycleMs) + " ms, watchdog " +
          std::to_string(config_->watchdogMs) + " ms");
    } else if (linkUp_) {
      log("no CONFIG packet within " + std::to_string(opt_.configTimeout.count()) +
          " ms; going on without it");
    }
  }
  if (opt_.enableMotors) send(enableCommand(true));
  asio::post(io_, [this] { scheduleCycle(); });

  std::unique_lock lock(mutex_);
  changed_.wait_until(lock, Clock::now() + opt_.firstSipTimeout,
                      [&] { return snapshot_.valid || !linkUp_; });
  if (!linkUp_)
    throw PioneerError("connection to " + where + " lost after OPEN: " + stats_.lastError);
  if (!snapshot_.valid)
    throw PioneerError("robot at " + where + " finished the sync exchange and got OPEN but " +
                       "sent no SIP within " + std::to_string(opt_.firstSipTimeout.count()) +
                       " ms");
  connected_ = true;
  lock.unlock();
  log("connected to '" + id.name + "' (" + id.robotClass + " " + id.subclass + ") at " + where);
}

void PioneerClient::close() noexcept {
  try {
    bool opened = false, silent = false;
    {
      std::lock_guard lock(mutex_);
      if (phase_ == Phase::Idle) return;
      opened = linkUp_ && phase_ == Phase::Opened;
      // A robot that has stopped sending will not hang up on CLOSE either: waiting for it
      // would only delay the report of the fault (by closeLinger, 1 s).
      silent = sipTimeout_.count() > 0 && snapshot_.valid &&
               Clock::now() - snapshot_.received > sipTimeout_;
      connected_ = false;
      closing_ = true;
      desired_ = VelocityCommand{};
    }
    if (opened) {
      // §2.7, with ArRobot's stop() in front: the robot must be standing when we leave. The
      // order on the wire is that of these calls (send() posts under the lock): VEL 0,
      // RVEL 0, ENABLE 0, then CLOSE 100 ms later, on every path (a normal end, a fault, a
      // signal), and nothing after CLOSE (docs/robot.md).
      send(velCommand(0));
      send(rotVelCommand(0));
      send(enableCommand(false));
      {
        std::lock_guard lock(mutex_);
        lastSent_ = VelocityCommand{};
      }
      asio::post(io_, [this] {
        sent_ = VelocityCommand{};
        velocitySent_ = true;
      });
      std::this_thread::sleep_for(100ms);
      post(closeCommand(), true);
      // The bytes must leave before the stream closes; AMRISim and pioneer-emu hang up
      // on CLOSE, which ends the wait early. For a silent robot, only until our bytes are
      // in the socket (a stopped process's kernel still takes them).
      const auto until = Clock::now() + (silent ? milliseconds(100) : opt_.closeLinger);
      std::unique_lock lock(mutex_);
      changed_.wait_until(lock, until, [&] { return pendingWrites_ == 0 || !linkUp_; });
      if (!silent) changed_.wait_until(lock, until, [&] { return !linkUp_; });
    }
    shutdownStream();
  } catch (...) {
    // close() runs in destructors and on faults; there is nobody left to tell.
  }
}

void PioneerClient::shutdownStream() {
  std::promise<void> done;
  auto finished = done.get_future();
  asio::post(io_, [this, &done] {
    ++generation_;
    cycleTimer_.cancel();
    if (stream_) stream_->close();
    stream_.reset();
    writeQueue_.clear();
    writing_ = false;
    {
      std::lock_guard lock(mutex_);
      linkUp_ = connected_ = closing_ = closeSent_ = false;
      phase_ = Phase::Idle;
      pendingWrites_ = 0;
    }
    changed_.notify_all();
    done.set_value();
  });
  finished.wait();
}

}  // namespace wmr::pioneer
