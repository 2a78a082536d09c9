#include "core/robot/odometry.hpp"

#include <cmath>
#include <sstream>

#include "core/model/angle.hpp"

namespace wmr::pioneer {

OdometryAccumulator::OdometryAccumulator(ConversionFactors f) : f_(f) {}

int OdometryAccumulator::positionDelta(std::uint16_t now, std::uint16_t before) {
  int d = static_cast<int>(now & 0x7FFF) - static_cast<int>(before & 0x7FFF);
  if (d > 0x1000) d -= 0x8000;
  else if (d < -0x1000) d += 0x8000;
  return d;
}

int OdometryAccumulator::signed15(std::uint16_t raw) {
  const int v = raw & 0x7FFF;
  return v >= 0x4000 ? v - 0x8000 : v;
}

void OdometryAccumulator::seedRelative(const Sip& s) {
  lastX_ = s.xpos;
  lastY_ = s.ypos;
  lastTh_ = s.thpos;
  pose_.setZero();
  seeded_ = true;
}

void OdometryAccumulator::seedAbsolute(const Sip& s) {
  seedRelative(s);
  pose_ = State(signed15(s.xpos) * f_.distConv / 1000.0, signed15(s.ypos) * f_.distConv / 1000.0,
                wrapAngle(s.thpos * f_.angleConv));
}

bool OdometryAccumulator::update(const Sip& s, double maxStep, double maxTurn,
                                 std::string* what) {
  if (!seeded_) {
    seedRelative(s);
    return true;
  }
  const double dx = positionDelta(s.xpos, lastX_) * f_.distConv / 1000.0;
  const double dy = positionDelta(s.ypos, lastY_) * f_.distConv / 1000.0;
  // The heading wraps at 4096 units; the normalised difference is harmless (§4).
  const double dth = wrapAngle((s.thpos - lastTh_) * f_.angleConv);
  const double step = std::hypot(dx, dy);
  if (step > maxStep || std::abs(dth) > maxTurn) {
    if (what) {
      std::ostringstream os;
      os << "odometry jumped by " << step * 1000.0 << " mm and " << radToDeg(dth)
         << " deg between two SIPs";
      *what = os.str();
    }
    return false;
  }
  pose_ += State(dx, dy, dth);
  lastX_ = s.xpos;
  lastY_ = s.ypos;
  lastTh_ = s.thpos;
  return true;
}

}  // namespace wmr::pioneer
