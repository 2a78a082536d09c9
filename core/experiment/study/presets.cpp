#include "core/experiment/study/presets.hpp"

#include <numbers>

#include "core/scenario/catalogue.hpp"

namespace wmr::study {

namespace {

StudyConfig on(const char* scenario, TerminalDesign design, std::vector<const char*> axes) {
  StudyConfig c;
  c.base.scenario = *findScenario(scenario);
  c.base.scenario.design = design;
  for (const char* a : axes) c.axes.push_back(parseAxis(a));
  return c;
}

}  // namespace

const std::vector<Preset>& presets() {
  static const std::vector<Preset> list = [] {
    std::vector<Preset> v;
    // The goal moved over the plane at the heading pi/2 of forward-90, from the start (0, 0, 0).
    StudyConfig stall = on("forward-90", TerminalDesign::Region, {"x_r=-2:2:12", "y_r=0.5:3:12"});
    stall.base.scenario.reference.goal.theta = std::numbers::pi / 2;
    v.push_back({"stall-map", "Stall map",
                 "The terminal-region design stops short of nearly every goal facing pi/2, not "
                 "only the paper's: the lateral offset |y_e| it keeps is smallest (2-40 mm) for "
                 "goals around x_r = 1 m and reaches 9 cm for near goals to their left (red x: "
                 "cells where some solves failed and the fallback carried the robot).",
                 "abs_ye_mm", stall});
    v.push_back({"feasible-horizon", "Feasible horizon",
                 "The terminal equality (8)-(9) asks the horizon to reach the goal exactly: below "
                 "N = 20 (T = 6 s) every solve fails and the robot never leaves the start, and "
                 "goals facing back towards it (theta_r from pi to 3 pi/2) need N = 25 to 30.",
                 "failures",
                 on("forward-90", TerminalDesign::Equality,
                    {"N=10,15,20,25,30,40", "theta_r=0:4.71238898038469:7"})});
    StudyConfig remove = on("parallel-0", TerminalDesign::Region, {"q22=log:1:20:8", "r11=log:0.01:0.125:8"});
    remove.keepGainsAdmissible = true;
    v.push_back({"remove-the-stall", "Remove the stall",
                 "The stall of parallel parking is set by the lateral weight q22 alone: from 63 mm "
                 "at the paper's q22 = 1 it falls below 0.1 mm at q22 = 20 whatever r11 is; a "
                 "cheaper r11 only keeps an alpha that meets (17a) (none exists right of the "
                 "dashed edge, where the offset is small all the same: (17) is sufficient, not "
                 "necessary).",
                 "abs_ye_mm", remove});
    StudyConfig robust = on("forward-90", TerminalDesign::Equality, {"accel=log:0.1:2:8", "delay=0,1"});
    robust.compare = true;
    v.push_back({"robustness", "Robustness",
                 "At 0.1 m/s^2 of acceleration (a third of the Pioneer 3-AT's) the robot cannot "
                 "follow the plans: the equality design ends 11 cm short and still moving, 35 cm "
                 "with a one-step actuation delay, which spoils 0.15 m/s^2 too; the region design "
                 "keeps its stall of 0.5-3.5 cm over most of the map and degrades less (22 cm at "
                 "the worst corner; Map shows: region).",
                 "e_mm", robust});
    return v;
  }();
  return list;
}

const Preset* findPreset(std::string_view name) {
  for (const Preset& p : presets())
    if (p.name == name) return &p;
  return nullptr;
}

std::string presetNames() {
  std::string out;
  for (const Preset& p : presets()) {
    if (!out.empty()) out += ", ";
    out += p.name;
  }
  return out;
}

}  // namespace wmr::study
