#pragma once
// One CSV log per run: leading "# key: value" comment lines with the run's metadata
// (docs/log-format.md), a header row, SI units, one row per step. pandas reads it with
// read_csv(comment='#'); spreadsheets and PlotJuggler skip or show the comment lines and
// take `t` as the time column. readCsvLog() reads every log this file writes, and logs
// without metadata or without the plan columns (older ones), back into StepRecords.
#include <cstdint>
#include <functional>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/experiment/step_record.hpp"

namespace wmr {

// The header's column names, in order.
const std::vector<std::string>& csvColumns();

// Ordered key/value pairs; keys are words with dots ("solver.tolerance"), values one line.
// find() and set() take constant time (an index of the keys beside the entries), so that a
// log of many metadata lines loads in linear time; write through set(), read entries freely.
struct CsvMetadata {
  using Entries = std::vector<std::pair<std::string, std::string>>;
  CsvMetadata() = default;
  CsvMetadata(Entries e);  // NOLINT: implicit, as when CsvMetadata was an aggregate

  Entries entries;
  const std::string* find(const std::string& key) const;
  void set(const std::string& key, std::string value);  // replaces, or appends
  bool operator==(const CsvMetadata& o) const { return entries == o.entries; }

 private:
  // key -> its position in entries (the first, as the key's value is the first's), checked
  // at every use; entries appended or erased directly make set() index them again and
  // find() search them.
  std::unordered_map<std::string, std::size_t> index_;
  const std::pair<std::string, std::string>* indexed(const std::string& key) const;
};

// A time as the `t` column writes it: k dt without the product's float noise (0.9, not
// 0.8999999999999999).
std::string timeText(double t);

void writeCsvLog(std::ostream& os, const std::vector<StepRecord>& records,
                 const CsvMetadata& meta = {});
// Its two parts, for a log written as the run goes (CsvLogStream): the metadata and the
// column header, then one row per record.
void writeCsvHeader(std::ostream& os, const CsvMetadata& meta);
// One "# key: value" line, a newline in either made a space (a trailer's, CsvLogStream).
void writeCsvMetadataLine(std::ostream& os, const std::string& key, const std::string& value);
void writeCsvRow(std::ostream& os, const StepRecord& r);
// Throws std::runtime_error naming the path when it cannot be written.
void writeCsvLog(const std::string& path, const std::vector<StepRecord>& records,
                 const CsvMetadata& meta = {});

// A log that cannot be read: the file, the 1-based line (0: the file as a whole) and why.
struct CsvLogError : std::runtime_error {
  CsvLogError(std::string file, int line, std::string reason)
      : std::runtime_error((file.empty() ? std::string() : file + ":") +
                           (line > 0 ? std::to_string(line) + ": " : std::string(file.empty() ? "" : " ")) +
                           reason),
        file(std::move(file)),
        line(line),
        reason(std::move(reason)) {}
  std::string file;
  int line;
  std::string reason;
};

struct CsvLog {
  CsvMetadata metadata;
  // What a row holds: k (the row's index), t, x, ref, xe, u, cost, iterations, solveMs,
  // status, fallback, constraintViolation, the predicted terminal error (as the one entry
  // of predictedErrors), terminalRegion (recomputed from it, matching the logged flag) and,
  // when the plan columns are present, predictedStates. A failed step (StepResult::failed)
  // has none of cost, terminal error, membership and plan, whatever its cells hold.
  std::vector<StepRecord> records;
  // A log whose last line has no newline was cut off mid-row (a run killed while writing):
  // `records` are its complete rows and this is the 1-based line of the cut one; 0 for a
  // whole log. A malformed row elsewhere is an error, not a truncation.
  int truncatedLine = 0;
};

// What a reader of a large log hears now and then: the bytes read and the file's size (0
// when the stream cannot say). Returning false cancels the reading (CsvLogCancelled).
using CsvProgress = std::function<bool(std::uint64_t bytesRead, std::uint64_t bytesTotal)>;

struct CsvLogCancelled : std::runtime_error {
  explicit CsvLogCancelled(const std::string& file)
      : std::runtime_error((file.empty() ? std::string("the log") : file) + ": reading cancelled") {}
};

// Throws CsvLogError, or CsvLogCancelled when `progress` returned false; `file` names the
// source in messages.
CsvLog readCsvLog(std::istream& in, const std::string& file = {}, const CsvProgress& progress = {});
CsvLog readCsvLog(const std::string& path, const CsvProgress& progress = {});

// "truncated: the log ends inside line 97 ..." for a cut-off log; empty for a whole one.
std::string truncationNote(const CsvLog& log);

}  // namespace wmr
