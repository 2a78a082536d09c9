// `bench`: per-step solve times of the closed loops (the runner on the ideal simulator),
// for each design, scenario and horizon. A benchmark, not a test: it reports medians and
// percentiles and leaves judging to people.
#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/common.hpp"
#include "app/cli/interrupt.hpp"
#include "app/cli/verbs.hpp"
#include "app/common/exit_codes.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/scenario/limits.hpp"
#include "core/settings/scenario_document.hpp"
#include "core/settings/scenario_io.hpp"
#include "core/simulation/simulator.hpp"
#include "core/util/json_io.hpp"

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

// "10,30,60": positive integers separated by commas.
std::vector<int> horizonList(const std::string& text) {
  std::vector<int> out;
  for (const std::string& item : splitList(text)) {
    int n = 0;
    auto [p, ec] = std::from_chars(item.data(), item.data() + item.size(), n);
    if (ec != std::errc() || p != item.data() + item.size() || n <= 0)
      throw UsageError("--N expects positive integers separated by commas");
    out.push_back(n);
  }
  return out;
}

struct BenchArgs {
  std::string scenarios = "forward-90,parallel-0,circle,eight";
  std::string designs = "equality,region,none";
  std::string horizons = "10,30,60,120";
  std::string json;
  int repeat = 1;
  bool quiet = false;
  SolverArgs solver;
};

int bench(const BenchArgs& args) {
  const int repeat = args.repeat;
  if (repeat < 1 || repeat > 100) throw UsageError("--repeat must be in [1, 100]");
  const auto scenarios = splitList(args.scenarios);
  const auto designNames = splitList(args.designs);
  const std::vector<int> horizons = horizonList(args.horizons);
  const RunChoice ro = runChoiceFrom(args.solver);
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
  for (const auto& name : scenarios) resolved.push_back(resolveScenarioDocument(name).scenario);  // the flags name the solver
  for (const int N : horizons) {
    if (!limits::kN.contains(N)) throw UsageError("--N: " + std::to_string(N) + " is not in " + limits::kN.text());
    for (Scenario s : resolved) {
      s.N = N;
      if (auto e = limits::runSizeError(s)) throw UsageError("--N " + std::to_string(N) + ", " + s.name + ": " + *e);
    }
  }
  std::ofstream jsonOut;
  if (!args.json.empty()) {
    jsonOut.open(args.json, std::ios::trunc);
    if (!jsonOut) throw UsageError("--json: cannot write " + args.json);
  }

  // Ctrl-C or SIGTERM ends the loop that runs and writes the cases finished so far.
  InterruptWatch interrupt;
  std::mutex runningMutex;
  ClosedLoopRunner* running = nullptr;
  interrupt.onFirst([&](int sig) {
    std::lock_guard lock(runningMutex);
    if (running) running->interrupt(InterruptWatch::describe(sig));
  });
  const InterruptWatch::Forget forget(interrupt);
  json::Ordered records = json::Ordered::array();
  if (!args.quiet)
    std::cerr << "solver " << toString(ro.solver.solver)
            << (ro.solver.solver == SolverKind::Ipopt ? ", KKT solver " + ro.solver.ipopt.linearSolver : std::string())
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
        std::vector<std::size_t> starts;  // of each loop in pooled
        std::size_t steps = 0;            // of the shortest loop (they are all alike)
        bool cut = false;
        for (int rep = 0; rep < repeat && !cut; ++rep) {
          Simulator sim;
          ClosedLoopRunner runner(ro.lane(s), sim, ro.loop);
          {
            std::lock_guard lock(runningMutex);
            running = &runner;
            if (interrupt.signal()) runner.interrupt(InterruptWatch::describe(interrupt.signal()));
          }
          const RunOutcome out = runner.run();
          {
            std::lock_guard lock(runningMutex);
            running = nullptr;
          }
          cut = out.end == RunEnd::Interrupted;
          starts.push_back(pooled.size());
          pooled.insert(pooled.end(), runner.records().begin(), runner.records().end());
          steps = rep == 0 ? runner.records().size() : std::min(steps, runner.records().size());
          if (rep == 0) m = computeMetrics(s, runner.records(), out);
        }
        if (cut) break;  // an interrupted case is no figure: it is left out
        // Each step of a loop solves the same problem in every repetition, so the median of
        // its repetitions drops what the scheduler added to one of them; the p99 over those
        // medians is the loop's tail without the machine's (docs/performance.md).
        std::vector<double> stepMedians;
        for (std::size_t k = 0; k < steps && repeat > 1; ++k) {
          std::vector<double> same;
          for (const std::size_t start : starts) same.push_back(pooled[start + k].solve.solveMs);
          stepMedians.push_back(summarize(same).median);
        }
        // Solve times and iterations over every repetition; the rest from the first loop
        // (the loops are identical: the simulator is ideal and seeded).
        std::vector<double> ms, its, prep;
        int failures = 0;
        for (const StepRecord& r : pooled) {
          ms.push_back(r.solve.solveMs);
          if (r.solve.prepareMs > 0.0) prep.push_back(r.solve.prepareMs);
          its.push_back(r.solve.iterations);
          if (r.solve.fallback != StepResult::Fallback::None) ++failures;
        }
        m.solveMs = summarize(ms);
        m.iterations = summarize(its);
        const double p99StepMedian = stepMedians.empty() ? m.solveMs.p99 : summarize(stepMedians).p99;
        m.failures = failures / repeat;
        std::cout << std::fixed << "| " << toString(d) << " | " << s.name << " | " << N << " | "
                  << m.steps << " | " << std::setprecision(3) << m.solveMs.median << " | "
                  << m.solveMs.p95 << " | " << m.solveMs.p99 << " | " << m.solveMs.max << " | "
                  << std::setprecision(2) << m.iterations.mean << " | " << m.failures << " |"
                  << std::endl;
        records.push_back({{"design", std::string(toString(d))},
                                          {"scenario", s.name},
                                          {"N", N},
                                          {"steps", m.steps},
                                          {"repeat", repeat},
                                          {"solver", std::string(toString(ro.solver.solver))},
                                          {"rti", ro.solver.riccati.realTimeIteration},
                                          {"linear_solver", ro.solver.ipopt.linearSolver},
                                          {"median_ms", m.solveMs.median},
                                          {"mean_ms", m.solveMs.mean},
                                          {"p95_ms", m.solveMs.p95},
                                          {"p99_ms", m.solveMs.p99},
                                          {"max_ms", m.solveMs.max},
                                          {"mean_iterations", m.iterations.mean},
                                          {"most_iterations", m.iterations.max},
                                          {"p99_step_median_ms", p99StepMedian},
                                          {"failures", m.failures},
                                          {"deadline_misses", m.deadlineMisses},
                                          // RTI: the preparation after each control, apart
                                          // from the feedback the times above measure.
                                          {"prepare_median_ms", prep.empty() ? 0.0 : summarize(prep).median},
                                          {"prepare_p99_ms", prep.empty() ? 0.0 : summarize(prep).p99}});
      }
  if (interrupt.signal())
    std::cerr << "interrupted by " << InterruptWatch::describe(interrupt.signal()) << ": " << records.size()
              << " cases finished; writing those\n";
  if (!args.json.empty()) {
    jsonOut << json::write(records) << "\n";
    jsonOut.flush();
    if (!jsonOut) throw std::runtime_error("error while writing " + args.json);
    if (!args.quiet) std::cerr << "wrote " << records.size() << " records to " << args.json << "\n";
  }
  std::cout.flush();
  if (!std::cout) throw std::runtime_error("error while writing the table to stdout");
  if (interrupt.signal()) return InterruptWatch::exitCode(interrupt.signal());
  return exitcode::kOk;
}

}  // namespace

