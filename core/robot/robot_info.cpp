#include "core/robot/robot_info.hpp"

#include <algorithm>
#include <type_traits>
#include <variant>
#include <vector>

namespace wmr::pioneer {

std::optional<RobotIdentity> decodeIdentity(const Packet& p) {
  if (p.id != kSync2Reply) return std::nullopt;
  Reader r(p.data);
  auto name = r.cstring(), cls = r.cstring(), sub = r.cstring();
  if (!name || !cls || !sub) return std::nullopt;
  return RobotIdentity{*name, *cls, *sub};
}

Packet encodeIdentity(const RobotIdentity& id) {
  Packet p{kSync2Reply, {}};
  putCString(p.data, id.name);
  putCString(p.data, id.robotClass);
  putCString(p.data, id.subclass);
  return p;
}

namespace {

// One field of the CONFIG layout, as a pointer into RobotConfig, so that the decoder and
// the encoder walk the same list and cannot drift apart.
using Field = std::variant<std::uint8_t RobotConfig::*, std::uint16_t RobotConfig::*,
                           std::int16_t RobotConfig::*, std::string RobotConfig::*>;

const std::vector<Field>& requiredFields() {
  using C = RobotConfig;
  static const std::vector<Field> f{
      &C::robotClass, &C::subclass,   &C::serialNumber, &C::fourMotors,  &C::rotVelTop,
      &C::transVelTop, &C::rotAccTop, &C::transAccTop,  &C::pwmMax,      &C::name,
      &C::sipCycleMs, &C::hostBaud,   &C::aux1Baud,     &C::gripper,     &C::frontSonar,
      &C::rearSonar,  &C::lowBattery, &C::revCount,     &C::watchdogMs};
  return f;
}

const std::vector<Field>& optionalFields() {
  using C = RobotConfig;
  static const std::vector<Field> f{
      &C::normalMotorPackets, &C::stallPwm,    &C::stallCount,  &C::joyVel,
      &C::joyRotVel,          &C::rotVelMax,   &C::transVelMax, &C::rotAccel,
      &C::rotDecel,           &C::rotKP,       &C::rotKV,       &C::rotKI,
      &C::transAccel,         &C::transDecel,  &C::transKP,     &C::transKV,
      &C::transKI,            &C::frontBumps,  &C::rearBumps,   &C::chargerType,
      &C::sonarCycle,         &C::autobaud,    &C::gyroType,    &C::driftFactor,
      &C::aux2Baud,           &C::aux3Baud,    &C::ticksPerMm,  &C::shutdownVoltage,
      &C::firmwareVersion,    &C::gyroCW,      &C::gyroCCW,     &C::kinematicsDelay};
  return f;
}

bool readField(Reader& r, RobotConfig& c, const Field& f) {
  return std::visit(
      [&](auto member) -> bool {
        using T = std::remove_reference_t<decltype(c.*member)>;
        std::optional<T> v;
        if constexpr (std::is_same_v<T, std::uint8_t>) v = r.u8();
        else if constexpr (std::is_same_v<T, std::uint16_t>) v = r.u16();
        else if constexpr (std::is_same_v<T, std::int16_t>) v = r.s16();
        else v = r.cstring();
        if (!v) return false;
        c.*member = *v;
        return true;
      },
      f);
}

void writeField(Bytes& out, const RobotConfig& c, const Field& f) {
  std::visit(
      [&](auto member) {
        using T = std::remove_cvref_t<decltype(c.*member)>;
        if constexpr (std::is_same_v<T, std::uint8_t>) putU8(out, c.*member);
        else if constexpr (std::is_same_v<T, std::uint16_t>) putU16(out, c.*member);
        else if constexpr (std::is_same_v<T, std::int16_t>) putS16(out, c.*member);
        else putCString(out, c.*member);
      },
      f);
}

}  // namespace

std::optional<RobotConfig> decodeConfig(const Packet& p) {
  if (p.id != kConfigPacket) return std::nullopt;
  RobotConfig c;
  Reader r(p.data);
  for (const Field& f : requiredFields())
    if (!readField(r, c, f)) return std::nullopt;
  for (const Field& f : optionalFields()) {
    if (!readField(r, c, f)) break;
    ++c.fieldsAfterWatchdog;
  }
  return c;
}

Packet encodeConfig(const RobotConfig& c) {
  Packet p{kConfigPacket, {}};
  for (const Field& f : requiredFields()) writeField(p.data, c, f);
  const auto& opt = optionalFields();
  const auto n = static_cast<std::size_t>(
      std::clamp(c.fieldsAfterWatchdog, 0, static_cast<int>(opt.size())));
  for (std::size_t i = 0; i < n; ++i) writeField(p.data, c, opt[i]);
  return p;
}

}  // namespace wmr::pioneer
