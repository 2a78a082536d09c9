#pragma once
// Pose from SIP odometry as ARIA accumulates it (§4 "Position wraparound and
// accumulation"): 15-bit positions differenced against the previous SIP, wrap-around
// undone, heading deltas normalised, so the pose is continuous across any number of wraps.
#include <cstdint>
#include <optional>
#include <string>

#include "core/model/types.hpp"
#include "core/robot/conversion.hpp"
#include "core/robot/sip.hpp"

namespace wmr::pioneer {

class OdometryAccumulator {
 public:
  explicit OdometryAccumulator(ConversionFactors f = {});

  // ARIA's start: the first SIP only seeds, the pose is (0, 0, 0) wherever the robot's
  // own odometry stands.
  void seedRelative(const Sip& s);
  // After SETO: the raw fields already count from the robot's new origin, read as signed
  // 15-bit numbers, so the pose is the robot's own odometry.
  void seedAbsolute(const Sip& s);

  // Adds the motion since the previous SIP. A delta that would need more than `maxStep`
  // metres (or `maxTurn` radians) is refused and leaves the pose alone: after a corrupt
  // packet that passed the checksum, or an odometry reset we did not ask for, it is not a
  // motion the robot made. `what` then says why.
  bool update(const Sip& s, double maxStep, double maxTurn, std::string* what = nullptr);

  bool seeded() const { return seeded_; }
  // (x, y, theta) in m, m, rad; theta continuous.
  const State& pose() const { return pose_; }
  const ConversionFactors& factors() const { return f_; }

  // §4: the robot may wrap freely but must move less than 0x1000 units between SIPs.
  static int positionDelta(std::uint16_t now, std::uint16_t before);
  static int signed15(std::uint16_t raw);

 private:
  ConversionFactors f_;
  bool seeded_ = false;
  std::uint16_t lastX_ = 0, lastY_ = 0;
  std::int16_t lastTh_ = 0;
  State pose_ = State::Zero();
};

}  // namespace wmr::pioneer