VerbAction defineBench(CLI::App& verb) {
  auto a = std::make_shared<BenchArgs>();
  verb.add_option("--scenarios", a->scenarios, "scenarios, default " + a->scenarios)->type_name("LIST");
  verb.add_option("--designs", a->designs, "designs, default " + a->designs)->type_name("LIST");
  verb.add_option("--N", a->horizons, "horizons, default " + a->horizons)->type_name("LIST");
  verb.add_option("--repeat", a->repeat, "run each loop R times and pool the solve times (default 1)")
      ->type_name("R");
  verb.add_option("--json", a->json,
                  "also write one JSON record per case: design, scenario, N, steps,\n"
                  "repeat, solver, rti, linear_solver, median_ms, mean_ms, p95_ms,\n"
                  "p99_ms, max_ms, mean_iterations, most_iterations (in one step),\n"
                  "p99_step_median_ms (the p99 over each step's median of the\n"
                  "R repetitions), failures, deadline_misses, prepare_median_ms,\n"
                  "prepare_p99_ms (--rti: the preparation)")
      ->type_name("FILE");
  verb.add_flag("--quiet", a->quiet, "no lines on stderr (the table still goes to stdout)");
  addSolverOptions(verb, a->solver, "solver tolerance (default 1e-6)");
  return [a] { return bench(*a); };
}

}  // namespace wmr::cli
