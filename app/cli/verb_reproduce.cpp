// `reproduce`: the paper's section V in one command: Table I, the tracking summary, one
// CSV log per run and figures like Figs. 2-5.
#include <QApplication>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/cli/args.hpp"
#include "app/cli/common.hpp"
#include "app/cli/verbs.hpp"
#include "core/experiment/reproduction.hpp"
#include "widgets/report/paper_figures.hpp"

namespace wmr::cli {

int reproduceVerb(const std::vector<std::string>& argv) {
  Args args(argv, {"out", "tol", "max-iter", "substeps", "ipopt-print", "linear-solver", "time-limit", "ipopt-options"}, {"no-figures", "quiet"});
  const std::string out = args.require("out");
  RunOptions ro = runOptionsFromArgs(args);
  if (!args.value("tol")) ro.solver.tolerance = kReproductionTolerance;
  try {
    prepareReproductionDir(out);  // before 30 runs, not after them
  } catch (const std::exception& e) {
    throw UsageError(std::string("--out: ") + e.what());
  }
  const bool quiet = args.flag("quiet");
  const auto t0 = std::chrono::steady_clock::now();
  const Reproduction rep = reproducePaper(ro, [quiet](int done, int total, const ReproducedRun& r) {
    if (quiet) return;
    const RunMetrics& m = r.metrics;
    std::fprintf(stderr, "[%2d/%d] %-13s %-9s x_e = (%7.1f mm, %7.1f mm, %7.4f rad)  C median %.2f ms\n", done,
                 total, r.scenario.name.c_str(), std::string(toString(r.scenario.design)).c_str(),
                 m.finalError(0) * 1000, m.finalError(1) * 1000, m.finalError(2), m.solveMs.median);
  });
  writeReproduction(rep, out);
  std::cout << "wrote " << out << "/table1.md, table1.csv, tracking.md and " << rep.runs.size()
            << " logs in " << out << "/logs\n";
  if (!args.flag("no-figures")) {
    // QCustomPlot renders through QWidget: an off-screen platform needs no display.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    int qargc = 1;
    char name[] = "wmr-nmpc-cli";
    char* qargv[] = {name, nullptr};
    QApplication app(qargc, qargv);
    const QStringList files = widgets::renderPaperFigures(rep, QString::fromStdString(out));
    std::cout << "wrote " << files.size() << " figures: " << files.join(", ").toStdString() << "\n";
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "\n" << table1Markdown(rep) << "\n" << trackingMarkdown(rep) << "\nreproduced "
            << rep.runs.size() << " runs in " << seconds << " s\n";
  return 0;
}

}  // namespace wmr::cli
