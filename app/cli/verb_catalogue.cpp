// `scenarios`, `parameters` and `conditions`: the catalogue, the table of parameters and the
// stability report (17)-(18).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/verbs.hpp"
#include "app/common/exit_codes.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/settings/parameter_docs.hpp"
#include "core/settings/scenario_document.hpp"
#include "core/settings/scenario_io.hpp"
#include "core/stability/conditions.hpp"
#include "core/stability/report_json.hpp"

namespace wmr::cli {

VerbAction defineScenarios(CLI::App& verb) {
  auto json = std::make_shared<bool>(false);
  verb.add_flag("--json", *json, "the list as JSON: name and description of each");
  return [json] {
    if (*json) {
      json::Ordered list = json::Ordered::array();
      for (const auto& s : paperScenarios()) list.push_back({{"name", s.name}, {"description", s.description}});
      std::cout << json::write(list) << "\n";
      return exitcode::kOk;
    }
    for (const auto& s : paperScenarios())
      std::cout << std::left << std::setw(14) << s.name << s.description << "\n";
    return exitcode::kOk;
  };
}

VerbAction defineParameters(CLI::App& verb) {
  auto markdown = std::make_shared<bool>(false);
  verb.add_flag("--markdown", *markdown, "the table in Markdown, as the installed parameters.md holds it");
  return [markdown] {
    std::cout << (*markdown ? settings::parameterTableMarkdown() : settings::parameterTableText());
    return exitcode::kOk;
  };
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

namespace {

struct ConditionsArgs {
  std::string scenario;
  bool json = false;
};

int conditions(const ConditionsArgs& a) {
  const Scenario s = resolveScenarioDocument(a.scenario).scenario;
  const StabilityReport r = checkStability(s.weights, s.gains);
  const int code = r.valid() ? exitcode::kOk : exitcode::kDataError;
  if (a.json) {
    const json::Ordered o{{"scenario", s.name},
                          {"q", json::Ordered::array({s.weights.q11, s.weights.q22, s.weights.q33})},
                          {"r", json::Ordered::array({s.weights.r11, s.weights.r22})},
                          {"alpha", s.gains.alpha},
                          {"beta", s.gains.beta},
                          {"report", toJson(r)}};
    std::cout << json::write(o) << "\n";
    return code;
  }
  std::cout << "Stability conditions for " << s.name << "\n"
            << "  Q = diag(" << s.weights.q11 << ", " << s.weights.q22 << ", " << s.weights.q33
            << "), R = diag(" << s.weights.r11 << ", " << s.weights.r22 << "), alpha "
            << s.gains.alpha << ", beta " << s.gains.beta << "\n";
  if (!r.valid()) {
    std::cout << "  " << r.summary() << "\n";
    return code;
  }
  printCheck("(17a)", "alpha - q11 - r11 alpha^2 >= q22", r.c17a);
  printCheck("(17b)", "beta - q33 - r22 beta^2 >= 0", r.c17b);
  printInterval("alpha", r.alphaInterval, s.gains.alpha);
  printInterval("beta", r.betaInterval, s.gains.beta);
  std::cout << "  region (18): |x_eT| >= |y_eT| and y_eT theta_eT < 0 (the solver imposes "
               "y_eT theta_eT <= 0)\n"
            << "  " << r.summary() << "\n";
  return code;
}

}  // namespace

VerbAction defineConditions(CLI::App& verb) {
  auto a = std::make_shared<ConditionsArgs>();
  verb.add_option("--scenario", a->scenario, "catalogue name (see `scenarios`) or scenario file")
      ->type_name("NAME")
      ->required();
  verb.add_flag("--json", a->json, "machine-readable report");
  return [a] { return conditions(*a); };
}

}  // namespace wmr::cli
