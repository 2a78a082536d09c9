#pragma once
// The embedded simulator's non-idealities. Each is off by default and each random one is
// seeded, so that a run is repeatable and users can switch the effects on one at a time.
#include <cstdint>
#include <string>

namespace wmr {

struct SimulatorOptions {
  // Gaussian measurement noise on the reported pose (standard deviations).
  bool noise = false;
  double noisePosition = 0.005;  // m
  double noiseHeading = 0.005;   // rad

  // The command of step k takes effect at step k + 1, as when a command arrives one
  // control period late.
  bool actuationDelay = false;

  // Velocities ramp toward the command at bounded rates instead of jumping; the default
  // values are the Pioneer 3-AT's (TransAccel/TransDecel 300 mm/s^2, RotAccel/RotDecel
  // 100 deg/s^2). The paper blames its oscillations on these unmodelled accelerations.
  bool accelerationLimits = false;
  double maxLinearAcceleration = 0.3;       // m/s^2
  double maxAngularAcceleration = 1.74533;  // rad/s^2 (100 deg/s^2)

  // Wheel slip: the achieved velocities are the commanded ones scaled by these factors,
  // with a seeded random spread around them.
  bool slip = false;
  double slipLinear = 0.95;   // fraction of the commanded v achieved
  double slipAngular = 0.90;  // fraction of the commanded omega achieved (skid steering)
  double slipSpread = 0.02;   // standard deviation of the factors, per step

  // The Pioneer's command resolution: v in whole mm/s, omega in whole deg/s.
  bool quantization = false;

  std::uint32_t seed = 1;
  // Integration substeps per control period for the motion between measurements.
  int substeps = 20;

  // One line that names the effects turned on, "ideal" when none.
  std::string describe() const;
};

}  // namespace wmr
