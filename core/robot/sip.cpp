#include "core/robot/sip.hpp"

#include <algorithm>
#include <array>

#include "core/model/angle.hpp"

namespace wmr::pioneer {

namespace {

// Tail field boundaries (§4): gripper, analog port, analog, digin, digout, battery x10,
// charge state, rotvel, fault flags, latvel, temperature, state of charge, controller
// time, flags3.
constexpr std::array<std::size_t, 15> kTailBoundaries{0, 1, 2, 3, 4, 5, 7, 8, 10, 12, 14, 15, 16, 20, 24};

std::size_t wholeFields(std::size_t n) {
  std::size_t best = 0;
  for (std::size_t b : kTailBoundaries)
    if (b <= n) best = b;
  return best;
}

}  // namespace

std::optional<Sip> decodeSip(const Packet& p) {
  if (!isSip(p.id)) return std::nullopt;
  // The fixed part up to and including the sonar count is 19 bytes after the ID (§4).
  if (p.data.size() < 19) return std::nullopt;
  Sip s;
  s.type = p.id;
  Reader r(p.data);
  const auto x = r.u16(), y = r.u16();
  const auto th = r.s16(), l = r.s16(), rv = r.s16();
  const auto bat = r.u8();
  const auto stall = r.u16();
  const auto control = r.s16();
  const auto flags = r.u16();
  const auto compass = r.u8(), count = r.u8();
  s.xpos = *x;
  s.ypos = *y;
  s.thpos = *th;
  s.leftVel = *l;
  s.rightVel = *rv;
  s.battery = *bat;
  s.stallBumpers = *stall;
  s.control = *control;
  s.flags = *flags;
  s.compass = *compass;
  if (r.remaining() < 3u * *count) return std::nullopt;
  s.sonar.reserve(*count);
  for (unsigned i = 0; i < *count; ++i) {
    const auto number = r.u8();
    const auto range = r.u16();
    s.sonar.push_back({*number, *range});
  }
  s.tailLength = wholeFields(r.remaining());
  const auto take8 = [&](std::uint8_t& f) { f = r.u8().value_or(0); };
  const std::size_t n = s.tailLength;
  if (n >= 1) take8(s.gripperState);
  if (n >= 2) take8(s.analogPort);
  if (n >= 3) take8(s.analog);
  if (n >= 4) take8(s.digin);
  if (n >= 5) take8(s.digout);
  if (n >= 7) s.batteryX10 = r.u16().value_or(0);
  if (n >= 8) take8(s.chargeState);
  if (n >= 10) s.rotVel = r.s16().value_or(0);
  if (n >= 12) s.faultFlags = r.u16().value_or(0);
  if (n >= 14) s.latVel = r.s16().value_or(0);
  if (n >= 15) s.temperature = r.s8().value_or(0);
  if (n >= 16) s.stateOfCharge = r.s8().value_or(0);
  if (n >= 20) s.controllerTime = r.u32().value_or(0);
  if (n >= 24) s.flags3 = r.u32().value_or(0);
  return s;
}

Packet encodeSip(const Sip& s) {
  Packet p;
  p.id = isSip(s.type) ? s.type : kSipStopped;
  Bytes& d = p.data;
  putU16(d, s.xpos);
  putU16(d, s.ypos);
  putS16(d, s.thpos);
  putS16(d, s.leftVel);
  putS16(d, s.rightVel);
  putU8(d, s.battery);
  putU16(d, s.stallBumpers);
  putS16(d, s.control);
  putU16(d, s.flags);
  putU8(d, s.compass);
  const std::size_t count = std::min<std::size_t>(s.sonar.size(), 0xFF);
  putU8(d, static_cast<std::uint8_t>(count));
  for (std::size_t i = 0; i < count; ++i) {
    putU8(d, s.sonar[i].number);
    putU16(d, s.sonar[i].range);
  }
  const std::size_t n = wholeFields(s.tailLength);
  if (n >= 1) putU8(d, s.gripperState);
  if (n >= 2) putU8(d, s.analogPort);
  if (n >= 3) putU8(d, s.analog);
  if (n >= 4) putU8(d, s.digin);
  if (n >= 5) putU8(d, s.digout);
  if (n >= 7) putU16(d, s.batteryX10);
  if (n >= 8) putU8(d, s.chargeState);
  if (n >= 10) putS16(d, s.rotVel);
  if (n >= 12) putU16(d, s.faultFlags);
  if (n >= 14) putS16(d, s.latVel);
  if (n >= 15) putU8(d, static_cast<std::uint8_t>(s.temperature));
  if (n >= 16) putU8(d, static_cast<std::uint8_t>(s.stateOfCharge));
  if (n >= 20) putU32(d, s.controllerTime);
  if (n >= 24) putU32(d, s.flags3);
  return p;
}

SipReading readSip(const Sip& s, const ConversionFactors& f) {
  SipReading r;
  const double left = s.leftVel * f.velConv, right = s.rightVel * f.velConv;  // mm/s
  r.v = 0.5 * (left + right) / 1000.0;
  // The rotvel field is ten times finer than the wheel difference; ARIA prefers it too.
  r.omega = s.hasRotVel() ? degToRad(s.rotVel / 10.0) : 0.5 * (right - left) * f.diffConv;
  r.battery = (s.hasBatteryX10() && s.batteryX10 != 0 ? s.batteryX10 : s.battery) / 10.0;
  r.motorsEnabled = (s.flags & 0x0001) != 0;
  r.eStop = (s.flags & 0x0020) != 0;
  r.leftStall = (s.stallBumpers & 0x0001) != 0;
  r.rightStall = (s.stallBumpers & 0x0100) != 0;
  return r;
}

}  // namespace wmr::pioneer
