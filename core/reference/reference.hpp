#pragma once
// References of paper section II-B: a reference robot (2) that the real one must follow.
#include <memory>
#include <string>

#include "core/model/types.hpp"

namespace wmr {

// What a reference answers at time t: the reference pose x_r and control u_r of (2).
struct ReferenceSample {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // continuous in t: no 2 pi jumps
  double v = 0.0;
  double omega = 0.0;
  State pose() const { return State(x, y, theta); }
  Control control() const { return Control(v, omega); }
};

class Reference {
 public:
  virtual ~Reference() = default;
  virtual ReferenceSample at(double t) const = 0;
  // True for point stabilization: x_r constant and u_r = 0.
  virtual bool isStationary() const = 0;
  virtual std::string describe() const = 0;
};

// Point stabilization: a fixed parking pose with u_r = 0.
class ParkingReference final : public Reference {
 public:
  explicit ParkingReference(Pose goal) : goal_(goal) {}
  ReferenceSample at(double) const override { return {goal_.x, goal_.y, goal_.theta, 0.0, 0.0}; }
  bool isStationary() const override { return true; }
  std::string describe() const override;
  const Pose& goal() const { return goal_; }

 private:
  Pose goal_;
};

}  // namespace wmr
