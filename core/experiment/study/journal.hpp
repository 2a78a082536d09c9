#pragma once
// A study's journal: every finished point appended as one line the moment it finishes, so
// that a crash, a kill or a lost node loses only the points that were running. `--resume`
// reads it back and runs the other points only; the outputs are made from the same lines
// either way (point_pool.hpp), so a resumed study's outputs equal an uninterrupted one's.
//
// Layout (text): a first line "# wmr-nmpc journal v1 <fingerprint>", then one line per point,
// "<index> <payload>". The fingerprint is what defines the study's points (its scenario,
// solver, simulator, axes or starts), so that a journal is never resumed into another study;
// a last line without its newline (the process died while writing it) is ignored.
#include <chrono>
#include <cstdio>
#include <map>
#include <string>

namespace wmr::study {

class Journal {
 public:
  // `resume` false: a new journal, replacing any file at `path`. true: the points done so far
  // are read from `path` (none when there is no such file) and new ones are appended. Throws
  // StudyError when the file is another study's or not a journal, std::runtime_error when it
  // cannot be read or written.
  Journal(std::string path, std::string fingerprint, bool resume);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  const std::string& path() const { return path_; }
  // The points read back on a resume, by index.
  const std::map<int, std::string>& done() const { return done_; }
  // Written and handed to the kernel before it returns (a SIGKILL after it loses nothing).
  void append(int index, const std::string& payload);

 private:
  std::string path_;
  std::map<int, std::string> done_;
  std::FILE* file_ = nullptr;
  std::chrono::steady_clock::time_point synced_{};
};

// A fingerprint of arbitrary text: FNV-1a 64 in hex, for a journal's first line.
std::string fingerprintOf(const std::string& text);

}  // namespace wmr::study
