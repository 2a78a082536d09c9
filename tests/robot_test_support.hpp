#pragma once
// Shared by the robot suites that run a client against the in-process emulator over
// loopback TCP. Set WMR_ROBOT_LOG=1 to see both sides' logs.
#include <QString>
#include <QtGlobal>
#include <chrono>
#include <cmath>
#include <string>

#include "core/robot/emulator.hpp"
#include "core/robot/frame.hpp"
#include "core/robot/pioneer_plant.hpp"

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

}  // namespace wmr::pioneer::testing
