#pragma once
// The standard server information packet, SIP, types 0x32/0x33 (§4 of
// docs/protocol.md): the raw fields as they travel, and their physical meaning.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/robot/conversion.hpp"
#include "core/robot/packet.hpp"

namespace wmr::pioneer {

struct SonarReading {
  std::uint8_t number = 0;
  std::uint16_t range = 0;  // x RangeConvFactor -> mm
  bool operator==(const SonarReading&) const = default;
};

// Raw fields. The tail after the sonar readings is optional (older firmware sends less):
// `tailLength` says how many of its bytes were present, and the has*() helpers which
// fields that covers.
struct Sip {
  std::uint8_t type = kSipStopped;
  std::uint16_t xpos = 0, ypos = 0;  // only the low 15 bits mean anything (§4)
  std::int16_t thpos = 0;
  std::int16_t leftVel = 0, rightVel = 0;
  std::uint8_t battery = 0;          // 0.1 V
  std::uint16_t stallBumpers = 0;
  std::int16_t control = 0;
  std::uint16_t flags = 0;
  std::uint8_t compass = 0;
  std::vector<SonarReading> sonar;

  std::size_t tailLength = 0;
  std::uint8_t gripperState = 0, analogPort = 0, analog = 0, digin = 0, digout = 0;
  std::uint16_t batteryX10 = 0;
  std::uint8_t chargeState = 0;
  std::int16_t rotVel = 0;  // 0.1 deg/s
  std::uint16_t faultFlags = 0;
  std::int16_t latVel = 0;
  std::int8_t temperature = 0;
  std::int8_t stateOfCharge = 0;
  std::uint32_t controllerTime = 0, flags3 = 0;

  // Tail byte counts at which each optional field is complete (§4 "+n" offsets).
  static constexpr std::size_t kTailBatteryEnd = 7;
  static constexpr std::size_t kTailRotVelEnd = 10;
  static constexpr std::size_t kTailFull = 24;
  bool hasRotVel() const { return tailLength >= kTailRotVelEnd; }
  bool hasBatteryX10() const { return tailLength >= kTailBatteryEnd; }

  bool operator==(const Sip&) const = default;
};

// nullopt when `p` is not a SIP or is too short for its fixed part and its sonar
// readings. A tail that ends inside a field is cut back to the last whole field.
std::optional<Sip> decodeSip(const Packet& p);
// The inverse. `tailLength` must end on a field boundary; it is cut back to one if not.
Packet encodeSip(const Sip& sip);

// What the raw fields mean, in SI units (§4 conversions).
struct SipReading {
  double v = 0.0;       // m/s, (left + right) / 2
  double omega = 0.0;   // rad/s, from the rotvel field, else (right - left)/2 x DiffConv
  double battery = 0.0;  // V
  bool motorsEnabled = false;  // flags bit 0
  bool eStop = false;          // flags bit 5
  bool leftStall = false;      // stall bit 0
  bool rightStall = false;     // stall bit 8
};
SipReading readSip(const Sip& sip, const ConversionFactors& f);

}  // namespace wmr::pioneer
