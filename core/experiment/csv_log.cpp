#include "core/experiment/csv_log.hpp"

#include "core/scenario/limits.hpp"
#include "core/util/regular_file.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <cstring>
#include <sstream>
#include <string_view>

namespace wmr {

const std::vector<std::string>& csvColumns() {
  static const std::vector<std::string> cols = {
      "t",        "x",         "y",          "theta",      "x_r",        "y_r",
      "theta_r",  "v_r",       "omega_r",    "x_e",        "y_e",        "theta_e",
      "v",        "omega",     "cost",       "iterations", "solve_ms",   "status",
      "fallback", "violation", "x_eT",       "y_eT",       "theta_eT",   "terminal_in_region",
      // The predicted horizon of the step, N + 1 states, space-separated in one cell each,
      // so that a loaded run shows what the controller planned at every step.
      "plan_x",   "plan_y",    "plan_theta",
      // The link's timing (docs/robot.md): the pose's age and the plant's estimated
      // measurement period, s; 0 on the simulator. Newer still: logs without them load.
      "pose_age", "sample_period"};
  return cols;
}

CsvMetadata::CsvMetadata(Entries e) : entries(std::move(e)) {
  for (std::size_t i = 0; i < entries.size(); ++i) index_.try_emplace(entries[i].first, i);
}

const std::pair<std::string, std::string>* CsvMetadata::indexed(const std::string& key) const {
  const auto it = index_.find(key);
  if (it == index_.end() || it->second >= entries.size() || entries[it->second].first != key) return nullptr;
  return &entries[it->second];
}

const std::string* CsvMetadata::find(const std::string& key) const {
  if (const auto* e = indexed(key)) return &e->second;
  if (index_.size() == entries.size()) return nullptr;  // the index covers every entry
  for (const auto& [k, v] : entries)
    if (k == key) return &v;
  return nullptr;
}

void CsvMetadata::set(const std::string& key, std::string value) {
  if (index_.size() != entries.size()) {  // entries were edited directly: index them again
    index_.clear();
    for (std::size_t i = 0; i < entries.size(); ++i) index_.try_emplace(entries[i].first, i);
  }
  if (const auto* e = indexed(key)) {
    entries[std::size_t(e - entries.data())].second = std::move(value);
    return;
  }
  index_[key] = entries.size();
  entries.emplace_back(key, std::move(value));
}

// t = k dt carries the float noise of the product (2999 x 0.2 = 599.8000000000001): the
// shortest decimal within 1e-12 s of t, which reads back as t to that, and to the bit when
// t has no shorter form.
std::string timeText(double t) {
  char buf[48];
  for (int decimals = 0; decimals <= 12 && std::abs(t) < 1e15; ++decimals) {
    const auto r = std::to_chars(buf, buf + sizeof buf, t, std::chars_format::fixed, decimals);
    double back = 0.0;
    std::from_chars(buf, r.ptr, back);
    if (std::abs(back - t) <= 1e-12) return std::string(buf, r.ptr);
  }
  const auto r = std::to_chars(buf, buf + sizeof buf, t);
  return std::string(buf, r.ptr);
}

namespace {

void num(std::ostream& os, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  os.write(buf, r.ptr - buf);
}

void timeCell(std::ostream& os, double t) { os << timeText(t); }

const char* fallbackName(StepResult::Fallback f) {
  switch (f) {
    case StepResult::Fallback::None: return "none";
    case StepResult::Fallback::PreviousPlan: return "previous-plan";
    case StepResult::Fallback::Stop: return "stop";
  }
  return "none";
}

// One line per value: a newline in a value would end the comment.
std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

void writeCsvMetadataLine(std::ostream& os, const std::string& key, const std::string& value) {
  os << "# " << oneLine(key) << ": " << oneLine(value) << "\n";
}

void writeCsvHeader(std::ostream& os, const CsvMetadata& meta) {
  for (const auto& [k, v] : meta.entries) writeCsvMetadataLine(os, k, v);
  const auto& cols = csvColumns();
  for (std::size_t i = 0; i < cols.size(); ++i) os << (i ? "," : "") << cols[i];
  os << "\n";
}

void writeCsvLog(std::ostream& os, const std::vector<StepRecord>& records, const CsvMetadata& meta) {
  writeCsvHeader(os, meta);
  for (const StepRecord& r : records) writeCsvRow(os, r);
}

void writeCsvRow(std::ostream& os, const StepRecord& r) {
  const StepResult& s = r.solve;
  timeCell(os, r.t);
  for (double v : {r.x(0), r.x(1), r.x(2), r.ref.x, r.ref.y, r.ref.theta, r.ref.v,
                   r.ref.omega, r.xe(0), r.xe(1), r.xe(2), r.u(0), r.u(1)}) {
    os << ",";
    num(os, v);
  }
  // A failed step has no cost and no terminal state: empty cells (docs/log-format.md).
  os << ",";
  if (!s.failed() && s.cost) num(os, *s.cost);
  os << "," << s.iterations << ",";
  num(os, s.solveMs);
  // Status words contain spaces but no commas: no quoting needed.
  os << "," << toString(s.status) << "," << fallbackName(s.fallback) << ",";
  num(os, s.constraintViolation);
  const bool terminal = !s.failed() && !s.predictedErrors.empty();
  for (int i = 0; i < 3; ++i) {
    os << ",";
    if (terminal) num(os, s.predictedErrors.back()(i));
  }
  os << ",";
  if (terminal && s.terminalRegion) os << (s.terminalRegion->insideClosed() ? 1 : 0);
  const std::size_t planned = s.failed() ? 0 : s.predictedStates.size();
  for (int c = 0; c < 3; ++c) {
    os << ",";
    for (std::size_t j = 0; j < planned; ++j) {
      if (j) os << " ";
      num(os, s.predictedStates[j](c));
    }
  }
  os << ",";
  num(os, r.poseAge);
  os << ",";
  num(os, r.period);
  os << "\n";
}

void writeCsvLog(const std::string& path, const std::vector<StepRecord>& records,
                 const CsvMetadata& meta) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  writeCsvLog(out, records, meta);
  out.flush();  // the last buffer too: a full disk must not pass unseen
  if (!out) throw std::runtime_error("error while writing " + path);
}

namespace {

// The cells of a line, as views into it: a row is split once and read in place.
void split(std::string_view line, char sep, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t from = 0;
  while (true) {
    const auto at = line.find(sep, from);
    out.push_back(line.substr(from, at == std::string_view::npos ? std::string_view::npos : at - from));
    if (at == std::string_view::npos) return;
    from = at + 1;
  }
}

// The lines of a stream, read in blocks (a character at a time, a million rows took
// seconds), with the bytes read so far for progress. A bound on a line's length: a file
// without newlines (or /dev/zero) is no run log, and must not fill the memory first.
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& file) : in_(in), file_(file), buf_(kBlock) {}

