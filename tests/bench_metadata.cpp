// bench-metadata: how long readCsvLog takes for a log of n metadata lines (n = 10^4, 10^5,
// 4*10^5 by default), and, for comparison, the former CsvMetadata::set (a search of every
// entry before it, per line) on the same keys up to 10^5. A benchmark, not a test: it
// prints, it asserts nothing. Usage: bench-metadata [n ...]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/experiment/csv_log.hpp"

using namespace wmr;

namespace {

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string logOf(int n) {
  std::string text;
  for (int i = 0; i < n; ++i) text += "# key." + std::to_string(i) + ": " + std::to_string(i) + "\n";
  std::ostringstream rows;
  std::vector<StepRecord> one(1);
  one[0].solve.status = SolveStatus::Solved;  // a solved step has its cost and (18) flag
  one[0].solve.cost = 1.0;
  one[0].solve.terminalRegion = RegionMembership{};
  one[0].solve.predictedErrors.push_back(ErrorState::Zero());
  writeCsvLog(rows, one);
  return text + rows.str();
}

// What CsvMetadata::set did before: the whole vector searched for every key.
double formerSet(int n) {
  std::vector<std::pair<std::string, std::string>> entries;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    const std::string key = "key." + std::to_string(i);
    bool found = false;
    for (auto& [k, v] : entries)
      if (k == key) v = std::to_string(i), found = true;
    if (!found) entries.emplace_back(key, std::to_string(i));
  }
  return seconds(t0);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {10000, 100000, 400000};
  std::printf("%10s %14s %18s\n", "lines", "readCsvLog s", "former set() s");
  for (int n : sizes) {
    const std::string text = logOf(n);
    std::istringstream in(text);
    const auto t0 = std::chrono::steady_clock::now();
    const CsvLog log = readCsvLog(in, "bench.csv");
    const double read = seconds(t0);
    if (int(log.metadata.entries.size()) != n) return 1;
    if (n <= 100000) std::printf("%10d %14.3f %18.3f\n", n, read, formerSet(n));
    else std::printf("%10d %14.3f %18s\n", n, read, "(not run)");
  }
  return 0;
}
