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
                 "Where the terminal-region design comes to rest short of a goal facing pi/2: "
                 "the stall is a lateral offset that the region (18) lets the optimiser keep, "
                 "large for goals beside the start, nearly gone for goals ahead of it.",
                 "abs_ye_mm", stall});
    v.push_back({"feasible-horizon", "Feasible horizon",
                 "How short the horizon may be before the terminal equality (8)-(9) cannot be "
                 "met: below it every solve fails and the robot gets the fallback; the shortest "
                 "feasible N grows with the turn the goal asks for.",
                 "failures",
                 on("forward-90", TerminalDesign::Equality,
                    {"N=5,10,15,20,25,30,40", "theta_r=0:4.71238898038469:7"})});
    StudyConfig remove = on("parallel-0", TerminalDesign::Region, {"q22=log:1:20:8", "r11=log:0.01:0.125:8"});
    remove.keepGainsAdmissible = true;
    v.push_back({"remove-the-stall", "Remove the stall",
                 "A heavier lateral weight q22 and a cheaper speed r11 make the offset expensive "
                 "and the manoeuvre cheap, so the stall of parallel parking shrinks from "
                 "centimetres to millimetres, with alpha moved to stay inside (17a).",
                 "abs_ye_mm", remove});
    StudyConfig robust = on("forward-90", TerminalDesign::Equality, {"accel=log:0.1:2:8", "delay=0,1"});
    robust.compare = true;
    v.push_back({"robustness", "Robustness",
                 "What the unmodelled effects of a real robot do to each design: slow "
                 "acceleration limits and a one-step actuation delay leave errors the ideal "
                 "simulator never shows, and the two designs suffer differently.",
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
