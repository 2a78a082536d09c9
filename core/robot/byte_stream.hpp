#pragma once
// The byte stream under the protocol (§5): one TCP connection or one serial port, used
// asynchronously from a single io_context thread. The client sees only this interface,
// so the connection sequence is the same on both.
#include <boost/asio/buffer.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/system/error_code.hpp>
#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "core/robot/endpoint.hpp"

namespace wmr::pioneer {

class ByteStream {
 public:
  using Handler = std::function<void(const boost::system::error_code&, std::size_t)>;
  virtual ~ByteStream() = default;
  // Both must be called on the io_context's thread; the buffers must outlive the call.
  virtual void asyncReadSome(boost::asio::mutable_buffer buffer, Handler done) = 0;
  virtual void asyncWriteAll(boost::asio::const_buffer buffer, Handler done) = 0;
  virtual void close() noexcept = 0;
  virtual bool isSerial() const = 0;
};

using OpenHandler = std::function<void(std::string error, std::unique_ptr<ByteStream>)>;

// Opens `endpoint` and calls `done` on the io thread with the stream, or with an error
// message naming the endpoint (and a hint where one helps). TCP connects within
// `timeout`; a serial port is set to 8N1, no flow control, at the endpoint's baud (§5).
void asyncOpenStream(boost::asio::io_context& io, const RobotEndpoint& endpoint,
                     std::chrono::milliseconds timeout, OpenHandler done);

}  // namespace wmr::pioneer
