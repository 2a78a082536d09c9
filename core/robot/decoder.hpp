#pragma once
// Streaming packet decoder (§1 receiver behaviour): feed it byte chunks of any size as
// they arrive, take complete packets out. Bad input is normal on a serial line or a
// lossy bridge, so every kind of it is counted and skipped, never thrown.
#include <cstdint>
#include <optional>
#include <span>

#include "core/robot/packet.hpp"

namespace wmr::pioneer {

struct DecoderStatistics {
  std::uint64_t packets = 0;           // good packets handed out
  std::uint64_t checksumErrors = 0;    // framed, but the checksum did not match
  std::uint64_t shortPackets = 0;      // LEN below 3: cannot even hold ID + checksum
  std::uint64_t oversizedPackets = 0;  // LEN above the limit
  std::uint64_t droppedBytes = 0;      // bytes that ended up in no good packet
};

class PacketDecoder {
 public:
  explicit PacketDecoder(std::size_t maxLength = kDefaultMaxLength);

  void feed(std::span<const std::uint8_t> bytes);
  // The next complete, checksum-verified packet, or nullopt until more bytes arrive.
  std::optional<Packet> next();

  // Forgets buffered bytes (counted as dropped), e.g. when ARIA flushes input (§2).
  void clear();
  std::size_t buffered() const { return buffer_.size(); }
  const DecoderStatistics& statistics() const { return stats_; }

 private:
  void drop(std::size_t n);

  std::size_t maxLength_;
  Bytes buffer_;
  DecoderStatistics stats_;
};

}  // namespace wmr::pioneer
