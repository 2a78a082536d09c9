#include "core/experiment/reproduction.hpp"

#include "core/experiment/run_metadata.hpp"
#include "core/experiment/run_verdict.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "core/experiment/csv_log.hpp"
#include "core/experiment/paper_values.hpp"
#include "core/model/angle.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/simulation/simulator.hpp"
#include "core/util/number_text.hpp"

namespace wmr {

Reproduction reproducePaper(const RunSettings& how, const RunOptions& loop,
                            const std::function<void(int, int, const ReproducedRun&)>& progress) {
  Reproduction rep;
  rep.solver = how.solver;
  const auto& cases = paperScenarios();
  const TerminalDesign designs[] = {TerminalDesign::Equality, TerminalDesign::Region,
                                    TerminalDesign::None};
  const int total = static_cast<int>(cases.size() * 3);
  for (const Scenario& base : cases) {
    for (const TerminalDesign d : designs) {
      ReproducedRun run;
      run.scenario = base;
      run.scenario.design = d;
      RunSettings settings = how;
      settings.scenario = run.scenario;
      settings.simulator = SimulatorOptions{};  // section V runs on the ideal simulator
      Simulator sim(settings.simulator);
      ClosedLoopRunner runner(std::move(settings), sim, loop);
      run.outcome = runner.run();
      run.records = runner.records();
      run.metrics = computeMetrics(run.scenario, run.records, run.outcome);
      run.logFile = "logs/" + base.name + "-" + std::string(toString(d)) + ".csv";
      rep.runs.push_back(std::move(run));
      if (progress) progress(static_cast<int>(rep.runs.size()), total, rep.runs.back());
    }
  }
  return rep;
}

namespace {

std::string thetaLabel(const Scenario& s) {
  const int deg = static_cast<int>(std::lround(radToDeg(s.reference.goal.theta)));
  switch (deg) {
    case 0: return "0";
    case 90: return "pi/2";
    case 180: return "pi";
    case 270: return "3pi/2";
    default: return std::to_string(deg) + " deg";
  }
}

// Tables are read by people: never "-0.00" (core/util/number_text.hpp).
std::string fmt(double v, int precision) { return fixedText(v, precision); }

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << text;
  if (!out) throw std::runtime_error("error while writing " + path);
}

}  // namespace

std::string table1Csv(const Reproduction& r) {
  std::ostringstream os;
  os << "design,case,theta_r,xe_mm,ye_mm,thetae_rad,C_ms,C_median_ms,gamma,final_v,final_omega,"
        "paper_xe_mm,paper_ye_mm,paper_thetae_rad,paper_C_ms,paper_gamma\n";
  for (const auto& run : r.runs) {
    if (run.scenario.reference.kind != ReferenceKind::Parking) continue;
    const RunMetrics& m = run.metrics;
    os << toString(run.scenario.design) << "," << run.scenario.name << "," << thetaLabel(run.scenario)
       << "," << fmt(m.finalError(0) * 1000, 2) << "," << fmt(m.finalError(1) * 1000, 2) << ","
       << fmt(m.finalError(2), 4) << "," << fmt(m.solveMs.mean, 3) << ","
       << fmt(m.solveMs.median, 3) << "," << fmt(m.gamma, 3) << ","
       << fmt(m.finalVelocity(0), 5) << "," << fmt(m.finalVelocity(1), 5);
    if (auto p = paperTableI(run.scenario.name, run.scenario.design))
      os << "," << p->xeMm << "," << p->yeMm << "," << p->thetaeRad << "," << p->cMs << ","
         << p->gamma;
    else
      os << ",,,,,";
    os << "\n";
  }
  return os.str();
}

std::string reproductionProvenance(const Reproduction& r) {
  const SolverSettings& o = r.solver;
  std::ostringstream os;
  os << "Solved by " << (o.solver == SolverKind::Ipopt ? "Ipopt (KKT solver " + o.ipopt.linearSolver + ")"
                                             : std::string(o.riccati.realTimeIteration
                                                               ? "the structured Riccati solver's real-time iteration"
                                                               : "the structured Riccati interior point solver"))
     << " (--solver " << toString(o.solver) << "), tolerance " << o.tolerance << ", at most "
     << o.maxIterations << " iterations per solve, ";
  if (o.dependsOnMachine())
    os << "a wall-clock limit of "
       << (o.timeLimit > 0.0 ? fmt(o.timeLimit * 1000.0, 1) + " ms" : std::string("80 % of dt"))
       << " per solve (the numbers depend on the machine)";
  else
    os << "no wall-clock limit (the numbers are the same on every machine but C)";
  os << ".";
  int some = 0, every = 0;
  std::string names;
  for (const ReproducedRun& run : r.runs) {
    const RunVerdict v = verdictOf(run.outcome);
    if (v == RunVerdict::EverySolveFailed) ++every;
    else if (run.outcome.failedSolves > 0) ++some;
    else continue;
    names += (names.empty() ? "" : ", ") + run.scenario.name + "/" + std::string(toString(run.scenario.design)) +
             " (" + std::to_string(run.outcome.failedSolves) + " of " + std::to_string(run.outcome.steps) + ")";
  }
  if (some + every == 0) os << " Every solve of every run solved.";
  else
    os << " " << every << " runs failed every solve and " << some
       << " had failed solves, whose steps applied a fallback: " << names << ".";
  return os.str();
}

