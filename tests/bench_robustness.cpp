// bench-robustness: how often each solver fails from cold starts, on the same cases. A
// seeded draw of start poses around each parking goal (position uniform in a square of
// --radius around it, heading uniform in [-pi, pi)), every pose a closed loop on Ipopt and on
// the Riccati IPM with the same simulator. It counts the failed steps (a fallback applied),
// the loops with any, the loops that end away from the goal, and the final errors.
// A measurement, not a test: it prints a markdown table and asserts nothing
// (docs/performance.md, "Robustness of the two solvers").
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/experiment/metrics.hpp"
#include "core/experiment/runner.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/scenario/limits.hpp"
#include "core/simulation/simulator.hpp"

using namespace wmr;

namespace {

struct Loop {
  int failed = 0;        // steps that applied a fallback
  double finalError = 0.0;  // m, |(x_e, y_e)| at the end
  std::vector<double> ms;   // solve time of each step
};

struct Case {
  std::string scenario;
  TerminalDesign design;
  std::string solver;
};

Loop runLoop(Scenario sc, const std::string& solver, const SimulatorOptions& sim, double timeLimit) {
  Simulator plant(sim);
  RunOptions o;
  o.solver.solver = solver;
  // The real-time limit of a robot (80 % of dt) unless one is given: the table is about what
  // a robot would have seen.
  o.solver.realTime = true;
  if (timeLimit > 0.0) o.solver.timeLimit = timeLimit;
  ClosedLoopRunner runner(sc, plant, o);
  const RunOutcome outcome = runner.run();
  Loop l;
  for (const StepRecord& r : runner.records()) {
    if (!r.solve.success()) ++l.failed;
    l.ms.push_back(r.solve.solveMs);
  }
  l.finalError = computeMetrics(sc, runner.records(), outcome).finalPositionError;
  return l;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench-robustness: failures of Ipopt and the Riccati IPM from seeded random starts"};
  int samples = 1000, N = 30;
  unsigned seed = 1;
  double radius = 3.0, timeLimit = 0.0, away = 0.1;
  int threads = int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::string> scenarios{"forward-90", "parallel-0"}, designs{"region"};
  bool effects = false, list = false;
  app.add_option("--samples", samples, "start poses per scenario (default 1000)")->check(CLI::Range(1, 1000000));
  app.add_option("--seed", seed, "seed of the draw (default 1)");
  app.add_option("--radius", radius, "half side of the square of start positions, m (default 3)")
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--scenarios", scenarios, "parking scenarios (default forward-90,parallel-0)")->delimiter(',');
  app.add_option("--designs", designs, "equality and/or region (default region)")->delimiter(',');
  app.add_option("--N", N, "horizon (default 30)")->check(CLI::Range(1, 1000));
  app.add_option("--time-limit", timeLimit, "limit per solve, s (default 0: 80 % of dt)")
      ->check(CLI::Range(0.0, limits::kTimeLimit.hi));
  app.add_option("--away", away, "a loop ending farther than this from the goal, m (default 0.1)");
  app.add_flag("--effects", effects, "every simulator effect on (noise, delay, accelerations, slip, quantization)");
  app.add_flag("--list", list, "after each table, the start poses from which only one solver failed");
  app.add_option("--threads", threads, "worker threads (default every core)")->check(CLI::Range(1, 256));
  CLI11_PARSE(app, argc, argv);

  SimulatorOptions sim;
  sim.noise = sim.actuationDelay = sim.accelerationLimits = sim.slip = sim.quantization = effects;
  const std::vector<std::string> solvers{"ipopt", "riccati"};
  std::printf("%d start poses per scenario, seed %u, square of +-%.1f m around the goal, "
              "N = %d, effects %s, time limit %s\n\n",
              samples, seed, radius, N, effects ? "on" : "off",
              timeLimit > 0.0 ? std::to_string(timeLimit).c_str() : "80 % of dt");
  std::printf("| scenario | design | solver | loops with a failed step | failed steps | "
              "loops ending > %.0f mm away | median final error | largest final error | "
              "median step | only this solver failed |\n|---|---|---|---|---|---|---|---|---|---|\n",
              away * 1000.0);
  for (const std::string& name : scenarios) {
    const auto base = findScenario(name);
    if (!base || base->reference.kind != ReferenceKind::Parking) {
      std::fprintf(stderr, "bench-robustness: %s is not a parking scenario of the catalogue\n", name.c_str());
      return 64;
    }
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> offset(-radius, radius), heading(-std::numbers::pi, std::numbers::pi);
    std::vector<Pose> starts(static_cast<std::size_t>(samples));
    for (Pose& p : starts) {
      p.x = base->reference.goal.x + offset(rng);
      p.y = base->reference.goal.y + offset(rng);
      p.theta = heading(rng);
    }
    for (const std::string& designName : designs) {
      if (designName != "equality" && designName != "region") {
        std::fprintf(stderr, "bench-robustness: --designs takes equality and region, not %s\n", designName.c_str());
        return 64;
      }
      const TerminalDesign design = designName == "equality" ? TerminalDesign::Equality : TerminalDesign::Region;
      // loops[solver][sample]
      std::vector<std::vector<Loop>> loops(solvers.size(), std::vector<Loop>(starts.size()));
      std::atomic<int> next{0};
      const auto work = [&] {
        for (int i; (i = next++) < samples;) {
          Scenario sc = *base;
          sc.design = design;
          sc.N = N;
          sc.start = starts[std::size_t(i)];
          for (std::size_t s = 0; s < solvers.size(); ++s)
            loops[s][std::size_t(i)] = runLoop(sc, solvers[s], sim, timeLimit);
        }
      };
      {
        std::vector<std::jthread> pool;
        for (int t = 0; t < threads; ++t) pool.emplace_back(work);
      }
      for (std::size_t s = 0; s < solvers.size(); ++s) {
        int withFailure = 0, failedSteps = 0, farAway = 0, alone = 0;
        std::vector<double> finals, ms;
        for (std::size_t i = 0; i < starts.size(); ++i) {
          const Loop& l = loops[s][i];
          withFailure += l.failed > 0;
          failedSteps += l.failed;
          farAway += l.finalError > away;
          bool otherFailed = false;
          for (std::size_t o = 0; o < solvers.size(); ++o)
            if (o != s && loops[o][i].failed > 0) otherFailed = true;
          alone += l.failed > 0 && !otherFailed;
          finals.push_back(l.finalError);
          ms.insert(ms.end(), l.ms.begin(), l.ms.end());
        }
        const Summary f = summarize(finals);
        std::printf("| %s | %s | %s | %d | %d | %d | %.1f mm | %.1f mm | %.3f ms | %d |\n", name.c_str(),
                    designName.c_str(), solvers[s].c_str(), withFailure, failedSteps, farAway,
                    1000.0 * f.median, 1000.0 * f.max, summarize(ms).median, alone);
        std::fflush(stdout);
      }
      if (!list) continue;
      for (std::size_t i = 0; i < starts.size(); ++i)
        if ((loops[0][i].failed > 0) != (loops[1][i].failed > 0))
          std::printf("  only %s failed (%d steps): start (%.17g, %.17g, %.17g)\n",
                      loops[0][i].failed > 0 ? solvers[0].c_str() : solvers[1].c_str(),
                      std::max(loops[0][i].failed, loops[1][i].failed), starts[i].x, starts[i].y,
                      starts[i].theta);
    }
  }
  return 0;
}
