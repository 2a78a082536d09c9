#pragma once
// Basic vector types shared by every part of the core.
#include <Eigen/Core>

namespace wmr {

// x = (x, y, theta): pose of the robot in the world frame (m, m, rad), paper (1).
using State = Eigen::Vector3d;
// u = (v, omega): linear and angular speed (m/s, rad/s), paper (1).
using Control = Eigen::Vector2d;
// x_e = (x_e, y_e, theta_e): error state in the robot frame, paper (3).
using ErrorState = Eigen::Vector3d;
// u_e = (u1, u2) = (-v + v_r cos(theta_e), omega_r - omega), paper (5).
using ErrorControl = Eigen::Vector2d;

struct Pose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  State vector() const { return State(x, y, theta); }
  static Pose from(const State& s) { return Pose{s(0), s(1), s(2)}; }
};

}  // namespace wmr
