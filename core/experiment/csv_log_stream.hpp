#pragma once
// A run's CSV log written as the run goes (docs/log-format.md), so that nothing is lost when
// the program is interrupted, killed or crashes, and memory stays flat however long the run:
//  - the file is created, or an existing one replaced, at the lane's first record and never
//    before (a run refused or unable to connect leaves an existing file as it was);
//  - its leading metadata says "interrupted: unfinished ..." until the lane ends, when the
//    real outcome is appended as trailing metadata lines, which a reader takes over the
//    leading ones;
//  - rows are flushed at least once a second and when the lane ends, so a kill -9 leaves
//    every step up to the last second (the app opens it as a truncated run).
#include <chrono>
#include <fstream>
#include <functional>
#include <string>

#include "core/experiment/csv_log.hpp"
#include "core/experiment/run_observer.hpp"

namespace wmr {

class CsvLogStream final : public RunObserver {
 public:
  // The lane's metadata for an outcome (runMetadata of the lane's RunDescription).
  using Metadata = std::function<CsvMetadata(const RunOutcome&)>;
  CsvLogStream(int lane, std::string path, Metadata metadata);

  void onStep(int lane, const StepRecord& r) override;
  void onRunFinished(int lane, const RunOutcome& outcome) override;

  bool started() const { return started_; }
  const std::string& path() const { return path_; }
  // Empty while every write reached the file; else what failed (a full disk, say). The
  // run goes on (a robot must not stop for its log); the caller reports it at the end.
  const std::string& error() const { return error_; }

  // The outcome that the leading metadata states until the lane ends.
  static RunOutcome unfinished();

 private:
  void fail(const std::string& what);
  void flushIfDue(bool now);

  int lane_;
  std::string path_;
  Metadata metadata_;
  std::ofstream out_;
  bool started_ = false, ended_ = false;
  std::string error_;
  std::chrono::steady_clock::time_point lastFlush_;
};

// Whether `path` can take a log, without opening it (a FIFO would block, a file would be
// truncated): an existing regular file, FIFO or device that may be written, or a new name
// in a directory that may be written. Throws std::runtime_error saying why not. (A FIFO
// that nobody reads fails at the first record, without blocking.)
void checkLogPath(const std::string& path);

}  // namespace wmr