std::string table1Markdown(const Reproduction& r) {
  std::ostringstream os;
  os << "# Table I, reproduced on the ideal simulator\n\n"
        "Final error x_e after 30 s (mm, mm, rad), mean computation per step C (ms) and control "
        "energy gamma = sum ||u||^2 dt. Ours first, the paper's (Pioneer 3-AT, ACADO) in "
        "brackets.\n\n" << reproductionProvenance(r) << "\n\n"
        "| design | case | theta_r | x_e (mm) | y_e (mm) | theta_e (rad) | C (ms) | gamma |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const auto& run : r.runs) {
    if (run.scenario.reference.kind != ReferenceKind::Parking) continue;
    const RunMetrics& m = run.metrics;
    const auto p = paperTableI(run.scenario.name, run.scenario.design);
    const auto both = [&](double ours, int prec, double paper) {
      return fmt(ours, prec) + (p ? " [" + fmt(paper, prec == 4 ? 2 : prec) + "]" : "");
    };
    os << "| " << toString(run.scenario.design) << " | " << run.scenario.name << " | "
       << thetaLabel(run.scenario) << " | " << both(m.finalError(0) * 1000, 1, p ? p->xeMm : 0)
       << " | " << both(m.finalError(1) * 1000, 1, p ? p->yeMm : 0) << " | "
       << both(m.finalError(2), 4, p ? p->thetaeRad : 0) << " | "
       << millisecondsText(m.solveMs.mean) << (p ? " [" + fmt(p->cMs, 2) + "]" : "") << " | "
       << both(m.gamma, 2, p ? p->gamma : 0)
       << " |\n";
  }
  return os.str();
}

std::string trackingMarkdown(const Reproduction& r) {
  std::ostringstream os;
  os << "# Trajectory tracking, reproduced on the ideal simulator\n\n"
        "Steady-state bands after the computed settling time (see docs/theory.md), the "
        "paper's (Pioneer 3-AT) in brackets.\n\n" << reproductionProvenance(r) << "\n\n"
        "| design | case | settling (s) | position band (mm) | orientation band (rad) | C mean (ms) | "
        "C median (ms) | gamma |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& run : r.runs) {
    if (run.scenario.reference.kind == ReferenceKind::Parking) continue;
    const RunMetrics& m = run.metrics;
    const auto p = paperTracking(run.scenario.name, run.scenario.design);
    os << "| " << toString(run.scenario.design) << " | " << run.scenario.name << " | "
       << fmt(m.settlingTime, 1) << " | " << fmt(m.positionBand * 1000, 1)
       << (p ? " [" + fmt(p->positionBandM * 1000, 0) + "]" : "") << " | "
       << fmt(m.orientationBand, 4) << (p ? " [" + fmt(p->orientationBandRad, 3) + "]" : "")
       << " | " << millisecondsText(m.solveMs.mean) << " | " << millisecondsText(m.solveMs.median) << " | "
       << fmt(m.gamma, 2) << " |\n";
  }
  return os.str();
}

void prepareReproductionDir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "logs", ec);
  if (ec) throw std::runtime_error("cannot create " + dir + "/logs: " + ec.message());
  // Writable as well as present: a probe file, removed again.
  const fs::path probe = fs::path(dir) / "logs" / ".write-test";
  {
    std::ofstream f(probe);
    if (!f) throw std::runtime_error("cannot write into " + dir + "/logs");
  }
  fs::remove(probe, ec);
}

namespace {
void writeAll(const Reproduction& r, const std::string& dir, const RunDescription* how) {
  prepareReproductionDir(dir);
  writeFile(dir + "/table1.md", table1Markdown(r));
  writeFile(dir + "/table1.csv", table1Csv(r));
  writeFile(dir + "/tracking.md", trackingMarkdown(r));
  for (const auto& run : r.runs) {
    CsvMetadata meta;
    if (how) {
      RunDescription d = *how;
      d.settings.scenario = run.scenario;
      d.outcome = run.outcome;
      d.settings.simulator = SimulatorOptions{};  // section V runs on the ideal simulator
      d.simulated = true;
      d.plant = Simulator(d.settings.simulator).name();
      meta = runMetadata(d);
    }
    writeCsvLog(dir + "/" + run.logFile, run.records, meta);
  }
}
}  // namespace

void writeReproduction(const Reproduction& r, const std::string& dir) { writeAll(r, dir, nullptr); }

void writeReproduction(const Reproduction& r, const std::string& dir, const RunDescription& how) {
  writeAll(r, dir, &how);
}

}  // namespace wmr
