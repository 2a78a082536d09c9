#pragma once
// Numbers of the Pioneer (ARCOS / P2OS) protocol, docs/protocol.md. Kept in
// one place so that the client, the emulator and the tests cannot disagree about them.
#include <cstddef>
#include <cstdint>

namespace wmr::pioneer {

// §1 framing.
inline constexpr std::uint8_t kHeader0 = 0xFA;
inline constexpr std::uint8_t kHeader1 = 0xFB;
// LEN counts ID + data + 2 checksum bytes, so a bare command has LEN 3 (§1).
inline constexpr std::size_t kMinLength = 3;
// AMRISim's receiver warns above this LEN; nothing we send or expect comes near it (§1).
inline constexpr std::size_t kDefaultMaxLength = 207;
// ARIA refuses longer string arguments (§1).
inline constexpr std::size_t kMaxStringArgument = 199;

// §1 argument types of client → robot commands.
inline constexpr std::uint8_t kArgPositive = 0x3B;
inline constexpr std::uint8_t kArgNegative = 0x1B;
inline constexpr std::uint8_t kArgString = 0x2B;
// Integers travel as a 16-bit magnitude with the sign in the type byte; ARIA's comInt()
// takes a short, so we never send more than this.
inline constexpr int kMaxIntArgument = 32767;

// §7 command numbers (client → robot). Several share a number with a sync step.
enum class Command : std::uint8_t {
  Sync0 = 0,
  Pulse = 0,
  Sync1 = 1,
  Open = 1,
  Sync2 = 2,
  Close = 2,
  Enable = 4,
  SetAccel = 5,   // SETA: + acceleration, − deceleration, mm/s²
  SetVelMax = 6,  // SETV, mm/s
  SetOdometry = 7,  // SETO
  Rotate = 9,
  SetRotVelMax = 10,  // SETRV, deg/s
  Vel = 11,           // mm/s
  Config = 18,
  RotVel = 21,        // RVEL, deg/s
  SetRotAccel = 23,   // SETRA, deg/s²
  Stop = 29,
  EStop = 55,
  EStopAlt = 57,  // AMRISim takes it as ESTOP too (§3)
};

// §2, §4 packet types (robot → client).
inline constexpr std::uint8_t kSipStopped = 0x32;
inline constexpr std::uint8_t kSipMoving = 0x33;
inline constexpr std::uint8_t kConfigPacket = 0x20;
inline constexpr std::uint8_t kSync2Reply = 0x02;

inline constexpr bool isSip(std::uint8_t id) { return id == kSipStopped || id == kSipMoving; }

// §5: simulators listen here; ARIA's -rrtp default.
inline constexpr std::uint16_t kDefaultTcpPort = 8101;
// §5: ARIA's default serial rate before any HOSTBAUD switch.
inline constexpr unsigned kDefaultBaud = 9600;

}  // namespace wmr::pioneer
