#include "core/robot/byte_stream.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>

namespace wmr::pioneer {

namespace asio = boost::asio;
using boost::system::error_code;
using asio::ip::tcp;

namespace {

class TcpStream final : public ByteStream {
 public:
  explicit TcpStream(tcp::socket socket) : socket_(std::move(socket)) {}
  void asyncReadSome(asio::mutable_buffer b, Handler done) override {
    socket_.async_read_some(b, std::move(done));
  }
  void asyncWriteAll(asio::const_buffer b, Handler done) override {
    asio::async_write(socket_, b, std::move(done));
  }
  void close() noexcept override {
    error_code ec;
    socket_.shutdown(tcp::socket::shutdown_both, ec);
    socket_.close(ec);
  }
  bool isSerial() const override { return false; }

 private:
  tcp::socket socket_;
};

class SerialStream final : public ByteStream {
 public:
  explicit SerialStream(asio::serial_port port) : port_(std::move(port)) {}
  void asyncReadSome(asio::mutable_buffer b, Handler done) override {
    port_.async_read_some(b, std::move(done));
  }
  void asyncWriteAll(asio::const_buffer b, Handler done) override {
    asio::async_write(port_, b, std::move(done));
  }
  void close() noexcept override {
    error_code ec;
    port_.close(ec);
  }
  bool isSerial() const override { return true; }

 private:
  asio::serial_port port_;
};

// State shared by the resolve, connect and timeout handlers of one TCP open; whichever
// finishes first reports, the others see `done` already spent.
struct TcpOpen {
  TcpOpen(asio::io_context& io, RobotEndpoint e, OpenHandler h)
      : resolver(io), socket(io), timer(io), endpoint(std::move(e)), done(std::move(h)) {}
  tcp::resolver resolver;
  tcp::socket socket;
  asio::steady_timer timer;
  RobotEndpoint endpoint;
  OpenHandler done;
  bool finished = false;

  void finish(const std::string& error) {
    if (finished) return;
    finished = true;
    timer.cancel();
    resolver.cancel();
    if (!error.empty()) {
      error_code ec;
      socket.close(ec);
      done(error, nullptr);
      return;
    }
    error_code ec;
    socket.set_option(tcp::no_delay(true), ec);  // a 9-byte VEL must not wait for Nagle
    done({}, std::make_unique<TcpStream>(std::move(socket)));
  }
};

std::string hintFor(const error_code& ec) {
  if (ec == asio::error::connection_refused)
    return " (nothing listens there: start pioneer-emu, MobileSim or AMRISim, or check the "
           "bridge's port)";
  return {};
}

void openTcp(asio::io_context& io, const RobotEndpoint& e, std::chrono::milliseconds timeout,
             OpenHandler done) {
  auto op = std::make_shared<TcpOpen>(io, e, std::move(done));
  const std::string where = e.describe();
  op->timer.expires_after(timeout);
  op->timer.async_wait([op, where, timeout](const error_code& ec) {
    if (ec) return;  // cancelled: the open finished first
    op->finish("could not connect to " + where + " within " + std::to_string(timeout.count()) +
               " ms");
  });
  op->resolver.async_resolve(
      e.host, std::to_string(e.port),
      [op, where](const error_code& ec, const tcp::resolver::results_type& results) {
        if (op->finished) return;
        if (ec) {
          op->finish("cannot resolve host of " + where + ": " + ec.message());
          return;
        }
        asio::async_connect(op->socket, results,
                            [op, where](const error_code& cec, const tcp::endpoint&) {
                              if (op->finished) return;
                              if (cec)
                                op->finish("could not connect to " + where + ": " +
                                           cec.message() + hintFor(cec));
                              else
                                op->finish({});
                            });
      });
}

void openSerial(asio::io_context& io, const RobotEndpoint& e, OpenHandler done) {
  asio::serial_port port(io);
  error_code ec;
  port.open(e.device, ec);
  if (ec) {
    done("cannot open serial port " + e.device + ": " + ec.message(), nullptr);
    return;
  }
  // §5: raw 8N1, no software or hardware flow control.
  using sp = asio::serial_port_base;
  port.set_option(sp::baud_rate(e.baud), ec);
  if (!ec) port.set_option(sp::character_size(8), ec);
  if (!ec) port.set_option(sp::parity(sp::parity::none), ec);
  if (!ec) port.set_option(sp::stop_bits(sp::stop_bits::one), ec);
  if (!ec) port.set_option(sp::flow_control(sp::flow_control::none), ec);
  if (ec) {
    done("cannot configure serial port " + e.device + " (" + std::to_string(e.baud) +
             " baud, 8N1): " + ec.message(),
         nullptr);
    return;
  }
  done({}, std::make_unique<SerialStream>(std::move(port)));
}

}  // namespace

void asyncOpenStream(asio::io_context& io, const RobotEndpoint& endpoint,
                     std::chrono::milliseconds timeout, OpenHandler done) {
  if (endpoint.kind == RobotEndpoint::Kind::Serial)
    openSerial(io, endpoint, std::move(done));
  else
    openTcp(io, endpoint, timeout, std::move(done));
}

}  // namespace wmr::pioneer
