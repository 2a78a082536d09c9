#include "app/cli/verbs.hpp"

namespace wmr::cli {

const std::vector<Verb>& verbs() {
  static const std::vector<Verb> list = {
      {"scenarios", "list the paper's experiments by name", defineScenarios},
      {"parameters",
       "list the parameters a run has: name, file member and log key, flag, unit, range, meaning",
       defineParameters},
      {"conditions",
       "print the stability conditions (17a), (17b), the admissible alpha and beta, region (18)",
       defineConditions},
      {"run", "run one closed-loop experiment and print the paper's metrics", defineRun},
      {"reproduce",
       "run all of the paper's experiments under the three designs; write Table I, the tracking "
       "summary, CSV logs and figures",
       defineReproduce},
      {"bench", "per-step solve time (median, p95, p99, max) and iterations of the closed loops",
       defineBench},
      {"sweep",
       "a parameter study: one or more settings swept over a grid (or a Latin hypercube) of closed "
       "loops, one row per point",
       defineSweep},
      {"robustness",
       "seeded random starts around a parking goal under the designs, solvers and horizons compared, "
       "paired: a summary table, every loop, a map",
       defineRobustness},
      {"lesson",
       "check a guided lesson's folder (every setup applies, every choice and check evaluates on a real run, "
       "every file exists) or list the installed lessons",
       defineLesson},
  };
  return list;
}

}  // namespace wmr::cli
