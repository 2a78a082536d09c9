#include "app/cli/verbs.hpp"

#include "app/cli/common.hpp"

namespace wmr::cli {

const std::vector<Verb>& verbs() {
  static const std::vector<Verb> list = {
      {"scenarios", "scenarios [--json]", "list the paper's experiments by name", "", scenariosVerb},
      {"conditions", "conditions --scenario NAME [--json]",
       "print the stability conditions (17a), (17b), the admissible alpha and beta, region (18)",
       "      --scenario NAME   catalogue name or scenario file\n"
       "      --json            machine-readable report\n",
       conditionsVerb},
      {"run", "run --scenario NAME [--design NAME|compare] [--robot tcp:HOST:PORT|serial:DEV[:BAUD]] [options]",
       "run one closed-loop experiment and print the paper's metrics",
       std::string("      --scenario NAME    catalogue name or scenario file\n"
                   "      --design NAME      equality, region or none (default: the scenario's);\n"
                   "                         compare: equality and region in lock step, one step of\n"
                   "                         each at a time, metrics for both (not with --robot)\n"
                   "      --N N, --dt S, --duration S   override the scenario\n"
                   "      --tol X, --max-iter N, --substeps N   solver settings\n"
                   "      --solver ipopt|riccati  the NLP solver: Ipopt (default) or the structured\n"
                   "                         Riccati interior point method (reads --tol, --max-iter,\n"
                   "                         --time-limit; the Ipopt options below do not apply)\n"
                   "      --linear-solver ldl|mumps           Ipopt's KKT solver (default ldl)\n"
                   "      --time-limit S     wall-clock limit per solve (default 0.8 dt)\n"
                   "      --ipopt-options FILE   Ipopt options (\"name value\" lines) over core's;\n"
                   "                         ./ipopt.opt is never read\n"
                   "      --ipopt-print N    Ipopt's console output level (0-12)\n"
                   "      --robot ADDRESS    run on a Pioneer (or MobileSim, AMRISim, pioneer-emu) at\n"
                   "                         tcp:HOST[:PORT] (port 8101 by default) or serial:DEVICE[:BAUD]\n"
                   "                         instead of the embedded simulator; paced by the robot\n"
                   "      --paced [--speed F]   pace the loop to the wall clock (F times real time)\n"
                   "      --csv FILE         write the step log; compare: one file per design, FILE with\n"
                   "                         -equality or -region before its extension (run-equality.csv)\n"
                   "      --json             print the metrics as JSON; compare: an object per design,\n"
                   "                         keyed by design ({\"equality\": {...}, \"region\": {...}})\n"
                   "      --quiet            no progress lines\n") +
           kSimulatorHelp,
       runVerb},
      {"reproduce", "reproduce --out DIR [--no-figures] [--quiet]",
       "run all of the paper's experiments under the three designs; write Table I, the tracking "
       "summary, CSV logs and figures",
       "      --out DIR          output directory (created when missing)\n"
       "      --no-figures       skip the PNG figures (a build without Qt always skips them,\n"
       "                         and says so on stderr and in DIR/FIGURES.md)\n"
       "      --tol X            Ipopt's tolerance (default 1e-8 here: the results do not\n"
       "                         depend on where a solve stops inside it)\n"
       "      --max-iter N, --substeps N   solver settings\n"
       "      --solver ipopt|riccati  the NLP solver, as for run\n"
       "      --linear-solver ldl|mumps           Ipopt's KKT solver (default ldl)\n"
       "      --time-limit S     wall-clock limit per solve (default 0.8 dt)\n"
       "      --ipopt-options FILE   Ipopt options over core's, as for run\n",
       reproduceVerb},
      {"bench", "bench [--scenarios A,B] [--designs A,B] [--N 10,30,60,120] [--repeat R] [--json FILE]",
       "per-step solve time (median, p95, p99, max) and iterations of the closed loops",
       "      --scenarios LIST   default forward-90,parallel-0,circle,eight\n"
       "      --designs LIST     default equality,region,none\n"
       "      --N LIST           horizons, default 10,30,60,120\n"
       "      --repeat R         run each loop R times and pool the solve times (default 1)\n"
       "      --solver ipopt|riccati, --linear-solver ldl|mumps, --tol X, --max-iter N,\n"
       "      --substeps N, --time-limit S,\n"
       "      --ipopt-options FILE   solver settings, as for run\n"
       "      --json FILE        also write one JSON record per case: design, scenario, N, steps,\n"
       "                         repeat, solver, linear_solver, median_ms, mean_ms, p95_ms, p99_ms,\n"
       "                         max_ms, mean_iterations, failures, deadline_misses\n",
       benchVerb},
      {"sweep",
       "sweep (--scenario NAME | --preset NAME) --param NAME=SPEC [--param NAME=SPEC] [--design NAME|compare] "
       "[--metric M] [--csv FILE] [--png FILE] [--json]",
       "a parameter study: one or two settings swept over a grid of closed loops, one row per grid point",
       std::string("      --scenario NAME    catalogue name or scenario file\n"
                   "      --preset NAME      a study that answers one of the paper's questions:\n"
                   "                         stall-map, feasible-horizon, remove-the-stall, robustness\n"
                   "                         (--param, --design and the rest override it)\n"
                   "      --param NAME=SPEC  a swept setting, once per axis (x, then y). SPEC is\n"
                   "                         LO:HI:COUNT (evenly spaced), log:LO:HI:COUNT or V1,V2,...\n"
                   "                         NAME: q11 q22 q33 r11 r22 alpha beta N dt theta_r x_r y_r\n"
                   "                         start_x start_y start_theta v_min v_max omega_min omega_max\n"
                   "                         noise (sigma, m and rad; 0 off) delay (0 or 1) accel (m/s^2)\n"
                   "      --design NAME      equality, region or none (default: the scenario's);\n"
                   "                         compare: both stabilizing designs in every cell\n"
                   "      --keep-admissible  move alpha and beta of each cell into (17a), (17b)\n"
                   "      --N N, --dt S, --duration S   override the scenario\n"
                   "      --metric M         the map's metric (default e_mm): e_mm xe_mm ye_mm abs_ye_mm\n"
                   "                         theta_e gamma failures iterations at_rest margin_17a\n"
                   "                         margin_17b c_median_ms c_p99_ms deadline_misses\n"
                   "      --show DESIGN      compare: the design the map shows (default equality)\n"
                   "      --csv FILE         the table (default: stdout unless --json), one row per\n"
                   "                         grid point and design, finished cells only\n"
                   "      --png FILE         the heat map with a colour bar and the (17) boundary\n"
                   "      --json             print the study as JSON\n"
                   "      --threads N        worker threads (default 0: every core); the numbers do\n"
                   "                         not depend on it\n"
                   "      --speedup          run the study on one thread, then on --threads, and\n"
                   "                         report both wall times and their ratio\n"
                   "      --solver ipopt|riccati, --linear-solver ldl|mumps, --tol X, --max-iter N,\n"
                   "      --substeps N, --ipopt-options FILE   as for run\n"
                   "      --time-limit S     wall-clock limit per solve (default: none, so that the\n"
                   "                         numbers do not depend on the machine's load)\n"
                   "      --quiet            no progress lines on stderr\n"
                   "      Ctrl-C stops the study and writes the cells finished so far (exit 130).\n") +
           kSimulatorHelp,
       sweepVerb},
  };
  return list;
}

}  // namespace wmr::cli
