// bench-logs: how long core's reader takes to read a large run log (docs/performance.md):
// a log of --rows rows (default 10^6) with plans of --plan states (default 0: the plan cells
// empty), written once into a temporary file, then read --repeat times; one BENCH line with
// the median and the spread. A benchmark, not a test: a time depends on the machine.
// Usage: bench-logs [--rows N] [--plan P] [--repeat R] [--keep FILE]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/experiment/csv_log.hpp"
#include "tests/synthetic_log.hpp"

using namespace wmr;


int main(int argc, char** argv) {
  CLI::App app{"bench-logs: the time to read a large run log"};
  int rows = 1000000, plan = 0, repeat = 5;
  std::string keep;
  app.add_option("--rows", rows, "rows of the log (default 10^6)");
  app.add_option("--plan", plan, "states per plan cell (default 0: empty plan cells)");
  app.add_option("--repeat", repeat, "readings, of which the median is reported (default 5)");
  app.add_option("--keep", keep, "write the log to FILE and keep it (default: a temporary file)");
  CLI11_PARSE(app, argc, argv);
  namespace fs = std::filesystem;
  const std::string path = keep.empty() ? (fs::temp_directory_path() / "bench-logs.csv").string() : keep;
  writeCsvLog(path, testing::syntheticRun(rows, plan));
  const auto bytes = fs::file_size(path);
  std::vector<double> seconds;
  std::size_t read = 0;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    read = readCsvLog(path).records.size();
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  if (keep.empty()) fs::remove(path);
  std::sort(seconds.begin(), seconds.end());
  std::printf("BENCH read-log rows=%zu plan=%d bytes=%llu repeat=%d median_s=%.3f min_s=%.3f max_s=%.3f\n", read,
              plan, static_cast<unsigned long long>(bytes), repeat, seconds[seconds.size() / 2], seconds.front(),
              seconds.back());
  return read == std::size_t(rows) ? 0 : 1;
}
