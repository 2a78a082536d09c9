#include "core/simulation/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/model/angle.hpp"
#include "core/model/unicycle.hpp"

namespace wmr {

Simulator::Simulator(SimulatorOptions options) : options_(options), rng_(options.seed) {
  options_.substeps = std::max(1, options_.substeps);
}

std::string Simulator::name() const { return "simulator (" + options_.describe() + ")"; }

Control Simulator::quantize(const Control& u) {
  const double mmps = std::round(u(0) * 1000.0);
  const double degps = std::round(radToDeg(u(1)));
  return Control(mmps / 1000.0, degToRad(degps));
}

Measurement Simulator::reset(const Pose& start) {
  stopRequested_ = false;
  x_ = start.vector();
  vel_.setZero();
  pending_.setZero();
  t_ = 0.0;
  rng_.seed(options_.seed);
  return measure();
}

Measurement Simulator::step(const Control& uIn, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    Measurement m = measure();
    m.ok = false;
    m.error = "simulator: invalid step time";
    return m;
  }
  applyStop();
  Control u = uIn.allFinite() ? uIn : Control::Zero();
  if (options_.quantization) u = quantize(u);
  if (options_.actuationDelay) std::swap(u, pending_);
  if (options_.slip) {
    std::normal_distribution<double> spread(0.0, options_.slipSpread);
    u(0) *= options_.slipLinear + spread(rng_);
    u(1) *= options_.slipAngular + spread(rng_);
  }
  const int n = options_.substeps;
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    if (!options_.accelerationLimits) {
      vel_ = u;  // velocities jump to the command: the arc of (1) is exact
      x_ = exactUnicycle(x_, vel_, h);
      continue;
    }
    // The firmware slews each velocity toward its command at a bounded rate. Over the
    // substep the velocity is taken as the mean of its ends: exact for a ramp in v alone
    // and second-order accurate otherwise, at h = dt/20.
    const Control before = vel_;
    const double dv = options_.maxLinearAcceleration * h;
    const double dw = options_.maxAngularAcceleration * h;
    vel_(0) += std::clamp(u(0) - vel_(0), -dv, dv);
    vel_(1) += std::clamp(u(1) - vel_(1), -dw, dw);
    x_ = exactUnicycle(x_, 0.5 * (before + vel_), h);
  }
  t_ += dt;
  return measure();
}

void Simulator::stop() noexcept { stopRequested_ = true; }

void Simulator::applyStop() {
  if (!stopRequested_.exchange(false)) return;
  vel_.setZero();
  pending_.setZero();
}

Measurement Simulator::measure() {
  applyStop();
  Measurement m;
  m.t = t_;
  m.x = x_;
  m.velocity = vel_;
  if (options_.noise) {
    std::normal_distribution<double> pos(0.0, options_.noisePosition), ang(0.0, options_.noiseHeading);
    m.x(0) += pos(rng_);
    m.x(1) += pos(rng_);
    m.x(2) += ang(rng_);
  }
  return m;
}

}  // namespace wmr
