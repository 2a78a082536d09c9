#include "core/robot/endpoint.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <optional>

namespace wmr::pioneer {

namespace {

constexpr std::string_view kForms =
    "expected tcp:HOST[:PORT] or serial:DEVICE[:BAUD], e.g. tcp:127.0.0.1:8101 or "
    "serial:/dev/ttyS0:9600";

// Rates a serial_port can be set to and a Pioneer controller speaks (§5 baud codes).
constexpr std::array<unsigned, 5> kBauds{9600, 19200, 38400, 57600, 115200};

std::optional<unsigned long> number(std::string_view s) {
  unsigned long v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

[[noreturn]] void fail(std::string_view spec, const std::string& why) {
  throw EndpointError("robot address '" + std::string(spec) + "': " + why + "; " +
                      std::string(kForms));
}

RobotEndpoint parseTcp(std::string_view spec, std::string_view rest) {
  std::string_view host = rest, port;
  if (!rest.empty() && rest.front() == '[') {
    const auto close = rest.find(']');
    if (close == std::string_view::npos) fail(spec, "missing ']' after the IPv6 address");
    host = rest.substr(1, close - 1);
    const std::string_view after = rest.substr(close + 1);
    if (!after.empty()) {
      if (after.front() != ':') fail(spec, "expected ':PORT' after ']'");
      port = after.substr(1);
      if (port.empty()) fail(spec, "empty port");
    }
  } else if (const auto colon = rest.rfind(':'); colon != std::string_view::npos) {
    if (rest.find(':') != colon) fail(spec, "an IPv6 address must be written in [brackets]");
    host = rest.substr(0, colon);
    port = rest.substr(colon + 1);
    if (port.empty()) fail(spec, "empty port");
  }
  if (host.empty()) fail(spec, "no host");
  RobotEndpoint e = RobotEndpoint::tcp(std::string(host));
  if (!port.empty()) {
    const auto n = number(port);
    if (!n || *n == 0 || *n > 65535)
      fail(spec, "port '" + std::string(port) + "' is not a number in 1..65535");
    e.port = static_cast<std::uint16_t>(*n);
  }
  return e;
}

RobotEndpoint parseSerial(std::string_view spec, std::string_view rest) {
  std::string_view device = rest;
  std::optional<unsigned> baud;
  // The last ':' introduces a baud rate only if what follows is a number, so a device
  // name that itself contains ':' still works.
  if (const auto colon = rest.rfind(':'); colon != std::string_view::npos) {
    const std::string_view tail = rest.substr(colon + 1);
    if (const auto n = number(tail)) {
      if (std::find(kBauds.begin(), kBauds.end(), *n) == kBauds.end())
        fail(spec, "baud rate " + std::string(tail) +
                       " is not one of 9600, 19200, 38400, 57600, 115200");
      baud = static_cast<unsigned>(*n);
      device = rest.substr(0, colon);
    }
  }
  if (device.empty()) fail(spec, "no serial device");
  return RobotEndpoint::serial(std::string(device), baud.value_or(kDefaultBaud));
}

}  // namespace

RobotEndpoint RobotEndpoint::tcp(std::string host, std::uint16_t port) {
  RobotEndpoint e;
  e.kind = Kind::Tcp;
  e.host = std::move(host);
  e.port = port;
  return e;
}

RobotEndpoint RobotEndpoint::serial(std::string device, unsigned baud) {
  RobotEndpoint e;
  e.kind = Kind::Serial;
  e.host.clear();
  e.device = std::move(device);
  e.baud = baud;
  return e;
}

std::string RobotEndpoint::describe() const {
  if (kind == Kind::Serial) return "serial:" + device + ":" + std::to_string(baud);
  const bool v6 = host.find(':') != std::string::npos;
  return "tcp:" + (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

RobotEndpoint parseRobotEndpoint(std::string_view spec) {
  const auto colon = spec.find(':');
  if (colon == std::string_view::npos) fail(spec, "no 'tcp:' or 'serial:' prefix");
  const std::string_view scheme = spec.substr(0, colon), rest = spec.substr(colon + 1);
  if (scheme == "tcp") return parseTcp(spec, rest);
  if (scheme == "serial") return parseSerial(spec, rest);
  fail(spec, "unknown kind '" + std::string(scheme) + "' (the prefix must be tcp: or serial:)");
}

}  // namespace wmr::pioneer
