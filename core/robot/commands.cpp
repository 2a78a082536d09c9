#include "core/robot/commands.hpp"

#include <algorithm>
#include <cmath>

#include "core/model/angle.hpp"

namespace wmr::pioneer {

Bytes bareCommand(Command c) { return frame(Packet{static_cast<std::uint8_t>(c), {}}); }

Bytes intCommand(Command c, int value) {
  return frame(Packet{static_cast<std::uint8_t>(c), intArgument(value)});
}

Bytes sync0() { return bareCommand(Command::Sync0); }
Bytes sync1() { return bareCommand(Command::Sync1); }
Bytes sync2() { return bareCommand(Command::Sync2); }
Bytes openCommand() { return intCommand(Command::Open, 1); }
Bytes closeCommand() { return intCommand(Command::Close, 1); }
Bytes enableCommand(bool on) { return intCommand(Command::Enable, on ? 1 : 0); }
Bytes configRequest() { return intCommand(Command::Config, 1); }
Bytes pulseCommand() { return bareCommand(Command::Pulse); }
Bytes setOdometryCommand() { return bareCommand(Command::SetOdometry); }

Bytes velCommand(int mmPerSecond) { return intCommand(Command::Vel, mmPerSecond); }
Bytes rotVelCommand(int degPerSecond) { return intCommand(Command::RotVel, degPerSecond); }
Bytes setVelMaxCommand(int mmPerSecond) {
  return intCommand(Command::SetVelMax, std::abs(mmPerSecond));
}
Bytes setRotVelMaxCommand(int degPerSecond) {
  return intCommand(Command::SetRotVelMax, std::abs(degPerSecond));
}
Bytes setAccelCommand(int mmPerSecond2) { return intCommand(Command::SetAccel, mmPerSecond2); }
Bytes setRotAccelCommand(int degPerSecond2) {
  return intCommand(Command::SetRotAccel, degPerSecond2);
}
Bytes eStopCommand() { return bareCommand(Command::EStop); }

Control VelocityCommand::toControl() const {
  return Control(mmPerSecond / 1000.0, degToRad(static_cast<double>(degPerSecond)));
}

namespace {

int roundToArgument(double x) {
  if (!std::isfinite(x)) return 0;
  const double r = std::round(x);
  return static_cast<int>(std::clamp(r, -double(kMaxIntArgument), double(kMaxIntArgument)));
}

// The whole number of units nearest to `x` with lo <= n * unit <= hi (lo <= 0 <= hi, so
// zero always qualifies).
int nearestInside(double x, double unit, double lo, double hi) {
  int n = roundToArgument(x / unit);
  // A tiny slack keeps exact bounds such as 0.6 m/s = 600 mm/s representable despite
  // rounding in the division.
  const double slack = 1e-9;
  if (n * unit > hi + slack) n = static_cast<int>(std::floor(hi / unit + slack));
  if (n * unit < lo - slack) n = static_cast<int>(std::ceil(lo / unit - slack));
  return std::clamp(n, -kMaxIntArgument, kMaxIntArgument);
}

}  // namespace

VelocityCommand quantizeVelocity(double v, double omega) {
  return {roundToArgument(v * 1000.0), roundToArgument(radToDeg(omega))};
}

VelocityCommand quantizeWithin(const Control& u, const InputBounds& bounds) {
  const Control c = bounds.clamp(u);
  return {nearestInside(c(0), 0.001, bounds.v_min, bounds.v_max),
          nearestInside(c(1), degToRad(1.0), bounds.omega_min, bounds.omega_max)};
}

}  // namespace wmr::pioneer
