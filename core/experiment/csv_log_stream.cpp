#include "core/experiment/csv_log_stream.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace wmr {

RunOutcome CsvLogStream::unfinished() {
  RunOutcome o;
  o.end = RunEnd::Interrupted;
  o.message = "unfinished: the log ends where its program stopped writing";
  return o;
}

CsvLogStream::CsvLogStream(int lane, std::string path, Metadata metadata)
    : lane_(lane), path_(std::move(path)), metadata_(std::move(metadata)) {}

void CsvLogStream::fail(const std::string& what) {
  if (error_.empty()) error_ = what + " " + path_;
}

void CsvLogStream::flushIfDue(bool now) {
  const auto t = std::chrono::steady_clock::now();
  if (!now && t - lastFlush_ < std::chrono::seconds(1)) return;
  out_.flush();
  lastFlush_ = t;
  if (!out_) fail("error while writing");
}

void CsvLogStream::onStep(int lane, const StepRecord& r) {
  if (lane != lane_ || ended_ || !error_.empty()) return;
  if (!started_) {
    started_ = true;
    struct stat st {};
    if (::stat(path_.c_str(), &st) == 0 && S_ISFIFO(st.st_mode)) {
      // A FIFO is opened without blocking: with no reader that fails at once (ENXIO)
      // where a plain open would hang the run at its first record. The stream opens the
      // same pipe through the descriptor, which stays open until it has, so that the
      // reader never sees an end between the two.
      const int fd = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK);
      if (fd < 0) return fail("a FIFO that nobody reads:");
      out_.open("/proc/self/fd/" + std::to_string(fd), std::ios::out);
      ::close(fd);
    } else {
      out_.open(path_, std::ios::out | std::ios::trunc);
    }
    if (!out_) return fail("cannot write");
    // The end of the run is not known yet: its steps, final state and velocity are left to
    // the trailer, or, if the program never writes one, to the rows the reader finds.
    CsvMetadata head = metadata_(unfinished());
    std::erase_if(head.entries, [](const auto& e) {
      return e.first.rfind("outcome.", 0) == 0 && e.first != "outcome.end" && e.first != "outcome.message" &&
             e.first != "outcome.real_time_plant";
    });
    writeCsvHeader(out_, head);
    lastFlush_ = std::chrono::steady_clock::now();
  }
  writeCsvRow(out_, r);
  flushIfDue(false);
}

void CsvLogStream::onRunFinished(int lane, const RunOutcome& outcome) {
  if (lane != lane_ || ended_) return;
  ended_ = true;
  if (!started_ || !error_.empty()) return;  // no step: nothing written, nothing replaced
  // The outcome's lines again, after the rows: a reader takes the last value of a key.
  for (const auto& [k, v] : metadata_(outcome).entries)
    if (k.rfind("outcome", 0) == 0) writeCsvMetadataLine(out_, k, v);
  flushIfDue(true);
  out_.close();
  if (!out_) fail("error while closing");
}

void checkLogPath(const std::string& path) {
  namespace fs = std::filesystem;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw std::runtime_error(path + " is a directory");
    if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode) && !S_ISCHR(st.st_mode))
      throw std::runtime_error(path + " is not a regular file, a pipe or a device");
    if (::access(path.c_str(), W_OK) != 0) throw std::runtime_error("cannot write " + path);
    return;
  }
  const fs::path parent = fs::path(path).parent_path();
  const std::string dir = parent.empty() ? std::string(".") : parent.string();
  if (::access(dir.c_str(), W_OK) != 0) throw std::runtime_error("cannot write " + path);
}

}  // namespace wmr
