#include "core/reference/parametric.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/model/angle.hpp"

namespace wmr {

ParametricTrajectory::ParametricTrajectory(PathFunction path, std::string description,
                                           double unwrapUntil, double period)
    : path_(std::move(path)), description_(std::move(description)) {
  const auto rawHeading = [this](double t) {
    const PathPoint p = path_(t);
    return std::atan2(p.dy, p.dx);
  };
  const auto n = static_cast<std::size_t>(std::ceil(std::max(unwrapUntil, 0.0) / step_)) + 1;
  table_.reserve(n);
  table_.push_back(rawHeading(0.0));
  for (std::size_t k = 1; k < n; ++k)
    table_.push_back(unwrapNear(rawHeading(static_cast<double>(k) * step_), table_.back()));
  if (period > 0.0 && std::isfinite(period) && period <= static_cast<double>(n - 1) * step_) {
    const double turned = headingNear(period, table_[static_cast<std::size_t>(period / step_)]) - table_[0];
    const double twoPi = 2.0 * std::numbers::pi;
    period_ = period;
    winding_ = twoPi * std::round(turned / twoPi);
  }
}

double ParametricTrajectory::headingNear(double t, double near) const {
  const PathPoint p = path_(t);
  return unwrapNear(std::atan2(p.dy, p.dx), near);
}

ReferenceSample ParametricTrajectory::at(double t) const {
  const PathPoint p = path_(t);
  ReferenceSample s;
  s.x = p.x;
  s.y = p.y;
  const double speed2 = p.dx * p.dx + p.dy * p.dy;
  s.v = std::sqrt(speed2);
  s.omega = speed2 > 1e-18 ? (p.dx * p.ddy - p.dy * p.ddx) / speed2 : 0.0;

  // Continuous heading: start from the tabulated value at the grid point below t.
  const double tc = std::max(t, 0.0);
  auto k = static_cast<std::size_t>(tc / step_);
  double base;
  if (k < table_.size()) {
    base = table_[k];
  } else if (period_ > 0.0) {
    // Past the table: the heading at the same phase m periods back, turned m times.
    const double m = std::floor(tc / period_);
    const double phase = std::max(0.0, tc - m * period_);
    k = std::min(table_.size() - 1, static_cast<std::size_t>(phase / step_));
    base = table_[k] + m * winding_;
  } else {
    k = table_.size() - 1;
    base = table_.back();
    for (double tk = static_cast<double>(k) * step_ + step_; tk < tc; tk += step_)
      base = headingNear(tk, base);
  }
  s.theta = headingNear(t, base);
  return s;
}

double SinusoidParams::period() const {
  // Both frequencies are rational multiples of each other in the paper's cases; search
  // small integer ratios rather than assume one.
  const double twoPi = 2.0 * 3.14159265358979323846;
  const double tx = twoPi / std::abs(wx), ty = twoPi / std::abs(wy);
  for (int a = 1; a <= 12; ++a)
    for (int b = 1; b <= 12; ++b)
      if (std::abs(a * tx - b * ty) < 1e-9 * a * tx) return a * tx;
  return 0.0;
}

PathPoint SinusoidParams::point(double t) const {
  const double sinX = std::sin(wx * t + px), cosX = std::cos(wx * t + px);
  const double sinY = std::sin(wy * t + py), cosY = std::cos(wy * t + py);
  return PathPoint{cx + ax * sinX,          cy + ay * cosY,
                   ax * wx * cosX,          -ay * wy * sinY,
                   -ax * wx * wx * sinX,    -ay * wy * wy * cosY};
}

SinusoidTrajectory::SinusoidTrajectory(const SinusoidParams& p, std::string description)
    : ParametricTrajectory([p](double t) { return p.point(t); }, std::move(description), 600.0,
                           p.period()),
      p_(p) {}

}  // namespace wmr
