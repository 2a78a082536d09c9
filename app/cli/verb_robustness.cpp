// `robustness`: seeded random starts around a parking goal, each a closed loop under every
// design, solver and horizon compared (core/experiment/study/robustness.hpp); a summary table
// per combination, the loops as CSV, the starts where only one combination failed, a map.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>

#include "app/cli/common.hpp"
#include "app/cli/figures.hpp"
#include "app/cli/interrupt.hpp"
#include "app/cli/progress_line.hpp"
#include "app/cli/study_run.hpp"
#include "app/cli/transport.hpp"
#include "app/cli/verbs.hpp"
#include "app/common/exit_codes.hpp"
#include "core/settings/scenario_document.hpp"
#include "core/experiment/study/param_spec.hpp"
#include "core/experiment/study/robustness.hpp"
#include "core/scenario/limits.hpp"

namespace wmr::cli {

namespace {

struct RobustnessArgs {
  std::string scenario = "forward-90", ring, csv, png;
  std::vector<std::string> designs{"region"}, solvers{"riccati"};
  std::vector<int> horizons{30};
  int starts = 100, threads = 0;
  unsigned long long seed = 1;
  double box = 3.0, away = 0.1, duration = 0.0;
  ParameterArgs solverRows;  // --tolerance, --max_iterations, --time_limit
  bool effects = false, list = false, quiet = false, realTime = false;
  SimulatorArgs simulator;
  StudyRunArgs run;
  CLI::Option* givenBox = nullptr;
};

study::RobustnessConfig robustnessConfig(const RobustnessArgs& a) {
  study::RobustnessConfig c;
  const ScenarioDocument file = resolveScenarioDocument(a.scenario);
  c.base = file.scenario;
  if (a.duration > 0.0) {
    if (!limits::kDuration.contains(a.duration)) throw UsageError("--duration must be in " + limits::kDuration.text());
    c.base.duration = a.duration;
  }
  c.designs.clear();
  for (const std::string& d : a.designs) {
    const auto design = parseTerminalDesign(d);
    if (!design) throw UsageError("--designs: " + terminalDesignNames() + ", not '" + d + "'");
    c.designs.push_back(*design);
  }
  c.solvers.clear();
  for (const std::string& s : a.solvers) {
    const auto kind = solverKind(s);
    if (!kind) throw UsageError("--solvers: unknown solver '" + s + "' (riccati or ipopt)");
    c.solvers.push_back(*kind);
  }
  c.horizons = a.horizons;
  c.starts = a.starts;
  c.seed = a.seed;
  c.away = a.away;
  if (!a.ring.empty()) {
    if (a.givenBox->count()) throw UsageError("--box and --ring: give one of them");
    char* end = nullptr;
    c.inner = std::strtod(a.ring.c_str(), &end);
    if (*end != ':') throw UsageError("--ring: INNER:OUTER in m, as 1:3");
    const char* outer = end + 1;
    c.outer = std::strtod(outer, &end);
    if (end == outer || *end) throw UsageError("--ring: INNER:OUTER in m, as 1:3");
    c.region = study::StartRegion::Ring;
  } else {
    c.outer = a.box;
  }
  c.simulator = simulatorOptionsFrom(a.simulator, file.simulator);
  if (a.effects)
    c.simulator.noise = c.simulator.actuationDelay = c.simulator.accelerationLimits = c.simulator.slip =
        c.simulator.quantization = true;
  applySolverRows(a.solverRows, c.solver);
  c.solver.realTime = a.realTime;
  try {
    study::validate(c);
  } catch (const study::StudyError& e) {
    throw UsageError(e.what());
  }
  return c;
}

int robustness(const RobustnessArgs& a) {
  const study::RobustnessConfig c = robustnessConfig(a);
  if (a.threads < 0 || a.threads > 256) throw UsageError("--threads must be in [0, 256] (0: every core)");
  if (!a.png.empty() && !figuresUnavailable().empty())
    throw UsageError("--png: cannot draw the map: " + figuresUnavailable());
  StudyRunArgs run = a.run;
  if (run.journal.empty() && !a.csv.empty()) run.journal = a.csv + ".journal";
  if (run.resume && run.journal.empty())
    throw UsageError("--resume: give the study's --journal FILE (or its --csv FILE, beside which it is kept)");

  InterruptWatch interrupt;
  const std::unique_ptr<study::PointTransport> transport =
      makeTransport(a.threads > 0 ? a.threads : study::defaultThreads());
  const bool writer = transport->writer();
  const std::vector<Pose> starts = study::robustnessStarts(c);
  const int total = c.points();
  std::unique_ptr<study::Journal> journal;
  std::vector<std::optional<study::RobustnessLoop>> loops(std::size_t(writer ? total : 0));
  study::StudyProgress p;
  p.total = total;
  const auto failedLoop = [](const study::RobustnessLoop& l) { return l.failed(); };
  if (writer) {
    journal = openJournal(run, study::robustnessIdentity(c));
    std::string combos;
    for (int k = 0; k < c.combinations(); ++k) combos += (k ? "; " : "") + c.combination(k).text();
    std::fprintf(stderr, "robustness of %s: %d starts (seed %llu, %s) x %d combinations (%s): %d loops on %s\n",
                 c.base.name.c_str(), c.starts, a.seed, c.region == study::StartRegion::Box ? "box" : "ring",
                 c.combinations(), combos.c_str(), total, transport->describe().c_str());
    if (journal)
      for (const auto& [i, line] : journal->done())
        if (i < total) {
          loops[std::size_t(i)] = study::decodeLoop(line);
          ++p.done;
          p.failures += failedLoop(*loops[std::size_t(i)]);
        }
    p.resumed = p.done;
    if (p.resumed)
      std::fprintf(stderr, "resuming: %d of %d loops done in %s\n", p.resumed, total, journal->path().c_str());
  }
  std::vector<int> todo;
  for (int i = 0; writer && i < total; ++i)
    if (!loops[std::size_t(i)]) todo.push_back(i);
  std::stop_source stop;
  interrupt.onFirst([&](int) { stop.request_stop(); });
  const InterruptWatch::Forget forget(interrupt);
  ProgressLine progress(a.quiet || !writer, "loops");
  if (writer) progress.start(total, p.resumed);
  p.workers = transport->workers();
  const auto t0 = std::chrono::steady_clock::now();
  transport->run(
      todo,
      [&](int i, std::stop_token st) -> std::optional<std::string> {
        const auto l = study::runRobustnessPoint(c, starts, i, st);
        if (!l) return std::nullopt;
        return study::encodeLoop(*l);
      },
      [&](int i, const std::string& line) {
        loops[std::size_t(i)] = study::decodeLoop(line);
        if (journal) journal->append(i, line);
        ++p.done;
        p.failures += failedLoop(*loops[std::size_t(i)]);
        p.elapsedS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const int left = total - p.done;
        p.etaS = left > 0 ? p.elapsedS / (p.done - p.resumed) * left : 0.0;
        progress(p);
      },
      stop.get_token());
  progress.stop();
  if (!writer) return exitcode::kOk;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "%d loops in %.2f s\n", p.done - p.resumed, wall);
  if (p.done < total) {
    std::fprintf(stderr, "interrupted%s%s: %d of %d loops finished; writing those\n", interrupt.signal() ? " by " : "",
                 interrupt.signal() ? InterruptWatch::describe(interrupt.signal()) : "", p.done, total);
    sayHowToResume(journal.get());
  }
  const bool timing = !run.noTiming;
  std::ostringstream table;
  study::writeRobustnessSummary(table, c, loops, timing);
  if (a.list) {
    table << "\n";
    study::writeOnlyOneFailed(table, c, starts, loops);
  }
  std::cout << table.str();
  if (!a.csv.empty()) {
    std::ofstream f(a.csv);
    if (!f) throw std::runtime_error("cannot write " + a.csv);
    study::writeRobustnessCsv(f, c, starts, loops, timing);
    f.flush();
    if (!f) throw std::runtime_error("error while writing " + a.csv);
    std::fprintf(stderr, "wrote %s\n", a.csv.c_str());
  }
  if (!a.png.empty()) {
    renderRobustnessMap(c, starts, loops, a.png);
    std::fprintf(stderr, "wrote %s\n", a.png.c_str());
  }
  std::cout.flush();
  if (!std::cout) throw std::runtime_error("error while writing to stdout");
  if (interrupt.signal()) return InterruptWatch::exitCode(interrupt.signal());
  if (p.done < total) return exitcode::kInterrupted;
  finishJournal(std::move(journal));
  return exitcode::kOk;
}

}  // namespace

