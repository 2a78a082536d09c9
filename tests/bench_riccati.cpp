// bench-riccati: the per-step solve time of the structured Riccati solver against Ipopt in
// the same run, on the four bench scenarios x {equality, region} at N = 30 and N = 120;
// with --smooth-rows also the structured solver on the region's smooth rows (as Ipopt
// solves them) instead of its four cones (RiccatiOptions::regularPieces).
// A benchmark, not a test: it prints, it asserts nothing. Usage: bench-riccati [N ...]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/experiment/controller_factory.hpp"
#include "core/experiment/metrics.hpp"
#include "core/riccati/dims.hpp"
#include "core/riccati/riccati_controller.hpp"
#include "core/experiment/runner.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/scenario/limits.hpp"
#include "core/simulation/simulator.hpp"

using namespace wmr;

namespace {

struct Figures {
  double median = 0.0, p99 = 0.0, iterations = 0.0;
  int steps = 0, failed = 0;
};

// One closed loop; the times of the converged steps. smoothRows: the Riccati IPM on the
// terminal ingredient's own rows.
Figures run(Scenario sc, const std::string& solver, int repeat, bool smoothRows = false) {
  std::vector<double> ms;
  Figures f;
  long iters = 0;
  for (int rep = 0; rep < repeat; ++rep) {
    Simulator plant;
    RunSettings o{.scenario = sc};
    o.solver.solver = *solverKind(solver);
    o.solver.timeLimit = 0.0;  // the default: measure, do not cut
    std::unique_ptr<Controller> c = makeController(sc, o.solver, o.substeps);
    if (auto* rc = dynamic_cast<RiccatiController*>(c.get()); rc && smoothRows) {
      riccati::RiccatiOptions ro = rc->riccatiOptions();
      ro.regularPieces = false;
      rc->setRiccatiOptions(ro);
    }
    std::vector<RunLane> lanes;
    lanes.emplace_back(o, plant, std::move(c));
    ClosedLoopRunner runner(std::move(lanes));
    runner.run();
    for (const StepRecord& r : runner.records()) {
      ++f.steps;
      if (!r.solve.success()) {
        ++f.failed;
        continue;
      }
      ms.push_back(r.solve.solveMs);
      iters += r.solve.iterations;
    }
  }
  const Summary s = summarize(ms);
  f.median = s.median;
  f.p99 = s.p99;
  f.iterations = ms.empty() ? 0.0 : double(iters) / ms.size();
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench-riccati: the per-step solve time of the Riccati IPM against Ipopt's"};
  std::vector<int> Ns{30, 120};
  app.add_option("N", Ns, "horizons, the first the base of the growth (default 30 120)")
      ->check(CLI::Range(1, 1000));
  int repeat = 1;
  app.add_option("--repeat", repeat, "closed loops per case, their steps pooled (default 1)")
      ->check(CLI::Range(1, 100));
  bool smooth = false;
  app.add_flag("--smooth-rows", smooth,
               "also the Riccati IPM on the region's smooth rows, not on its four cones");
  CLI11_PARSE(app, argc, argv);
  std::printf("%-12s %-8s %4s | %-31s | %-31s | %-13s\n", "scenario", "design", "N",
              "ipopt median/p99 ms (it, fail)", "riccati median/p99 ms (it, fail)",
              "ratio med/p99");
  std::vector<std::vector<double>> riccatiMedian(Ns.size());
  for (const char* name : {"forward-90", "parallel-0", "circle", "eight"})
    for (const TerminalDesign d : {TerminalDesign::Equality, TerminalDesign::Region})
      for (std::size_t n = 0; n < Ns.size(); ++n) {
        Scenario sc = *findScenario(name);
        sc.design = d;
        sc.N = Ns[n];
        const Figures ip = run(sc, "ipopt", repeat), rc = run(sc, "riccati", repeat);
        riccatiMedian[n].push_back(rc.median);
        std::printf("%-12s %-8s %4d | %7.3f %7.3f (%4.2f, %3d)     | %7.4f %7.4f (%4.2f, %3d)   "
                    "  | %5.3f %5.3f\n",
                    name, std::string(toString(d)).c_str(), sc.N, ip.median, ip.p99,
                    ip.iterations, ip.failed, rc.median, rc.p99, rc.iterations, rc.failed,
                    rc.median / ip.median, rc.p99 / ip.p99);
        if (smooth && d == TerminalDesign::Region) {
          const Figures sm = run(sc, "riccati", repeat, true);
          std::printf("%-12s %-8s %4d | smooth rows: %7.4f %7.4f (%4.2f, %3d); cones / smooth p99 %5.3f\n",
                      name, "region", sc.N, sm.median, sm.p99, sm.iterations, sm.failed,
                      rc.p99 / sm.p99);
        }
        std::fflush(stdout);
      }
  for (std::size_t n = 1; n < Ns.size(); ++n) {
    double worst = 0.0;
    for (std::size_t i = 0; i < riccatiMedian[n].size(); ++i)
      worst = std::max(worst, riccatiMedian[n][i] / riccatiMedian[0][i]);
    std::printf("riccati growth of the median N = %d -> %d: at most %.2fx\n", Ns[0], Ns[n], worst);
  }
  return 0;
}
