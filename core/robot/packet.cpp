#include "core/robot/packet.hpp"

#include <cstdlib>

namespace wmr::pioneer {

std::uint16_t checksum(std::span<const std::uint8_t> body) {
  std::uint16_t sum = 0;
  std::size_t i = 0;
  for (; i + 1 < body.size(); i += 2)
    sum = static_cast<std::uint16_t>(sum + ((body[i] << 8) | body[i + 1]));
  if (i < body.size()) sum = static_cast<std::uint16_t>(sum ^ body[i]);
  return sum;
}

Bytes frame(const Packet& p) {
  const std::size_t len = 1 + p.data.size() + 2;
  if (len > 0xFF)
    throw EncodeError("packet " + std::to_string(p.id) + " too long: LEN " +
                      std::to_string(len) + " does not fit in one byte");
  Bytes out;
  out.reserve(len + 3);
  out.push_back(kHeader0);
  out.push_back(kHeader1);
  out.push_back(static_cast<std::uint8_t>(len));
  out.push_back(p.id);
  out.insert(out.end(), p.data.begin(), p.data.end());
  const std::uint16_t sum = checksum(std::span<const std::uint8_t>(out).subspan(3));
  out.push_back(static_cast<std::uint8_t>(sum >> 8));  // high byte first, unlike the data
  out.push_back(static_cast<std::uint8_t>(sum & 0xFF));
  return out;
}

Bytes intArgument(int value) {
  if (value < -kMaxIntArgument || value > kMaxIntArgument)
    throw EncodeError("integer argument " + std::to_string(value) + " outside +-" +
                      std::to_string(kMaxIntArgument));
  const unsigned magnitude = static_cast<unsigned>(std::abs(value));
  return {value < 0 ? kArgNegative : kArgPositive, static_cast<std::uint8_t>(magnitude & 0xFF),
          static_cast<std::uint8_t>(magnitude >> 8)};
}

Bytes stringArgument(const std::string& s, bool withNul) {
  if (s.size() > kMaxStringArgument)
    throw EncodeError("string argument of " + std::to_string(s.size()) + " bytes; ARIA allows " +
                      std::to_string(kMaxStringArgument));
  Bytes out;
  out.reserve(s.size() + 3);
  out.push_back(kArgString);
  out.push_back(static_cast<std::uint8_t>(s.size()));
  for (char c : s) out.push_back(static_cast<std::uint8_t>(c));
  if (withNul) out.push_back(0);  // ARIA's comStr() habit (§1)
  return out;
}

std::optional<Argument> parseArgument(std::span<const std::uint8_t> data) {
  Argument a;
  if (data.empty()) return a;
  switch (data[0]) {
    case kArgPositive:
    case kArgNegative: {
      if (data.size() < 3) return std::nullopt;
      const int magnitude = data[1] | (data[2] << 8);
      a.kind = Argument::Kind::Int;
      a.value = data[0] == kArgNegative ? -magnitude : magnitude;
      return a;
    }
    case kArgString: {
      if (data.size() < 2 || data.size() < 2u + data[1]) return std::nullopt;
      a.kind = Argument::Kind::String;
      a.text.assign(data.begin() + 2, data.begin() + 2 + data[1]);
      return a;
    }
    default: return std::nullopt;
  }
}

std::optional<std::uint8_t> Reader::u8() {
  if (remaining() < 1) return std::nullopt;
  return data_[pos_++];
}

std::optional<std::int8_t> Reader::s8() {
  auto v = u8();
  if (!v) return std::nullopt;
  return static_cast<std::int8_t>(*v);
}

std::optional<std::uint16_t> Reader::u16() {
  if (remaining() < 2) return std::nullopt;
  const auto v = static_cast<std::uint16_t>(data_[pos_] | (data_[pos_ + 1] << 8));
  pos_ += 2;
  return v;
}

std::optional<std::int16_t> Reader::s16() {
  auto v = u16();
  if (!v) return std::nullopt;
  return static_cast<std::int16_t>(*v);
}

std::optional<std::uint32_t> Reader::u32() {
  if (remaining() < 4) return std::nullopt;
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | data_[pos_ + static_cast<std::size_t>(i)];
  pos_ += 4;
  return v;
}

std::optional<std::string> Reader::cstring() {
  for (std::size_t i = pos_; i < data_.size(); ++i) {
    if (data_[i] != 0) continue;
    std::string s(data_.begin() + static_cast<std::ptrdiff_t>(pos_),
                  data_.begin() + static_cast<std::ptrdiff_t>(i));
    pos_ = i + 1;
    return s;
  }
  return std::nullopt;
}

void putU8(Bytes& out, std::uint8_t v) { out.push_back(v); }

void putU16(Bytes& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xFF));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}

void putS16(Bytes& out, std::int16_t v) { putU16(out, static_cast<std::uint16_t>(v)); }

void putU32(Bytes& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF));
}

void putCString(Bytes& out, const std::string& s) {
  out.insert(out.end(), s.begin(), s.end());
  out.push_back(0);
}

}  // namespace wmr::pioneer