  // The next line without its "\n" (and "\r"); false at the end. `ended` tells whether a
  // newline closed it: every row the writer writes ends with one.
  bool next(std::string& line, bool& ended, int lineNo) {
    line.clear();
    ended = false;
    bool any = false;
    while (true) {
      if (at_ == size_ && !fill()) break;
      any = true;
      const char* begin = buf_.data() + at_;
      const char* nl = static_cast<const char*>(std::memchr(begin, '\n', size_ - at_));
      const std::size_t n = nl ? std::size_t(nl - begin) : size_ - at_;
      if (std::memchr(begin, '\0', n)) throw CsvLogError(file_, lineNo, "binary data: this is not a run log");
      line.append(begin, n);
      at_ += n + (nl ? 1 : 0);
      if (line.size() > kMaxLine) throw CsvLogError(file_, lineNo, "a line longer than 64 MiB: this is not a run log");
      if (nl) {
        ended = true;
        break;
      }
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return any;
  }
  std::uint64_t consumed() const { return consumed_ - (size_ - at_); }

 private:
  static constexpr std::size_t kBlock = std::size_t(1) << 20;
  static constexpr std::size_t kMaxLine = std::size_t(64) << 20;  // a plan of N = 2000 is ~0.2 MB
  bool fill() {
    in_.read(buf_.data(), std::streamsize(buf_.size()));
    size_ = std::size_t(in_.gcount());
    at_ = 0;
    consumed_ += size_;
    return size_ > 0;
  }
  std::istream& in_;
  const std::string& file_;
  std::vector<char> buf_;
  std::size_t at_ = 0, size_ = 0;
  std::uint64_t consumed_ = 0;
};

std::string_view trim(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

using ColumnIndex = std::map<std::string, int, std::less<>>;

std::string quoted(std::string_view v) {
  std::string q(1, '"');
  q.append(v);
  q.push_back('"');
  return q;
}

// A column's cell by its name, the name looked up in the header once per log: the row
// readers name columns by string literals, whose addresses stand for them after that.
class Columns {
 public:
  explicit Columns(const ColumnIndex& index) : index_(index) {}
  int operator()(const char* name) const {
    for (const auto& [n, i] : seen_)
      if (n == name) return i;
    const int i = index_.find(std::string_view(name))->second;
    seen_.emplace_back(name, i);
    return i;
  }

 private:
  const ColumnIndex& index_;
  mutable std::vector<std::pair<const char*, int>> seen_;
};

struct RowReader {
  const std::string& file;
  int line;
  const std::vector<std::string_view>& cells;
  const Columns& index;

  [[noreturn]] void fail(const std::string& column, const std::string& why) const {
    throw CsvLogError(file, line, "column " + column + ": " + why);
  }
  std::string_view cell(const char* column) const { return cells[std::size_t(index(column))]; }
  double number(const char* column) const {
    const std::string_view c = trim(cell(column));
    double v = 0.0;
    const auto r = std::from_chars(c.data(), c.data() + c.size(), v);
    if (c.empty() || r.ec != std::errc() || r.ptr != c.data() + c.size())
      fail(column, quoted(c) + " is not a number");
    if (!std::isfinite(v)) fail(column, quoted(c) + " is not a finite number");
    return v;
  }
  std::vector<double> list(const char* column) const {
    std::vector<double> out;
    const std::string_view c = cell(column);
    const char* p = c.data();
    const char* const end = p + c.size();
    while (true) {
      while (p != end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
      if (p == end) return out;
      const char* word = p;
      while (p != end && *p != ' ' && *p != '\t' && *p != '\r') ++p;
      double v = 0.0;
      const auto r = std::from_chars(word, p, v);
      if (r.ec != std::errc() || r.ptr != p || !std::isfinite(v))
        fail(column, quoted(std::string_view(word, std::size_t(p - word))) + " is not a finite number");
      out.push_back(v);
    }
  }
};

SolveStatus parseStatus(const RowReader& r) {
  const std::string_view s = trim(r.cell("status"));
  for (SolveStatus st : {SolveStatus::Solved, SolveStatus::SolvedAcceptable, SolveStatus::Infeasible,
                         SolveStatus::IterationLimit, SolveStatus::TimeLimit,
                         SolveStatus::NumericalError, SolveStatus::InvalidProblem})
    if (s == toString(st)) return st;
  r.fail("status", "unknown solver status " + quoted(s));
}

StepResult::Fallback parseFallback(const RowReader& r) {
  const std::string_view s = trim(r.cell("fallback"));
  for (auto f : {StepResult::Fallback::None, StepResult::Fallback::PreviousPlan, StepResult::Fallback::Stop})
    if (s == fallbackName(f)) return f;
  r.fail("fallback", "unknown fallback " + quoted(s) + " (none, previous-plan or stop)");
}

}  // namespace

CsvLog readCsvLog(std::istream& in, const std::string& file, const CsvProgress& progress) {
  CsvLog log;
  std::uint64_t total = 0;
  if (progress) {
    const auto here = in.tellg();
    if (here != std::istream::pos_type(-1) && in.seekg(0, std::ios::end)) {
      total = std::uint64_t(in.tellg() - here);
      in.seekg(here);
    }
    in.clear();
  }
  LineReader lines(in, file);
  std::string line;
  bool ended = false;
  int lineNo = 0;
  std::vector<std::string> header;
  std::vector<std::string_view> cells;
  // Metadata: the comment lines before the header.
  while (lines.next(line, ended, lineNo + 1)) {
    ++lineNo;
    if (trim(line).empty()) continue;
    if (line[0] != '#') {
      split(line, ',', cells);
      for (const std::string_view h : cells) header.emplace_back(trim(h));
      break;
    }
    const std::string_view body = std::string_view(line).substr(1);
    const auto colon = body.find(':');
    if (colon == std::string::npos)
      throw CsvLogError(file, lineNo, "a metadata line reads \"# key: value\"");
    const std::string key(trim(body.substr(0, colon)));
    if (key.empty()) throw CsvLogError(file, lineNo, "a metadata line without a key");
    log.metadata.set(key, std::string(trim(body.substr(colon + 1))));
  }
  if (header.empty()) throw CsvLogError(file, 0, "no header row: this is not a run log (empty file?)");
  ColumnIndex index;
  for (std::size_t i = 0; i < header.size(); ++i) index.emplace(header[i], int(i));
  const auto& cols = csvColumns();
  // The plan columns are the newest; a log without them loads without the horizon.
  const bool hasPlan = index.count("plan_x") && index.count("plan_y") && index.count("plan_theta");
  const bool hasTiming = index.count("pose_age") && index.count("sample_period");
  for (const std::string& c : cols) {
    if (c.rfind("plan_", 0) == 0 || c == "pose_age" || c == "sample_period") continue;
    if (!index.count(c))
      throw CsvLogError(file, lineNo, "the header has no column \"" + c + "\": this is not a run log of WMR-NMPC Lab");
  }
  const Columns columns(index);
  std::uint64_t fileBytes = total;
  if (!progress) {
    const auto here = in.tellg();
    if (here != std::istream::pos_type(-1) && in.seekg(0, std::ios::end)) {
      fileBytes = std::uint64_t(in.tellg());
      in.seekg(here);
    }
    in.clear();
  }
  constexpr int kRowsPerReport = 2048;
  while (lines.next(line, ended, lineNo + 1)) {
    ++lineNo;
    if (progress && lineNo % kRowsPerReport == 0 && !progress(lines.consumed(), total))
      throw CsvLogCancelled(file);
    // Every row the writer writes ends with a newline: a last line without one was cut off
    // (a run killed while writing), and the rows before it are the log.
    if (!ended) {
      if (!trim(line).empty() && line[0] != '#') log.truncatedLine = lineNo;
      break;
    }
    if (trim(line).empty()) continue;
    if (line[0] == '#') {
      // Trailing metadata: the outcome that a log written as its run went appends at the
      // end (CsvLogStream), over the leading "unfinished" one. Other comments are skipped.
      const std::string body = line.substr(1);
      const auto colon = body.find(':');
      const std::string key = colon == std::string::npos ? std::string() : std::string(trim(body.substr(0, colon)));
      if (!key.empty()) log.metadata.set(key, std::string(trim(body.substr(colon + 1))));
      continue;
    }
    split(line, ',', cells);
    if (cells.size() != header.size())
      throw CsvLogError(file, lineNo, std::to_string(cells.size()) + " cells where the header has " +
                                          std::to_string(header.size()));
    // Rows are of about one length: a long log is not grown (and moved) twenty times over.
    // At most a run's steps (limits.hpp), should the first row be a short one.
    if (log.records.empty() && fileBytes > 0)
      log.records.reserve(std::size_t(std::min<std::uint64_t>(fileBytes / (line.size() + 1) + 16,
                                                              std::uint64_t(limits::kMaxSteps) + 16)));
    const RowReader r{file, lineNo, cells, columns};
    StepRecord rec;
    rec.k = int(log.records.size());
    rec.t = r.number("t");
    rec.x = State(r.number("x"), r.number("y"), r.number("theta"));
    rec.ref.x = r.number("x_r");
    rec.ref.y = r.number("y_r");
    rec.ref.theta = r.number("theta_r");
    rec.ref.v = r.number("v_r");
    rec.ref.omega = r.number("omega_r");
    rec.xe = ErrorState(r.number("x_e"), r.number("y_e"), r.number("theta_e"));
    rec.u = Control(r.number("v"), r.number("omega"));
    StepResult& s = rec.solve;
    s.u = rec.u;
    const double it = r.number("iterations");
    if (it != std::floor(it) || it < 0) r.fail("iterations", "not a whole number >= 0");
    s.iterations = int(it);
    s.solveMs = r.number("solve_ms");
    s.status = parseStatus(r);
    s.fallback = parseFallback(r);
    s.constraintViolation = r.number("violation");
    if (hasTiming) {
      rec.poseAge = r.number("pose_age");
      rec.period = r.number("sample_period");
    }
    // A failed step has no cost, plan or terminal state; older logs wrote the failed
    // iterate's there, which is read as what it is: nothing.
    if (s.failed()) {
      log.records.push_back(std::move(rec));
      continue;
    }
    s.cost = r.number("cost");
    const ErrorState xeT(r.number("x_eT"), r.number("y_eT"), r.number("theta_eT"));
    const std::string_view inside = trim(r.cell("terminal_in_region"));
    if (inside != "0" && inside != "1") r.fail("terminal_in_region", "is " + quoted(inside) + ", not 0 or 1");
    if (hasPlan) {
      const std::vector<double> px = r.list("plan_x"), py = r.list("plan_y"), pt = r.list("plan_theta");
      if (px.size() != py.size() || px.size() != pt.size())
        r.fail("plan_x", "plan_x, plan_y and plan_theta hold " + std::to_string(px.size()) + ", " +
                             std::to_string(py.size()) + " and " + std::to_string(pt.size()) + " values");
      for (std::size_t j = 0; j < px.size(); ++j) s.predictedStates.push_back(State(px[j], py[j], pt[j]));
    }
    s.predictedErrors.push_back(xeT);
    s.terminalRegion = terminalRegionMembership(xeT);
    if (s.terminalRegion->insideClosed() != (inside == "1")) {
      // The log's flag is what the controller decided; keep it.
      s.terminalRegion->xDominates = s.terminalRegion->signClosed = inside == "1";
    }
    log.records.push_back(std::move(rec));
  }
  if (in.bad()) throw CsvLogError(file, lineNo, "read error");
  if (progress) progress(lines.consumed(), total);
  return log;
}

CsvLog readCsvLog(const std::string& path, const CsvProgress& progress) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw CsvLogError(path, 0, "is a folder, not a run log");
  if (const std::string why = notARegularFile(path); !why.empty()) throw CsvLogError(path, 0, why);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CsvLogError(path, 0, "cannot open the file");
  return readCsvLog(in, path, progress);
}

std::string truncationNote(const CsvLog& log) {
  if (log.truncatedLine == 0) return {};
  const std::size_t n = log.records.size();
  return "truncated: the log ends inside line " + std::to_string(log.truncatedLine) +
         " (as when a run is stopped while writing); its " + std::to_string(n) + " complete row" +
         (n == 1 ? "" : "s") + " before it are read, line " + std::to_string(log.truncatedLine) + " is not";
}

}  // namespace wmr
