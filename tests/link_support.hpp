#pragma once
// Closed loops over loopback TCP against pioneer-emu configured as the link of a
// Pioneer-protocol simulator (docs/robot.md, "Timing of the link"): 100.72 ms SIPs, a
// 2-cycle command latency, velocities in whole mm/s and deg/s, the heading in 0.018 rad
// steps; and the figures of such a run: the largest position error after settling and the
// largest change of it from one step to the next. Shared by test_robot_link_timing and
// bench-link.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "core/experiment/runner.hpp"
#include "core/robot/emulator.hpp"
#include "core/robot/pioneer_plant.hpp"
#include "core/scenario/catalogue.hpp"

namespace wmr::testing {

inline pioneer::EmulatorOptions laggingLink() {
  pioneer::EmulatorOptions o;
  o.port = 0;
  o.robot.cycle = std::chrono::microseconds(100720);
  o.robot.commandLatencyCycles = 2;
  o.robot.reportQuantized = true;  // whole mm, deg, mm/s, deg/s in the SIPs
  o.robot.simulator.quantization = true;
  o.robot.headingStep = 0.018;
  return o;
}

// Which of the four parts of the link's handling are on.
struct LinkParts {
  bool age = false, delay = false, grid = false, round = false;
  double delaySeconds = 0.2;  // the emulator's: 2 cycles, less the backdating of a SIP's motion
  std::string name() const {
    std::string n;
    const auto add = [&](bool on, const char* w) {
      if (on) n += std::string(n.empty() ? "" : "+") + w;
    };
    add(age, "age");
    add(delay, "delay");
    add(grid, "grid");
    add(round, "round");
    return n.empty() ? "none" : n;
  }
};

struct LinkFigures {
  RunOutcome outcome;
  double maxError = 0.0;  // m, max |(x_e, y_e)| from `settledAfter` on
  double maxJump = 0.0;   // m, max |e_k - e_{k-1}| of the position error, from then on
  double meanAge = 0.0, period = 0.0;  // s
  std::vector<StepRecord> records;
};

inline LinkFigures figuresOf(std::vector<StepRecord> records, const RunOutcome& out, double settledAfter) {
  LinkFigures f;
  f.outcome = out;
  double ages = 0.0;
  for (std::size_t k = 0; k < records.size(); ++k) {
    const StepRecord& r = records[k];
    ages += r.poseAge;
    f.period = r.period;
    if (r.t < settledAfter) continue;
    f.maxError = std::max(f.maxError, r.xe.head<2>().norm());
    if (k > 0) f.maxJump = std::max(f.maxJump, (r.xe.head<2>() - records[k - 1].xe.head<2>()).norm());
  }
  f.meanAge = records.empty() ? 0.0 : ages / double(records.size());
  f.records = std::move(records);
  return f;
}

// One run of `scenario` with `design` on a fresh emulator of `emu`'s configuration.
inline LinkFigures runOnLink(const std::string& scenario, TerminalDesign design, const LinkParts& parts,
                             RunOptions options, double duration = 0.0, double settledAfter = 10.0,
                             pioneer::EmulatorOptions emu = laggingLink()) {
  pioneer::PioneerEmulator emulator(emu);
  emulator.start();
  Scenario s = *findScenario(scenario);
  s.design = design;
  if (duration > 0.0) s.duration = duration;
  pioneer::PioneerPlantOptions po;
  po.grid = parts.grid ? pioneer::ControlGrid::Packets : pioneer::ControlGrid::WallClock;
  auto plant = pioneer::makePioneerPlant(emulator.address(), s.bounds, po);
  options.link.poseAge = parts.age;
  options.link.delay = parts.delay ? parts.delaySeconds : 0.0;
  options.link.roundCommands = parts.round;
  ClosedLoopRunner runner(RunSettings{.scenario = s}, *plant, options);
  const RunOutcome out = runner.run();
  return figuresOf(runner.records(), out, settledAfter);
}

}  // namespace wmr::testing
