#pragma once
// Where the robot is: "tcp:HOST[:PORT]" (a simulator or a serial-to-network bridge, §5)
// or "serial:DEVICE[:BAUD]" (the controller's host port, §5).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/robot/protocol.hpp"

namespace wmr::pioneer {

struct EndpointError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct RobotEndpoint {
  enum class Kind { Tcp, Serial };
  Kind kind = Kind::Tcp;
  std::string host = "127.0.0.1";  // tcp
  std::uint16_t port = kDefaultTcpPort;
  std::string device;              // serial
  unsigned baud = kDefaultBaud;

  static RobotEndpoint tcp(std::string host, std::uint16_t port = kDefaultTcpPort);
  static RobotEndpoint serial(std::string device, unsigned baud = kDefaultBaud);
  // The canonical spelling, which parseRobotEndpoint() reads back unchanged.
  std::string describe() const;
};

// Accepts "tcp:HOST", "tcp:HOST:PORT", "tcp:[IPV6]:PORT", "serial:DEVICE",
// "serial:DEVICE:BAUD". Throws EndpointError saying what is wrong and what is expected.
RobotEndpoint parseRobotEndpoint(std::string_view spec);

}  // namespace wmr::pioneer
