// bench-link: the table of docs/robot.md ("Timing of the link"): circle and eight, both
// designs, on pioneer-emu configured as a Pioneer-protocol simulator's link (100.72 ms SIPs,
// 2-cycle command latency, whole mm/s and deg/s, 0.018 rad heading steps), with the four
// parts of the link's handling (pose age, prediction through the delay, packet grid,
// rounding) off, each alone, all, and all but each. Real time: the runs go `--jobs` at a
// time, each on its own emulator and port (their solves take a few ms of each 200 ms).
// Prints a Markdown table; asserts nothing.
#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <thread>

#include "core/experiment/run_verdict.hpp"
#include "tests/link_support.hpp"

using namespace wmr;
using namespace wmr::testing;

int main(int argc, char** argv) {
  CLI::App app("closed loops on a lagging Pioneer link, each part of its handling on and off", "bench-link");
  std::vector<std::string> scenarios{"circle", "eight"};
  int jobs = 8;
  double duration = 0.0, settled = 10.0;
  bool quick = false;
  app.add_option("--scenario", scenarios, "scenarios (default circle eight)");
  app.add_option("--jobs", jobs, "runs at a time (default 8)")->check(CLI::Range(1, 64));
  app.add_option("--duration", duration, "length of each run, s (default the scenario's: 25, 45)");
  app.add_option("--settled-after", settled, "the errors count from this time on, s (default 10)");
  app.add_flag("--quick", quick, "only none, all and each part alone");
  CLI11_PARSE(app, argc, argv);

  std::vector<LinkParts> configs;
  configs.push_back({});
  for (int i = 0; i < 4; ++i) {
    LinkParts p;
    (i == 0 ? p.age : i == 1 ? p.delay : i == 2 ? p.grid : p.round) = true;
    configs.push_back(p);
  }
  configs.push_back({true, true, true, true});
  if (!quick)
    for (int i = 0; i < 4; ++i) {
      LinkParts p{true, true, true, true};
      (i == 0 ? p.age : i == 1 ? p.delay : i == 2 ? p.grid : p.round) = false;
      configs.push_back(p);
    }
  struct Job {
    std::string scenario;
    TerminalDesign design;
    LinkParts parts;
    LinkFigures fig;
  };
  std::vector<Job> all;
  for (const std::string& s : scenarios)
    for (TerminalDesign d : {TerminalDesign::Equality, TerminalDesign::Region})
      for (const LinkParts& p : configs) all.push_back({s, d, p, {}});

  std::atomic<std::size_t> next{0};
  std::mutex out;
  std::vector<std::thread> pool;
  for (int w = 0; w < jobs; ++w)
    pool.emplace_back([&] {
      for (std::size_t i; (i = next++) < all.size();) {
        Job& j = all[i];
        RunOptions o;  // a robot's: the real-time limit of 80 % of dt
        j.fig = runOnLink(j.scenario, j.design, j.parts, o, duration, settled);
        std::lock_guard lock(out);
        std::fprintf(stderr, "%s %s %s: %.1f mm, jump %.1f mm\n", j.scenario.c_str(),
                     toString(j.design).data(), j.parts.name().c_str(), j.fig.maxError * 1000,
                     j.fig.maxJump * 1000);
      }
    });
  for (auto& t : pool) t.join();

  std::printf("| scenario | design | parts on | max error after %.0f s (mm) | max step jump (mm) | mean pose age (ms) | SIP period (ms) | outcome |\n",
              settled);
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const Job& j : all)
    std::printf("| %s | %s | %s | %.1f | %.1f | %.1f | %.2f | %s |\n", j.scenario.c_str(),
                toString(j.design).data(), j.parts.name().c_str(), j.fig.maxError * 1000,
                j.fig.maxJump * 1000, j.fig.meanAge * 1000, j.fig.period * 1000,
                describeOutcome(j.fig.outcome).c_str());
  return 0;
}
