#pragma once
// The values PioneerClient hands out: options, the latest robot state and statistics.
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/model/types.hpp"
#include "core/robot/conversion.hpp"
#include "core/robot/sip.hpp"

namespace wmr::pioneer {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// A failed connection sequence or a request the link could not serve; the message says
// what happened and, where there is one, what to try.
struct PioneerError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct PioneerClientOptions {
  milliseconds connectTimeout{5000};  // TCP connect
  // §2: ARIA waits up to 1 s for each sync reply, gives up when more than 5 tries in a row
  // got no answer, and after 50 tries in all.
  milliseconds syncTimeout{1000};
  int maxSilentTries = 6;
  int maxSyncTries = 50;
  // §2.4: CONFIG is asked for every 200 ms for up to 1 s; without it we go on with the
  // defaults (it only informs, e.g. of the watchdog time).
  bool requestConfig = true;
  milliseconds configRetry{200};
  milliseconds configTimeout{1000};
  bool enableMotors = true;          // §2.5 ENABLE 1 after OPEN
  milliseconds firstSipTimeout{2000};  // after OPEN the robot must start sending SIPs
  // §2.6: ARIA's 100 ms cycle; VEL/RVEL re-sent at least every 500 ms, PULSE when nothing
  // else went out for 500 ms.
  milliseconds cycle{100};
  milliseconds keepAlive{500};
  // A velocity command not renewed by commandVelocity() for this long is replaced by zero,
  // so a hung control loop cannot keep the robot moving through our keep-alive (0: off).
  milliseconds commandExpiry{1000};
  // No SIP for this long: command zero and report the link as lost (0: off; the plant
  // sets it). ARIA drops a connection that has been silent for 8 s.
  milliseconds sipTimeout{0};
  milliseconds connectionTimeout{8000};
  // §2.7: ENABLE 0, 100 ms, CLOSE 1, then up to this long for the bytes to leave.
  milliseconds closeLinger{1000};
  // SETO is confirmed by a SIP within this distance/angle of (0, 0, 0), re-sent every
  // `odometryRetry` until `odometryTimeout`.
  double odometryZeroDistance = 0.03;  // m
  double odometryZeroAngle = 0.05;     // rad
  milliseconds odometryRetry{500};
  milliseconds odometryTimeout{2000};
  // Apparent motion between two SIPs faster than this is refused (not the robot moving,
  // see OdometryAccumulator); this many refusals in a row are an odometry fault.
  double maxSipSpeed = 3.0;      // m/s; a P3-AT tops out at 1.2
  double maxSipTurnRate = 12.0;  // rad/s; 300 deg/s is 5.2
  int implausibleLimit = 3;
  // Factors instead of those the subclass implies (§9: "let the user override").
  std::optional<ConversionFactors> factors;
  // Progress and warnings, called from the client's threads.
  std::function<void(const std::string&)> log;
};

struct RobotSnapshot {
  bool valid = false;          // a SIP has arrived since connect()
  std::uint64_t sequence = 0;  // SIPs taken in since connect()
  Clock::time_point received;  // when the newest one arrived (steady clock)
  // The robot's SIP period and the jitter of the arrivals, estimated from the last 64
  // arrivals (SipTiming), s; 0 before two SIPs.
  double period = 0.0, jitter = 0.0;
  // Odometry pose (m, m, rad, theta continuous) in the robot's odometry frame after
  // resetOdometry(), otherwise relative to where the robot stood at connect() (as ARIA).
  State pose = State::Zero();
  SipReading reading;  // velocities, battery, motors, stall
  Sip raw;
  std::string odometryFault;  // not empty: the pose can no longer be trusted
};

struct ClientStatistics {
  bool connected = false;
  std::string endpoint;
  std::string lastError;
  std::uint64_t packetsReceived = 0, sipsReceived = 0, otherPackets = 0;
  std::uint64_t malformedSips = 0, implausibleSips = 0;
  std::uint64_t checksumErrors = 0, shortPackets = 0, oversizedPackets = 0, droppedBytes = 0;
  std::uint64_t packetsSent = 0, bytesSent = 0;
  std::uint64_t syncTries = 0, commandsExpired = 0;
  double packetsPerSecond = 0.0, sipsPerSecond = 0.0;  // over the last second or so
};

}  // namespace wmr::pioneer
