// `reproduce`: the paper's section V in one command: Table I, the tracking summary, one
// CSV log per run and figures like Figs. 2-5.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "app/cli/common.hpp"
#include "app/cli/figures.hpp"
#include "app/cli/out_dir.hpp"
#include "app/cli/verbs.hpp"
#include "app/common/exit_codes.hpp"
#include "core/experiment/reproduction.hpp"
#include "core/experiment/run_metadata.hpp"
#include "core/util/number_text.hpp"
#include "core/util/version.hpp"

namespace wmr::cli {

namespace {

// Where a headless build says, beside the tables, why the figures are missing: whoever
// opens the folder later did not see stderr.
constexpr const char* kFiguresNote = "FIGURES.md";

void writeFiguresNote(const std::string& dir, const std::string& why) {
  const std::string path = dir + "/" + kFiguresNote;
  std::ofstream f(path);
  f << "# No figures\n\n"
    << "`wmr-nmpc-cli reproduce` wrote Table I (table1.md, table1.csv), the tracking summary\n"
    << "(tracking.md) and one CSV log per run (logs/), but no figures: " << why << ".\n\n"
    << "A build with the GUI (WMR_BUILD_GUI=ON, Qt 6 and QCustomPlot) draws fig2-forward.png,\n"
    << "fig2-parallel.png, fig3-controls.png, fig4-tracking-paths.png and fig5-tracking-errors.png\n"
    << "when it runs `wmr-nmpc-cli reproduce --out DIR`.\n";
  f.close();
  if (!f) throw std::runtime_error("cannot write " + path);
}

struct ReproduceArgs {
  std::string out;
  SolverArgs solver;
  bool noFigures = false, quiet = false;
};

int reproduce(const ReproduceArgs& args) {
  std::string out = args.out;
  try {
    if (out.empty()) out = defaultReproductionDir();  // app/cli/out_dir.hpp
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  const RunChoice ro = runChoiceFrom(args.solver);
  try {
    prepareReproductionDir(out);  // before 30 runs, not after them
  } catch (const std::exception& e) {
    throw UsageError(std::string("--out: ") + e.what());
  }
  const bool quiet = args.quiet;
  const auto t0 = std::chrono::steady_clock::now();
  const Reproduction rep = reproducePaper(ro.lane(Scenario{}), ro.loop, [quiet](int done, int total, const ReproducedRun& r) {
    if (quiet) return;
    const RunMetrics& m = r.metrics;
    std::fprintf(stderr, "[%2d/%d] %-13s %-9s x_e = (%7s mm, %7s mm, %7s rad)  C median %s ms\n", done,
                 total, r.scenario.name.c_str(), std::string(toString(r.scenario.design)).c_str(),
                 fixedText(m.finalError(0) * 1000, 1).c_str(), fixedText(m.finalError(1) * 1000, 1).c_str(),
                 fixedText(m.finalError(2), 4).c_str(), millisecondsText(m.solveMs.median).c_str());
  });
  RunDescription how;
  how.app = "wmr-nmpc-cli";
  how.version = kVersion;
  how.settings = ro.lane(Scenario{});  // each log's scenario is its run's
  writeReproduction(rep, out, how);
  std::cout << "wrote " << out << "/table1.md, table1.csv, tracking.md and " << rep.runs.size()
            << " logs in " << out << "/logs\n";
  if (!args.noFigures) {
    if (const std::string why = figuresUnavailable(); !why.empty()) {
      writeFiguresNote(out, why);
      std::cerr << "wmr-nmpc-cli reproduce: no figures: " << why << "\n";
      std::cout << "wrote no figures (" << why << "); " << out << "/" << kFiguresNote
                << " says so\n";
    } else {
      const std::vector<std::string> files = renderFigures(rep, out);
      std::error_code ignored;  // a headless run's note, now untrue; the figures are what matters
      std::filesystem::remove(out + "/" + kFiguresNote, ignored);
      std::cout << "wrote " << files.size() << " figures: ";
      for (std::size_t i = 0; i < files.size(); ++i) std::cout << (i ? ", " : "") << files[i];
      std::cout << "\n";
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "\n" << table1Markdown(rep) << "\n" << trackingMarkdown(rep) << "\nreproduced "
            << rep.runs.size() << " runs in " << seconds << " s\n";
  return exitcode::kOk;
}

}  // namespace

VerbAction defineReproduce(CLI::App& verb) {
  auto a = std::make_shared<ReproduceArgs>();
  // The results do not depend on where a solve stops inside this tolerance.
  a->solver.solver.tolerance = kReproductionTolerance;
  verb.add_option("--out", a->out,
                  "output directory (created when missing); default\n"
                  "./wmr-nmpc-reproduction, or $HOME/wmr-nmpc-reproduction when\n"
                  "the current directory is not writable")
      ->type_name("DIR");
  verb.add_flag("--no-figures", a->noFigures,
                "skip the PNG figures (a build without Qt always skips them,\n"
                "and says so on stderr and in DIR/FIGURES.md)");
  verb.add_flag("--quiet", a->quiet, "no progress line per run");
  std::ostringstream tol;
  tol << "solver tolerance (default " << kReproductionTolerance << " here: the results\n"
      << "do not depend on where a solve stops inside it)";
  addSolverOptions(verb, a->solver, tol.str());
  return [a] { return reproduce(*a); };
}

}  // namespace wmr::cli
