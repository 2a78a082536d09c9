#pragma once
// The embedded simulator: a unicycle (1) integrated finely, with the optional effects of
// SimulatorOptions. Implements Plant, so every closed loop can run on it.
// Threads: one thread (the run's) resets, steps and reads it; stop() may come from any
// thread, and only raises a request that the run's thread applies.
#include <atomic>
#include <random>

#include "core/simulation/plant.hpp"
#include "core/simulation/simulator_options.hpp"

namespace wmr {

class Simulator final : public Plant {
 public:
  explicit Simulator(SimulatorOptions options = {});

  std::string name() const override;
  Measurement reset(const Pose& start) override;
  Measurement step(const Control& u, double dt) override;
  void stop() noexcept override;
  // The one-step actuation delay is dt; nothing else delays a command.
  double defaultCommandDelay(double dt) const override { return options_.actuationDelay ? dt : 0.0; }

  const SimulatorOptions& options() const { return options_; }
  // The true pose and velocity, without measurement noise (for tests and plots).
  const State& truePose() const { return x_; }
  Control trueVelocity() const { return stopRequested_ ? Control::Zero() : vel_; }

  // The command the robot's firmware would execute for u: rounded to whole mm/s and
  // whole deg/s, as the protocol carries it.
  static Control quantize(const Control& u);

 private:
  Measurement measure();
  void applyStop();  // on the run's thread: what stop() asked for


  SimulatorOptions options_;
  State x_ = State::Zero();
  Control vel_ = Control::Zero();      // velocity the wheels achieve now
  Control pending_ = Control::Zero();  // command delayed by one step
  double t_ = 0.0;
  std::mt19937 rng_;
  // Raised by stop() from any thread. A simulated robot only moves inside step(), so
  // standing still from the next step on is all that stopping can mean here.
  std::atomic<bool> stopRequested_{false};
};

}  // namespace wmr
