#include "core/robot/pioneer_plant.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/robot/frame.hpp"

namespace wmr::pioneer {

using namespace std::chrono_literals;

namespace {

InputBounds checked(InputBounds b) {
  const bool finite = std::isfinite(b.v_min) && std::isfinite(b.v_max) &&
                      std::isfinite(b.omega_min) && std::isfinite(b.omega_max);
  // Zero must be inside: it is what a fault commands.
  if (!finite || b.v_min > 0.0 || b.v_max < 0.0 || b.omega_min > 0.0 || b.omega_max < 0.0)
    throw std::invalid_argument(
        "PioneerPlant: the input bounds (21) must be finite and contain zero");
  return b;
}

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

long long millis(Clock::duration d) { return std::chrono::ceil<milliseconds>(d).count(); }

}  // namespace

const char* toString(ControlGrid g) { return g == ControlGrid::Packets ? "packets" : "wall-clock"; }

PioneerPlant::PioneerPlant(PioneerClient& client, InputBounds bounds, PioneerPlantOptions options)
    : client_(&client), bounds_(checked(bounds)), opt_(options) {}

PioneerPlant::PioneerPlant(const RobotEndpoint& endpoint, InputBounds bounds,
                           PioneerPlantOptions options, PioneerClientOptions clientOptions)
    : owned_(std::make_unique<PioneerClient>(std::move(clientOptions))),
      client_(owned_.get()),
      endpoint_(endpoint),
      bounds_(checked(bounds)),
      opt_(options) {}

PioneerPlant::~PioneerPlant() {
  stop();
  if (owned_) owned_->close();
}

std::string PioneerPlant::name() const {
  const auto where = endpoint_ ? std::optional(*endpoint_) : client_->endpoint();
  std::string n = "Pioneer robot";
  if (const auto id = client_->identity()) n += " '" + id->name + "' (" + id->subclass + ")";
  if (where) n += " at " + where->describe();
  return n;
}

Control PioneerPlant::lastCommand() const {
  std::lock_guard lock(mutex_);
  return lastCommand_.toControl();
}

std::string PioneerPlant::fault() const {
  std::lock_guard lock(mutex_);
  return fault_;
}

void PioneerPlant::shutdown() noexcept {
  stop();
  client_->close();
}

void PioneerPlant::stop() noexcept {
  halted_ = true;
  client_->stop();
  try {
    client_->enableMotors(false);
  } catch (...) {
    // The zero velocity is already on its way; the keep-alive repeats it.
  }
  std::lock_guard lock(mutex_);
  lastCommand_ = VelocityCommand{};
}

Measurement PioneerPlant::measure(const RobotSnapshot& s) const {
  Measurement m;
  m.t = resetAt_ == Clock::time_point{} ? 0.0 : seconds(Clock::now() - resetAt_);
  // The odometry frame has the robot at the origin after reset(); `start` places it.
  m.x = composePose(start_.vector(), s.pose);
  m.velocity = Control(s.reading.v, s.reading.omega);
  m.age = s.valid ? std::max(0.0, seconds(Clock::now() - s.received)) : 0.0;
  m.period = s.period;
  m.jitter = s.jitter;
  return m;
}

double peerCommandDelay(const std::string& name) {
  if (name == "pioneer-emu") return 0.0;
  if (name == "AMRISim" || name == "MobileSim") return 0.15;
  return 0.1;
}

double PioneerPlant::defaultCommandDelay(double) const {
  const auto id = client_->identity();
  return peerCommandDelay(id ? id->name : std::string());
}

double PioneerPlant::measureCommandDelay(double speed, int tries) {
  if (!running_) throw PioneerError("measuring the command delay needs a plant that was reset()");
  const VelocityCommand step = quantizeWithin(Control(speed, 0.0), bounds_);
  if (step.mmPerSecond == 0) throw PioneerError("measuring the command delay needs a speed the bounds (21) allow");
  std::vector<double> found;
  for (int i = 0; i < std::max(1, tries); ++i) {
    RobotSnapshot s = client_->latest();
    const auto sent = Clock::now();
    if (!client_->commandVelocity(step)) throw PioneerError("lost connection to the robot: " + client_->lastError());
    const auto giveUp = sent + 2s;
    for (;;) {
      s = client_->waitForSip(s.sequence, giveUp);
      if (!client_->connected()) throw PioneerError("lost connection to the robot: " + client_->lastError());
      if (std::abs(s.reading.v) > opt_.restSpeed && s.received > sent) break;
      if (Clock::now() >= giveUp) {
        client_->stop();
        throw PioneerError("the robot did not move within 2 s of a step command of " +
                           std::to_string(step.mmPerSecond) + " mm/s");
      }
    }
    found.push_back(std::max(0.0, seconds(s.received - sent) - s.period));
    client_->stop();
    // At rest again before the next try, or before the run.
    const auto until = Clock::now() + opt_.settleTimeout;
    while (Clock::now() < until && (std::abs(s.reading.v) > opt_.restSpeed || std::abs(s.reading.omega) > opt_.restTurnRate))
      s = client_->waitForSip(s.sequence, std::min(until, Clock::now() + 100ms));
  }
  std::sort(found.begin(), found.end());
  return found[found.size() / 2];
}

Measurement PioneerPlant::fail(const std::string& why) {
  {
    std::lock_guard lock(mutex_);
    if (fault_.empty()) fault_ = why;
    lastCommand_ = VelocityCommand{};
  }
  running_ = false;
  // Stop first, then the rest of §2.7; close() itself repeats the zero command.
  client_->stop();
  client_->close();
  Measurement m = measure(last_);
  m.velocity.setZero();
  m.ok = false;
  m.error = fault();
  return m;
}

Measurement PioneerPlant::stopped() {
  // Not a fault: the link stays open for the next reset().
  running_ = false;
  Measurement m = measure(last_);
  m.velocity.setZero();
  m.ok = false;
  m.error = "the plant was stopped; reset() starts a new run";
  return m;
}

std::string PioneerPlant::check(const RobotSnapshot& s) const {
  if (!client_->connected()) {
    const std::string e = client_->lastError();
    return "lost connection to the robot" + (e.empty() ? std::string() : ": " + e);
  }
  if (const auto age = Clock::now() - s.received; age > opt_.lostTimeout)
    return "lost connection to the robot: no SIP for " + std::to_string(millis(age)) +
           " ms (limit " + std::to_string(opt_.lostTimeout.count()) + " ms)";
  if (!s.odometryFault.empty()) return "odometry fault: " + s.odometryFault;
  if (s.reading.eStop) return "the robot's e-stop is pressed";
  if (!s.reading.motorsEnabled) return "the robot disabled its motors during the run";
  if (opt_.stallIsFault && (s.reading.leftStall || s.reading.rightStall))
    return std::string("motor stall (") + (s.reading.leftStall ? "left" : "") +
           (s.reading.leftStall && s.reading.rightStall ? " and " : "") +
           (s.reading.rightStall ? "right" : "") + "): the robot is blocked";
  return {};
}

Measurement PioneerPlant::reset(const Pose& start) {
  {
    std::lock_guard lock(mutex_);
    fault_.clear();
    lastCommand_ = VelocityCommand{};
  }
  halted_ = false;
  running_ = false;
  start_ = start;
  last_ = RobotSnapshot{};
  if (!client_->connected()) {
    const auto where = endpoint_ ? endpoint_ : client_->endpoint();
    if (!where) return fail("not connected to a robot, and no address to connect to");
    try {
      client_->close();  // a link that failed may still be half open
      client_->connect(*where);
    } catch (const std::exception& e) {
      return fail(e.what());
    }
  }
  client_->setSipTimeout(opt_.lostTimeout);
  client_->setCommandBounds(bounds_);
  client_->stop();
  client_->enableMotors(true);

  auto until = Clock::now() + opt_.settleTimeout;
  RobotSnapshot s = client_->latest();
  for (;;) {
    if (!client_->connected()) return fail("lost connection to the robot: " + client_->lastError());
    if (s.valid && std::abs(s.reading.v) <= opt_.restSpeed &&
        std::abs(s.reading.omega) <= opt_.restTurnRate)
      break;
    if (Clock::now() >= until) {
      std::ostringstream os;
      os << "the robot did not come to rest within " << opt_.settleTimeout.count()
         << " ms of the stop command (v = " << s.reading.v << " m/s, omega = " << s.reading.omega
         << " rad/s)";
      return fail(os.str());
    }
    s = client_->waitForSip(s.sequence, std::min(until, Clock::now() + 100ms));
  }
  if (opt_.resetOdometry) {
    try {
      client_->resetOdometry();
    } catch (const std::exception& e) {
      return fail(e.what());
    }
  }
  until = Clock::now() + opt_.enableTimeout;
  s = client_->latest();
  while (!s.reading.motorsEnabled) {
    if (!client_->connected()) return fail("lost connection to the robot: " + client_->lastError());
    if (Clock::now() >= until)
      return fail("the robot's motors stay disabled after ENABLE 1 (e-stop pressed, or the "
                  "motor switch off?)");
    s = client_->waitForSip(s.sequence, std::min(until, Clock::now() + 100ms));
  }
  resetAt_ = lastStepEnd_ = Clock::now();
  if (halted_) return stopped();  // stop() arrived while we were preparing
  running_ = true;
  last_ = s;
  lastStepSequence_ = s.sequence;
  return measure(s);
}

Measurement PioneerPlant::step(const Control& u, double dt) {
  if (halted_) return stopped();
  if (!running_) {
    if (const std::string f = fault(); !f.empty()) {
      Measurement m = measure(last_);
      m.velocity.setZero();
      m.ok = false;
      m.error = f;
      return m;
    }
    return fail("step() called before reset()");
  }
  if (!(dt > 0.0) || !std::isfinite(dt)) return fail("invalid step time");
  // The caller promises u inside (21); a command to hardware is checked once more, and
  // the rounding to whole units stays inside too.
  const VelocityCommand cmd = quantizeWithin(u, bounds_);
  if (const std::string why = check(client_->latest()); !why.empty()) return fail(why);
  if (!client_->commandVelocity(cmd)) return fail("lost connection to the robot: " + client_->lastError());
  {
    std::lock_guard lock(mutex_);
    lastCommand_ = cmd;
  }
  auto deadline = lastStepEnd_ + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(dt));
  // A caller that fell behind gets its step at once; the lost time is not caught up by
  // shorter steps later.
  if (deadline < Clock::now()) deadline = Clock::now();
  RobotSnapshot s = client_->latest();
  // The packet grid: k new SIPs since the previous step's, the wall-clock deadline plus
  // one period as the limit should packets be lost.
  std::uint64_t wanted = 0;
  if (opt_.grid == ControlGrid::Packets && s.period > 0.0) {
    const auto k = std::max<std::uint64_t>(1, std::uint64_t(std::llround(dt / s.period)));
    wanted = lastStepSequence_ + k;
    deadline += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.period));
  }
  for (;;) {
    if (halted_) return stopped();
    if (const std::string why = check(s); !why.empty()) {
      last_ = s;
      return fail(why);
    }
    const auto now = Clock::now();
    if (wanted > 0 && s.sequence >= wanted) break;
    if (now >= deadline) break;
    client_->commandVelocity(cmd);  // renews it against the client's command expiry
    // Wake when the SIP timeout would expire too, so that a silent robot is reported as
    // soon as it is silent for lostTimeout, not up to a polling interval later.
    const auto silentAt = s.received + opt_.lostTimeout + 1ms;
    s = client_->waitForSip(s.sequence, std::min({deadline, now + 50ms, silentAt}));
  }
  lastStepEnd_ = wanted > 0 ? Clock::now() : deadline;
  lastStepSequence_ = s.sequence;
  last_ = s;
  return measure(s);
}

std::unique_ptr<PioneerPlant> makePioneerPlant(std::string_view address, InputBounds bounds,
                                               PioneerPlantOptions options,
                                               PioneerClientOptions clientOptions) {
  return std::make_unique<PioneerPlant>(parseRobotEndpoint(address), bounds, options,
                                        std::move(clientOptions));
}

}  // namespace wmr::pioneer
