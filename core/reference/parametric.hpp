#pragma once
// A general parametric trajectory (x(t), y(t)) with analytic first and second derivatives,
// from which theta_r, v_r and omega_r follow (paper section II-B, (2)).
#include <functional>
#include <vector>

#include "core/reference/reference.hpp"

namespace wmr {

// Position and its first two time derivatives at one instant.
struct PathPoint {
  double x, y;
  double dx, dy;
  double ddx, ddy;
};

class ParametricTrajectory : public Reference {
 public:
  using PathFunction = std::function<PathPoint(double)>;
  // `unwrapUntil` is the time up to which the continuous heading is tabulated at
  // construction. Later queries of a path that repeats after `period` (> 0, at most
  // unwrapUntil) start from the table one or more periods back, turned by the heading's
  // winding per period; those of any other path walk from the end of the table, in time
  // that grows with t.
  ParametricTrajectory(PathFunction path, std::string description, double unwrapUntil = 600.0,
                       double period = 0.0);

  ReferenceSample at(double t) const override;
  bool isStationary() const override { return false; }
  std::string describe() const override { return description_; }

 private:
  double headingNear(double t, double near) const;

  PathFunction path_;
  std::string description_;
  double step_ = 0.02;          // heading changes far less than pi in this time
  std::vector<double> table_;   // continuous heading at k * step_, k >= 0
  double period_ = 0.0;         // 0: not periodic (or longer than the table)
  double winding_ = 0.0;        // heading(t + period) - heading(t), a multiple of 2 pi
};

// x_r = cx + ax sin(wx t + px), y_r = cy + ay cos(wy t + py): the family of both paper
// trajectories. Circle (19): cx=0.3, ax=2, wx=0.25, cy=-2.3, ay=2, wy=0.25.
// Figure eight (20): cx=0.3, ax=1.5, wx=0.3, cy=-2.3, ay=2.5, wy=0.15.
struct SinusoidParams {
  double cx = 0.3, ax = 2.0, wx = 0.25, px = 0.0;
  double cy = -2.3, ay = 2.0, wy = 0.25, py = 0.0;
  static SinusoidParams circle19() { return {}; }
  static SinusoidParams eight20() { return {0.3, 1.5, 0.3, 0.0, -2.3, 2.5, 0.15, 0.0}; }
  // Smallest time after which the path repeats (both frequencies commensurate), or 0.
  double period() const;
  // The path and its derivatives at t.
  PathPoint point(double t) const;
};

class SinusoidTrajectory final : public ParametricTrajectory {
 public:
  SinusoidTrajectory(const SinusoidParams& p, std::string description);
  const SinusoidParams& params() const { return p_; }

 private:
  SinusoidParams p_;
};

}  // namespace wmr
