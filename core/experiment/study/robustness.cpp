#include "core/experiment/study/robustness.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/experiment/metrics.hpp"
#include "core/experiment/study/cell_codec.hpp"
#include "core/experiment/study/param_spec.hpp"
#include "core/experiment/study/splitmix.hpp"
#include "core/scenario/limits.hpp"
#include "core/settings/scenario_io.hpp"
#include "core/simulation/simulator.hpp"

namespace wmr::study {

std::string RobustnessConfig::Combination::text() const {
  return std::string(toString(design)) + " " + std::string(toString(solver)) + " N=" + std::to_string(N);
}

RobustnessConfig::Combination RobustnessConfig::combination(int k) const {
  const int nh = int(horizons.size()), ns = int(solvers.size());
  return {designs.at(std::size_t(k / (nh * ns))), solvers.at(std::size_t(k / nh % ns)),
          horizons.at(std::size_t(k % nh))};
}

std::vector<Pose> robustnessStarts(const RobustnessConfig& c) {
  SplitMix rng{c.seed};
  std::vector<Pose> out(std::size_t(c.starts));
  const Pose goal = c.base.reference.goal;
  for (Pose& p : out) {
    if (c.region == StartRegion::Box) {
      p.x = goal.x + (2.0 * rng.uniform() - 1.0) * c.outer;
      p.y = goal.y + (2.0 * rng.uniform() - 1.0) * c.outer;
    } else {
      // Uniform over the ring's area.
      const double r = std::sqrt(c.inner * c.inner + rng.uniform() * (c.outer * c.outer - c.inner * c.inner));
      const double phi = 2.0 * std::numbers::pi * rng.uniform();
      p.x = goal.x + r * std::cos(phi);
      p.y = goal.y + r * std::sin(phi);
    }
    p.theta = -std::numbers::pi + 2.0 * std::numbers::pi * rng.uniform();
  }
  return out;
}

void validate(const RobustnessConfig& c) {
  if (c.base.reference.kind != ReferenceKind::Parking)
    throw StudyError("the starts surround a parking goal: " + c.base.name + " is not a parking scenario");
  if (c.designs.empty() || c.solvers.empty() || c.horizons.empty())
    throw StudyError("give at least one design, one solver and one horizon");
  for (int N : c.horizons)
    if (!limits::kN.contains(N)) throw StudyError("horizon N=" + std::to_string(N) + " outside " + limits::kN.text());
  if (c.starts < 1 || double(c.starts) * c.combinations() > 1e7)
    throw StudyError("--starts: " + std::to_string(c.starts) + " starts times " + std::to_string(c.combinations()) +
                     " combinations: between 1 and 10^7 loops");
  if (!(c.away > 0.0)) throw StudyError("--away must be more than 0 m");
  if (!(c.outer > 0.0 && c.outer <= 100.0) || !(c.inner >= 0.0 && c.inner < c.outer))
    throw StudyError("the starts' region: 0 <= inner < outer <= 100 m");
}

std::optional<RobustnessLoop> runRobustnessPoint(const RobustnessConfig& c, const std::vector<Pose>& starts,
                                                 int index, std::stop_token stop) {
  const auto t0 = std::chrono::steady_clock::now();
  const RobustnessConfig::Combination k = c.combination(index % c.combinations());
  Scenario sc = c.base;
  sc.design = k.design;
  sc.N = k.N;
  sc.start = starts.at(std::size_t(index / c.combinations()));
  RunSettings settings{.scenario = sc, .solver = c.solver, .simulator = c.simulator};
  settings.solver.solver = k.solver;
  Simulator plant(settings.simulator);
  if (stop.stop_requested()) return std::nullopt;
  ClosedLoopRunner runner(std::move(settings), plant);
  RunOutcome outcome;
  {
    const std::stop_callback halt(stop, [&] { runner.stop(); });
    outcome = runner.run();
  }
  if (outcome.end == RunEnd::Stopped) return std::nullopt;
  const RunMetrics m = computeMetrics(sc, runner.records(), outcome);
  RobustnessLoop l;
  l.verdict = verdictOf(outcome);
  l.steps = m.steps;
  l.failedSteps = m.failures;
  l.finalError = m.finalPositionError;
  l.gamma = m.gamma;
  l.cMedianMs = m.solveMs.median;
  l.loopS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return l;
}

std::string encodeLoop(const RobustnessLoop& l) {
  std::string out = "L " + std::to_string(int(l.verdict)) + " " + std::to_string(l.steps) + " " +
                    std::to_string(l.failedSteps);
  for (double v : {l.finalError, l.gamma, l.cMedianMs, l.loopS}) putNumber(out, v);
  return out;
}

RobustnessLoop decodeLoop(const std::string& line) {
  if (line.rfind("L ", 0) != 0) throw StudyError("not a robustness loop's line: " + line.substr(0, 40));
  const char* at = line.c_str() + 2;
  RobustnessLoop l;
  l.verdict = RunVerdict(takeInteger(at));
  l.steps = int(takeInteger(at));
  l.failedSteps = int(takeInteger(at));
  for (double* v : {&l.finalError, &l.gamma, &l.cMedianMs, &l.loopS}) *v = takeNumber(at);
  return l;
}

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

void writeRobustnessCsv(std::ostream& os, const RobustnessConfig& c, const std::vector<Pose>& starts,
                        const std::vector<std::optional<RobustnessLoop>>& loops, bool timing) {
  os << "start,x,y,theta,design,solver,N,end,steps,failed_steps,e_mm,gamma";
  if (timing) os << ",c_median_ms,loop_s";
  os << "\n";
  for (std::size_t i = 0; i < loops.size(); ++i) {
    if (!loops[i]) continue;
    const RobustnessLoop& l = *loops[i];
    const int s = int(i) / c.combinations();
    const RobustnessConfig::Combination k = c.combination(int(i) % c.combinations());
    const Pose& p = starts[std::size_t(s)];
    os << s << "," << num(p.x) << "," << num(p.y) << "," << num(p.theta) << "," << toString(k.design) << ","
       << toString(k.solver) << "," << k.N << "," << key(l.verdict) << "," << l.steps << "," << l.failedSteps << ","
       << num(1000.0 * l.finalError) << "," << num(l.gamma);
    if (timing) os << "," << num(l.cMedianMs) << "," << num(l.loopS);
    os << "\n";
  }
}

namespace {

bool everyRan(const RobustnessConfig& c, const std::vector<std::optional<RobustnessLoop>>& loops, int start) {
  for (int k = 0; k < c.combinations(); ++k)
    if (!loops[std::size_t(start * c.combinations() + k)]) return false;
  return true;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

void writeRobustnessSummary(std::ostream& os, const RobustnessConfig& c,
                            const std::vector<std::optional<RobustnessLoop>>& loops, bool timing) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "| design | solver | N | loops | loops with a failed step | failed steps | every solve failed | "
                "loops ending > %.0f mm away | median final error | largest final error | only this one failed |%s\n"
                "|---|---|---|---|---|---|---|---|---|---|---|%s\n",
                1000.0 * c.away, timing ? " median C |" : "", timing ? "---|" : "");
  os << buf;
  const int nk = c.combinations();
  for (int k = 0; k < nk; ++k) {
    int n = 0, withFailure = 0, failedSteps = 0, everyFailed = 0, away = 0, alone = 0;
    std::vector<double> finals, cs;
    for (int s = 0; s < c.starts; ++s) {
      const auto& l = loops[std::size_t(s * nk + k)];
      if (!l) continue;
      ++n;
      withFailure += l->failed();
      failedSteps += l->failedSteps;
      everyFailed += l->verdict == RunVerdict::EverySolveFailed;
      away += l->endsAway(c.away);
      finals.push_back(l->finalError);
      cs.push_back(l->cMedianMs);
      if (l->failed() && everyRan(c, loops, s)) {
        bool other = false;
        for (int o = 0; o < nk; ++o)
          if (o != k && loops[std::size_t(s * nk + o)]->failed()) other = true;
        alone += !other;
      }
    }
    const RobustnessConfig::Combination m = c.combination(k);
    const double largest = finals.empty() ? NAN : *std::max_element(finals.begin(), finals.end());
    std::snprintf(buf, sizeof buf, "| %s | %s | %d | %d | %d | %d | %d | %d | %.1f mm | %.1f mm | %d |", 
                  std::string(toString(m.design)).c_str(), std::string(toString(m.solver)).c_str(), m.N, n, withFailure, failedSteps,
                  everyFailed, away, 1000.0 * median(finals), 1000.0 * largest, nk > 1 ? alone : 0);
    os << buf;
    if (timing) {
      std::snprintf(buf, sizeof buf, " %.3f ms |", median(cs));
      os << buf;
    }
    os << "\n";
  }
}

void writeOnlyOneFailed(std::ostream& os, const RobustnessConfig& c, const std::vector<Pose>& starts,
                        const std::vector<std::optional<RobustnessLoop>>& loops) {
  const int nk = c.combinations();
  for (int s = 0; s < c.starts; ++s) {
    if (!everyRan(c, loops, s)) continue;
    int failed = 0, which = 0;
    for (int k = 0; k < nk; ++k)
      if (loops[std::size_t(s * nk + k)]->failed()) {
        ++failed;
        which = k;
      }
    if (failed != 1 || nk < 2) continue;
    const Pose& p = starts[std::size_t(s)];
    char buf[256];
    const int steps = loops[std::size_t(s * nk + which)]->failedSteps;
    std::snprintf(buf, sizeof buf, "start %d (%.17g, %.17g, %.17g): only %s failed, %d failed step%s\n", s, p.x,
                  p.y, p.theta, c.combination(which).text().c_str(), steps, steps == 1 ? "" : "s");
    os << buf;
  }
}

std::string robustnessIdentity(const RobustnessConfig& c) {
  std::string s = scenarioToJson(c.base) + "\nrobustness " + c.simulator.describe() + " tol";
  putNumber(s, c.solver.tolerance);
  s += " iter " + std::to_string(c.solver.maxIterations) + " real-time " + std::to_string(int(c.solver.realTime)) +
       " limit";
  putNumber(s, c.solver.timeLimit);
  s += " seed " + std::to_string(c.seed) + " sim-seed " + std::to_string(c.simulator.seed) + " starts " +
       std::to_string(c.starts) + " region " + std::to_string(int(c.region));
  for (double v : {c.inner, c.outer, c.base.duration, c.base.dt}) putNumber(s, v);
  for (int k = 0; k < c.combinations(); ++k) s += " [" + c.combination(k).text() + "]";
  return s;
}

}  // namespace wmr::study
