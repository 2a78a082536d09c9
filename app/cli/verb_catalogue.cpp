// `scenarios` and `conditions`: the catalogue and the stability report (17)-(18).
#include <cstdio>
#include <iomanip>
#include <iostream>

#include "app/cli/args.hpp"
#include "app/cli/verbs.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/scenario/scenario_io.hpp"
#include "core/stability/conditions.hpp"
#include "core/stability/report_json.hpp"

namespace wmr::cli {

int scenariosVerb(const std::vector<std::string>& argv) {
  Args args(argv, {}, {"json"});
  if (args.flag("json")) {
    json::Array list;
    for (const auto& s : paperScenarios())
      list.emplace_back(json::Object{{"name", s.name}, {"description", s.description}});
    std::cout << json::write(list) << "\n";
    return 0;
  }
  for (const auto& s : paperScenarios())
    std::cout << std::left << std::setw(14) << s.name << s.description << "\n";
  return 0;
}

namespace {

void printCheck(const char* label, const char* formula, const ConditionCheck& c) {
  std::cout << "  " << label << "  " << formula << "\n"
            << "         lhs " << c.lhs << "  rhs " << c.rhs << "  margin " << c.margin << "  "
            << (c.satisfied ? (c.tight ? "PASS (with equality)" : "PASS") : "FAIL") << "\n";
}

void printInterval(const char* name, const Interval& iv, double value) {
  std::cout << "  admissible " << name << ": ";
  if (iv.empty)
    std::cout << "none (no " << name << " satisfies the condition for these weights)";
  else
    std::cout << "[" << iv.lo << ", " << iv.hi << "]";
  std::cout << "; current " << value << (iv.contains(value) ? " (inside)" : " (outside)") << "\n";
}

}  // namespace

int conditionsVerb(const std::vector<std::string>& argv) {
  Args args(argv, {"scenario"}, {"json"});
  const Scenario s = resolveScenario(args.require("scenario"));
  const StabilityReport r = checkStability(s.weights, s.gains);
  if (args.flag("json")) {
    json::Object o{{"scenario", s.name},
                   {"q", json::Array{s.weights.q11, s.weights.q22, s.weights.q33}},
                   {"r", json::Array{s.weights.r11, s.weights.r22}},
                   {"alpha", s.gains.alpha},
                   {"beta", s.gains.beta},
                   {"report", toJson(r)}};
    std::cout << json::write(o) << "\n";
    return r.valid() ? 0 : 2;
  }
  std::cout << "Stability conditions for " << s.name << "\n"
            << "  Q = diag(" << s.weights.q11 << ", " << s.weights.q22 << ", " << s.weights.q33
            << "), R = diag(" << s.weights.r11 << ", " << s.weights.r22 << "), alpha "
            << s.gains.alpha << ", beta " << s.gains.beta << "\n";
  if (!r.valid()) {
    std::cout << "  " << r.summary() << "\n";
    return 2;
  }
  printCheck("(17a)", "alpha - q11 - r11 alpha^2 >= q22", r.c17a);
  printCheck("(17b)", "beta - q33 - r22 beta^2 >= 0", r.c17b);
  printInterval("alpha", r.alphaInterval, s.gains.alpha);
  printInterval("beta", r.betaInterval, s.gains.beta);
  std::cout << "  region (18): |x_eT| >= |y_eT| and y_eT theta_eT < 0 (the solver imposes "
               "y_eT theta_eT <= 0)\n"
            << "  " << r.summary() << "\n";
  return 0;
}

}  // namespace wmr::cli
