#include "core/robot/emulator.hpp"

#include <boost/asio/post.hpp>
#include <stdexcept>

#include "core/robot/emulator_session.hpp"

namespace wmr::pioneer {

namespace asio = boost::asio;
using asio::ip::tcp;
using boost::system::error_code;

PioneerEmulator::PioneerEmulator(EmulatorOptions options)
    : opt_(std::move(options)), acceptor_(io_), tick_(io_), faultRng_(opt_.faultSeed) {}

PioneerEmulator::~PioneerEmulator() { stop(); }

void PioneerEmulator::log(const std::string& line) const {
  if (opt_.log) opt_.log(line);
}

void PioneerEmulator::start() {
  if (running_) return;
  const auto factors = ConversionFactors::forSubclass(opt_.subclass);
  if (!factors)
    throw std::runtime_error("emulator: unknown subclass '" + opt_.subclass +
                             "' (use p3at or p3at-sh)");
  opt_.robot.factors = *factors;
  if (opt_.robot.cycle.count() <= 0) throw std::runtime_error("emulator: SIP cycle must be > 0");
  robot_ = std::make_unique<EmulatedRobot>(opt_.robot);

  const std::string where = opt_.host + ":" + std::to_string(opt_.port);
  error_code ec;
  tcp::resolver resolver(io_);
  const auto results = resolver.resolve(opt_.host, std::to_string(opt_.port),
                                        tcp::resolver::passive | tcp::resolver::numeric_service, ec);
  if (ec || results.empty())
    throw std::runtime_error("emulator: cannot resolve " + where + ": " + ec.message());
  const tcp::endpoint endpoint = *results.begin();
  acceptor_.open(endpoint.protocol(), ec);
  if (!ec) acceptor_.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor_.bind(endpoint, ec);
  if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    error_code ignored;
    acceptor_.close(ignored);
    throw std::runtime_error("emulator: cannot listen on " + where + ": " + ec.message() +
                             (ec == asio::error::address_in_use
                                  ? " (another emulator or simulator uses the port; try --port)"
                                  : ""));
  }
  port_ = acceptor_.local_endpoint().port();

  io_.restart();
  work_.emplace(asio::make_work_guard(io_));
  running_ = true;
  asio::post(io_, [this] {
    accept();
    nextTick_ = std::chrono::steady_clock::now() + opt_.robot.cycle;
    scheduleTick();
    publish();
  });
  thread_ = std::thread([this] { io_.run(); });
  log("listening on " + address());
}

void PioneerEmulator::stop() noexcept {
  if (!running_) return;
  running_ = false;
  asio::post(io_, [this] {
    error_code ec;
    acceptor_.close(ec);
    tick_.cancel();
    if (session_) session_->close("emulator stopping");
  });
  work_.reset();
  if (thread_.joinable()) thread_.join();
}

std::uint16_t PioneerEmulator::port() const { return port_; }

std::string PioneerEmulator::address() const {
  const bool v6 = opt_.host.find(':') != std::string::npos;
  return "tcp:" + (v6 ? "[" + opt_.host + "]" : opt_.host) + ":" + std::to_string(port_);
}

EmulatorStatistics PioneerEmulator::statistics() const {
  std::lock_guard lock(statsMutex_);
  return stats_;
}

void PioneerEmulator::accept() {
  acceptor_.async_accept([this](const error_code& ec, tcp::socket socket) {
    if (!acceptor_.is_open()) return;
    if (ec) {
      log("accept failed: " + ec.message());
      accept();
      return;
    }
    count([](EmulatorStatistics& s) { ++s.connections; });
    if (session_) {
      // One robot, one host port: a new client takes over, as on the serial line where
      // ARIA's next sync exchange simply starts (§2.2).
      count([](EmulatorStatistics& s) { ++s.takeovers; });
      session_->close("taken over by a new connection");
    }
    error_code pe;
    const auto peer = socket.remote_endpoint(pe);
    session_ = std::make_shared<EmulatorSession>(*this, std::move(socket), ++sessionCount_);
    log("session " + std::to_string(sessionCount_) + ": connection from " +
        (pe ? std::string("unknown peer") : peer.address().to_string() + ":" + std::to_string(peer.port())));
    session_->start();
    publish();
    accept();
  });
}

void PioneerEmulator::scheduleTick() {
  tick_.expires_at(nextTick_);
  tick_.async_wait([this](const error_code& ec) {
    if (ec || !running_) return;
    onTick();
  });
}

void PioneerEmulator::onTick() {
  const auto now = std::chrono::steady_clock::now();
  robot_->tick(now);
  if (session_) session_->tick();
  publish();
  nextTick_ += opt_.robot.cycle;
  // A fixed rate as the firmware keeps it; after a stall of the host the missed cycles
  // are skipped rather than sent in a burst.
  if (nextTick_ < now) nextTick_ = now + opt_.robot.cycle;
  scheduleTick();
}

void PioneerEmulator::sessionEnded(const EmulatorSession* s) {
  if (session_.get() == s) session_.reset();
  robot_->endSession();
  publish();
}

void PioneerEmulator::publish() {
  std::lock_guard lock(statsMutex_);
  stats_.clientConnected = session_ != nullptr;
  stats_.sipsFlowing = session_ && session_->open();
  stats_.motorsEnabled = robot_->enabled();
  stats_.command = robot_->command();
  stats_.truePose = robot_->truePose();
  stats_.trueVelocity = robot_->trueVelocity();
  stats_.simTime = robot_->time();
  stats_.watchdogStops = robot_->watchdogStops();
}

}  // namespace wmr::pioneer