VerbAction defineRobustness(CLI::App& verb) {
  auto a = std::make_shared<RobustnessArgs>();
  verb.add_option("--scenario", a->scenario, "a parking scenario, catalogue name or file (default\nforward-90): its goal is the centre of the starts")
      ->type_name("NAME");
  verb.add_option("--starts", a->starts, "seeded random start poses (default 100), any heading")->type_name("N");
  verb.add_option("--seed", a->seed, "seed of the starts (default 1)")->type_name("S");
  a->givenBox = verb.add_option("--box", a->box, "starts uniform in a square of this half side around\nthe goal, m (default 3)")
                    ->type_name("M");
  verb.add_option("--ring", a->ring, "starts uniform in a ring of these radii around the\ngoal instead, m")
      ->type_name("IN:OUT");
  verb.add_option("--designs", a->designs, "designs compared (default region): " + terminalDesignNames(", "))
      ->type_name("D,...")
      ->delimiter(',');
  verb.add_option("--solvers", a->solvers, "solvers compared (default riccati): riccati, ipopt")
      ->type_name("S,...")
      ->delimiter(',');
  verb.add_option("--horizons", a->horizons, "horizons N compared (default 30)")->type_name("N,...")->delimiter(',');
  verb.add_option("--duration", a->duration, "length of each loop, s (default: the scenario's)")->type_name("S");
  addSolverRowOptions(verb, a->solverRows, "solver tolerance (default 1e-6)");
  a->solverRows.option("time_limit")
      ->description("wall-clock limit per solve, s (default: none, so that\nthe numbers do not depend on the machine's load)");
  verb.add_flag("--real-time", a->realTime,
                "each solve limited to 80 % of dt, as on a robot (the\n"
                "numbers then depend on the machine's load)");
  verb.add_option("--away", a->away, "a loop ending farther than this from the goal ends\naway, m (default 0.1)")
      ->type_name("M");
  verb.add_flag("--effects", a->effects, "every simulator effect on (noise, delay, accelerations,\nslip, quantization)");
  addSimulatorOptions(verb, a->simulator);
  verb.add_option("--csv", a->csv, "every loop, one row per start and combination")->type_name("FILE");
  verb.add_option("--png", a->png, "the map of the starts coloured by outcome, one panel\nper combination")
      ->type_name("FILE");
  verb.add_flag("--list", a->list, "after the table, the starts from which only one\ncombination failed");
  verb.add_option("--threads", a->threads,
                  "worker threads (default 0: every core; under mpirun or\nsrun one per rank); the numbers do not depend on it")
      ->type_name("N");
  addStudyRunOptions(verb, a->run, "loops");
  verb.add_flag("--quiet", a->quiet, "no progress lines on stderr");
  verb.footer(
      "The same starts for every combination: the comparison is paired. The summary table goes\n"
      "to stdout. Ctrl-C stops and writes the loops finished so far (exit 130); --resume with the\n"
      "same command runs the others. `mpirun -np K wmr-nmpc-cli robustness ...` spreads the loops\n"
      "over K ranks; rank 0 writes the same rows as one process.");
  return [a] { return robustness(*a); };
}

}  // namespace wmr::cli
