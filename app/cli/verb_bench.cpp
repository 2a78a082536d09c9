// `bench`: per-step solve times of the closed loops (the runner on the ideal simulator),
// for each design, scenario and horizon. A benchmark, not a test: it reports medians and
// percentiles and leaves judging to people.
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/cli/args.hpp"
#include "app/cli/common.hpp"
#include "app/cli/verbs.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/scenario/limits.hpp"
#include "core/scenario/scenario_io.hpp"
#include "core/simulation/simulator.hpp"

namespace wmr::cli {

namespace {

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

int benchVerb(const std::vector<std::string>& argv) {
  Args args(argv,
            {"scenarios", "designs", "N", "json", "tol", "max-iter", "substeps", "ipopt-print", "solver", "linear-solver", "time-limit", "ipopt-options",
             "repeat"},
            {"quiet"});
  // On a shared, noisy machine one loop's percentiles move by tens of per cent; repeating
  // the identical loop and pooling its steps gives steadier figures.
  const int repeat = args.integer("repeat", 1);
  if (repeat < 1 || repeat > 100) throw UsageError("--repeat must be in [1, 100]");
  const auto scenarios = splitList(args.value("scenarios").value_or("forward-90,parallel-0,circle,eight"));
  const auto designNames = splitList(args.value("designs").value_or("equality,region,none"));
  const std::vector<int> horizons = args.integers("N", {10, 30, 60, 120});
  const RunOptions ro = runOptionsFromArgs(args);
  std::vector<TerminalDesign> designs;
  for (const auto& d : designNames) {
    const auto td = parseTerminalDesign(d);
    if (!td) throw UsageError("--designs: unknown design '" + d + "'");
    designs.push_back(*td);
  }
  if (designs.empty()) throw UsageError("--designs: no design given");
  if (scenarios.empty()) throw UsageError("--scenarios: no scenario given");
  if (horizons.empty()) throw UsageError("--N: no horizon given");
  // Every name, horizon and output checked before the first loop runs.
  std::vector<Scenario> resolved;
  for (const auto& name : scenarios) resolved.push_back(resolveScenario(name));
  for (const int N : horizons) {
    if (!limits::kN.contains(N)) throw UsageError("--N: " + std::to_string(N) + " is not in " + limits::kN.text());
    for (Scenario s : resolved) {
      s.N = N;
      if (auto e = limits::runSizeError(s)) throw UsageError("--N " + std::to_string(N) + ", " + s.name + ": " + *e);
    }
  }
  std::ofstream jsonOut;
  if (auto path = args.value("json")) {
    jsonOut.open(*path, std::ios::trunc);
    if (!jsonOut) throw UsageError("--json: cannot write " + *path);
  }

  json::Array records;
  std::cerr << "solver " << ro.solver.solver
            << (ro.solver.solver == "ipopt" ? ", KKT solver " + ro.solver.linearSolver : std::string())
            << ", " << repeat
            << (repeat == 1 ? " loop" : " loops") << " per case\n";
  std::cout << "| design | scenario | N | steps | median (ms) | p95 (ms) | p99 (ms) | max (ms) | "
               "mean iterations | failures |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const TerminalDesign d : designs)
    for (const Scenario& scenario : resolved)
      for (const int N : horizons) {
        Scenario s = scenario;
        s.design = d;
        s.N = N;
        std::vector<StepRecord> pooled;
        RunMetrics m;
        for (int rep = 0; rep < repeat; ++rep) {
          Simulator sim;
          ClosedLoopRunner runner(s, sim, ro);
          const RunOutcome out = runner.run();
          pooled.insert(pooled.end(), runner.records().begin(), runner.records().end());
          if (rep == 0) m = computeMetrics(s, runner.records(), out);
        }
        // Solve times and iterations over every repetition; the rest from the first loop
        // (the loops are identical: the simulator is ideal and seeded).
        std::vector<double> ms, its;
        int failures = 0;
        for (const StepRecord& r : pooled) {
          ms.push_back(r.solve.solveMs);
          its.push_back(r.solve.iterations);
          if (r.solve.fallback != StepResult::Fallback::None) ++failures;
        }
        m.solveMs = summarize(ms);
        m.iterations = summarize(its);
        m.failures = failures / repeat;
        std::cout << std::fixed << "| " << toString(d) << " | " << s.name << " | " << N << " | "
                  << m.steps << " | " << std::setprecision(3) << m.solveMs.median << " | "
                  << m.solveMs.p95 << " | " << m.solveMs.p99 << " | " << m.solveMs.max << " | "
                  << std::setprecision(2) << m.iterations.mean << " | " << m.failures << " |"
                  << std::endl;
        records.emplace_back(json::Object{{"design", std::string(toString(d))},
                                          {"scenario", s.name},
                                          {"N", N},
                                          {"steps", m.steps},
                                          {"repeat", repeat},
                                          {"solver", ro.solver.solver},
                                          {"linear_solver", ro.solver.linearSolver},
                                          {"median_ms", m.solveMs.median},
                                          {"mean_ms", m.solveMs.mean},
                                          {"p95_ms", m.solveMs.p95},
                                          {"p99_ms", m.solveMs.p99},
                                          {"max_ms", m.solveMs.max},
                                          {"mean_iterations", m.iterations.mean},
                                          {"failures", m.failures},
                                          {"deadline_misses", m.deadlineMisses}});
      }
  if (auto path = args.value("json")) {
    jsonOut << json::write(records) << "\n";
    jsonOut.flush();
    if (!jsonOut) throw std::runtime_error("error while writing " + *path);
    std::cerr << "wrote " << records.size() << " records to " << *path << "\n";
  }
  std::cout.flush();
  if (!std::cout) throw std::runtime_error("error while writing the table to stdout");
  return 0;
}

}  // namespace wmr::cli
