#pragma once
// Pioneer packets (§1 of docs/protocol.md): framing, checksum and the argument types of
// client commands. Pure functions over byte vectors; nothing here knows about sockets.
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/robot/protocol.hpp"

namespace wmr::pioneer {

using Bytes = std::vector<std::uint8_t>;

// A packet without its frame: the ID byte and the data between ID and checksum.
struct Packet {
  std::uint8_t id = 0;
  Bytes data;
  bool operator==(const Packet&) const = default;
};

// Thrown when asked to encode something the protocol cannot carry.
struct EncodeError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// §1 checksum over `body` (ID up to the last data byte): big-endian 16-bit pairs added
// modulo 2^16, an odd last byte XORed into the low byte.
std::uint16_t checksum(std::span<const std::uint8_t> body);

// FA FB LEN ID data CHK_hi CHK_lo. Throws EncodeError when LEN would not fit in a byte.
Bytes frame(const Packet& p);

// Client command arguments, §1 table.
Bytes intArgument(int value);  // 0x3B / 0x1B + magnitude LSB first; |value| <= 32767
Bytes stringArgument(const std::string& s, bool withNul);  // 0x2B, length, chars [, NUL]

// A decoded client argument, as the robot side reads it.
struct Argument {
  enum class Kind { None, Int, String };
  Kind kind = Kind::None;
  int value = 0;
  std::string text;
};
// nullopt for data that is not one well-formed argument (unknown type byte, too short).
// Bytes after a complete argument are allowed: AMRISim's SETO may carry more than one.
std::optional<Argument> parseArgument(std::span<const std::uint8_t> data);

// Little-endian readers for robot → client layouts (§4): they advance `pos` and return
// nullopt when the data end first, so callers can read optional tails field by field.
class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> data) : data_(data) {}
  std::optional<std::uint8_t> u8();
  std::optional<std::int8_t> s8();
  std::optional<std::uint16_t> u16();
  std::optional<std::int16_t> s16();
  std::optional<std::uint32_t> u32();
  std::optional<std::string> cstring();  // NUL-terminated; nullopt if no NUL
  std::size_t remaining() const { return data_.size() - pos_; }
  std::size_t position() const { return pos_; }

 private:
  std::span<const std::uint8_t> data_;
  std::size_t pos_ = 0;
};

// The matching little-endian writers, for the emulator and for test vectors.
void putU8(Bytes& out, std::uint8_t v);
void putU16(Bytes& out, std::uint16_t v);
void putS16(Bytes& out, std::int16_t v);
void putU32(Bytes& out, std::uint32_t v);
void putCString(Bytes& out, const std::string& s);

}  // namespace wmr::pioneer
