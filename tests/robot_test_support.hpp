#pragma once
// Shared by the robot suites that run a client against the in-process emulator over
// loopback TCP. Set WMR_ROBOT_LOG=1 to see both sides' logs.
#include <QString>
#include <algorithm>
#include <vector>
#include <QtGlobal>
#include <chrono>
#include <cmath>
#include <string>

#include "core/robot/emulator.hpp"
#include "core/robot/frame.hpp"
#include "core/robot/pioneer_plant.hpp"
#include "core/robot/protocol.hpp"

namespace wmr::pioneer::testing {

inline double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

inline void logTo(const std::string& line) {
  if (qEnvironmentVariableIsSet("WMR_ROBOT_LOG")) qInfo("%s", line.c_str());
}

inline EmulatorOptions emulatorOptions() {
  EmulatorOptions o;
  o.port = 0;  // a free port, read back with port()
  o.log = [](const std::string& l) { logTo("emu: " + l); };
  return o;
}

inline PioneerClientOptions clientOptions() {
  PioneerClientOptions o;
  o.log = [](const std::string& l) { logTo("client: " + l); };
  return o;
}

inline QString describe(const State& x) {
  return QString("(%1, %2, %3)").arg(x(0)).arg(x(1)).arg(x(2));
}

// The newest pose of a plant run, checked against the emulator's true pose once the robot
// stands still: within `dist` metres and `ang` radians.
inline bool matchesTruth(const Measurement& m, const Pose& start, const State& origin,
                         const EmulatorStatistics& es, double dist, double ang, QString* why) {
  const State truth = composePose(start.vector(), relativePose(origin, es.truePose));
  const double dp = (m.x.head<2>() - truth.head<2>()).norm(), da = std::abs(m.x(2) - truth(2));
  *why = QString("measured %1, truth %2: %3 mm, %4 rad")
             .arg(describe(m.x), describe(truth))
             .arg(dp * 1000)
             .arg(da);
  return dp <= dist && da <= ang;
}

// The wire after a stop, as the emulator received it: the last commands before CLOSE are
// VEL 0, RVEL 0 and ENABLE 0 in this order (pulses aside), and nothing follows CLOSE.
inline QString stopOrder(const EmulatorStatistics& es) {
  const auto& j = es.journal;
  const auto close = std::find_if(j.rbegin(), j.rend(), [](const ReceivedCommand& c) {
    return c.command == std::uint8_t(Command::Close);
  });
  if (close == j.rend()) return "no CLOSE received";
  const std::size_t at = std::size_t(j.rend() - close) - 1;
  if (at + 1 != j.size()) return QString("%1 commands after CLOSE").arg(j.size() - at - 1);
  std::vector<ReceivedCommand> before;
  for (std::size_t i = 0; i < at; ++i)
    if (j[i].command != std::uint8_t(Command::Pulse)) before.push_back(j[i]);
  if (before.size() < 3) return "fewer than three commands before CLOSE";
  const auto is = [](const ReceivedCommand& c, Command k, int arg) {
    return c.command == std::uint8_t(k) && c.arg == arg;
  };
  const std::size_t n = before.size();
  if (!is(before[n - 3], Command::Vel, 0) || !is(before[n - 2], Command::RotVel, 0) ||
      !is(before[n - 1], Command::Enable, 0))
    return QString("before CLOSE: %1 %2, %3 %4, %5 %6")
        .arg(before[n - 3].command).arg(before[n - 3].arg)
        .arg(before[n - 2].command).arg(before[n - 2].arg)
        .arg(before[n - 1].command).arg(before[n - 1].arg);
  if (close->t - before[n - 1].t < 0.09)
    return QString("CLOSE %1 ms after ENABLE 0, not 100").arg((close->t - before[n - 1].t) * 1000);
  return {};
}

}  // namespace wmr::pioneer::testing
