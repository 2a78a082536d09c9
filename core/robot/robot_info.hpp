#pragma once
// What the robot says about itself: the SYNC2 reply (§2) and the CONFIG packet 0x20 (§2
// "CONFIG packet (0x20) layout").
#include <cstdint>
#include <optional>
#include <string>

#include "core/robot/packet.hpp"

namespace wmr::pioneer {

// SYNC2 reply: three NUL-terminated strings.
struct RobotIdentity {
  std::string name;       // e.g. "AMRISim"
  std::string robotClass;  // "Pioneer"
  std::string subclass;   // "p3at", "p3at-sh"
};
std::optional<RobotIdentity> decodeIdentity(const Packet& p);  // needs ID 2 and 3 strings
Packet encodeIdentity(const RobotIdentity& id);

// CONFIG packet, in the documented order. Fields up to the watchdog time are required;
// those after it are read while bytes remain (`fieldsAfterWatchdog` says how far).
struct RobotConfig {
  std::string robotClass, subclass, serialNumber;
  std::uint8_t fourMotors = 0;  // the unnamed byte after the serial number
  std::uint16_t rotVelTop = 0, transVelTop = 0, rotAccTop = 0, transAccTop = 0, pwmMax = 0;
  std::string name;
  std::uint8_t sipCycleMs = 0, hostBaud = 0, aux1Baud = 0;
  std::uint16_t gripper = 0, frontSonar = 0;
  std::uint8_t rearSonar = 0;
  std::uint16_t lowBattery = 0, revCount = 0, watchdogMs = 0;
  // --- optional from here on
  std::uint8_t normalMotorPackets = 0;
  std::uint16_t stallPwm = 0, stallCount = 0, joyVel = 0, joyRotVel = 0;
  std::uint16_t rotVelMax = 0, transVelMax = 0, rotAccel = 0, rotDecel = 0;
  std::uint16_t rotKP = 0, rotKV = 0, rotKI = 0;
  std::uint16_t transAccel = 0, transDecel = 0;
  std::uint16_t transKP = 0, transKV = 0, transKI = 0;
  std::uint8_t frontBumps = 0, rearBumps = 0, chargerType = 0, sonarCycle = 0, autobaud = 0,
               gyroType = 0;
  std::int16_t driftFactor = 0;
  std::uint8_t aux2Baud = 0, aux3Baud = 0;
  std::uint16_t ticksPerMm = 0, shutdownVoltage = 0;
  std::string firmwareVersion;
  std::uint16_t gyroCW = 0, gyroCCW = 0;
  std::uint8_t kinematicsDelay = 0;
  // How many of the optional fields were present (0 .. kOptionalFields).
  int fieldsAfterWatchdog = 0;
  static constexpr int kOptionalFields = 32;
};
std::optional<RobotConfig> decodeConfig(const Packet& p);
// Writes the first `fieldsAfterWatchdog` optional fields.
Packet encodeConfig(const RobotConfig& c);

}  // namespace wmr::pioneer
