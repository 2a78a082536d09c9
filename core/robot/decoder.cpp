#include "core/robot/decoder.hpp"

#include <algorithm>

namespace wmr::pioneer {

PacketDecoder::PacketDecoder(std::size_t maxLength)
    : maxLength_(std::clamp<std::size_t>(maxLength, kMinLength, 0xFF)) {}

void PacketDecoder::feed(std::span<const std::uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

void PacketDecoder::drop(std::size_t n) {
  n = std::min(n, buffer_.size());
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(n));
  stats_.droppedBytes += n;
}

void PacketDecoder::clear() { drop(buffer_.size()); }

std::optional<Packet> PacketDecoder::next() {
  for (;;) {
    // Hunt for FA (§1); everything before it is garbage.
    const auto fa = std::find(buffer_.begin(), buffer_.end(), kHeader0);
    drop(static_cast<std::size_t>(fa - buffer_.begin()));
    if (buffer_.size() < 3) return std::nullopt;
    if (buffer_[1] != kHeader1) {
      drop(1);
      continue;
    }
    const std::size_t len = buffer_[2];
    // A rejected header or packet gives up only its FA byte and the hunt restarts right
    // after it, so that a good packet hidden behind a corrupt LEN is still found.
    if (len < kMinLength) {
      ++stats_.shortPackets;
      drop(1);
      continue;
    }
    if (len > maxLength_) {
      ++stats_.oversizedPackets;
      drop(1);
      continue;
    }
    if (buffer_.size() < len + 3) return std::nullopt;
    const std::span<const std::uint8_t> body(buffer_.data() + 3, len - 2);
    const std::uint16_t sent =
        static_cast<std::uint16_t>((buffer_[len + 1] << 8) | buffer_[len + 2]);
    if (checksum(body) != sent) {
      ++stats_.checksumErrors;
      drop(1);
      continue;
    }
    Packet p;
    p.id = body[0];
    p.data.assign(body.begin() + 1, body.end());
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(len + 3));
    ++stats_.packets;
    return p;
  }
}

}  // namespace wmr::pioneer
