#include "core/util/json_io.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unordered_set>
#include <vector>

namespace wmr::json {

namespace {

constexpr std::size_t kMaxDepth = 64;

// nlohmann accepts a repeated member silently (the last one wins). The parser's callback
// sees every member name first: the JSON path kept here names a repeated one, and the same
// walk bounds the nesting depth.
class StrictWalk {
 public:
  bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, Document& parsed) {
    using E = nlohmann::json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start:
        if (frames_.size() >= kMaxDepth)
          throw ParseError(path(), "nested deeper than " + std::to_string(kMaxDepth) + " levels");
        frames_.push_back({event == E::array_start, 0, {}, {}});
        break;
      case E::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) throw ParseError(path(), "duplicate member \"" + f.key + "\"");
        break;
      }
      case E::object_end:
      case E::array_end:
        frames_.pop_back();
        valueDone();
        break;
      case E::value:
        valueDone();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool array;
    std::size_t index;  // of the element being read, in an array
    std::string key;    // of the member being read, in an object
    std::unordered_set<std::string> keys;
  };
  void valueDone() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.array) p += "[" + std::to_string(f.index) + "]";
      else if (!f.key.empty()) p += (p.empty() ? "" : ".") + f.key;
    }
    return p;
  }
  std::vector<Frame> frames_;
};

bool printable(const std::string& s) {
  for (const char c : s)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x80) return false;
  return true;
}

// A number written with a leading zero ("0030") reaches nlohmann's parser as two numbers;
// say what the writer did.
bool leadingZeroAt(const std::string& text, std::size_t byte) {
  std::size_t end = std::min(byte, text.size());
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(text[begin - 1]))) --begin;
  while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
  if (end - begin < 2 || text[begin] != '0') return false;
  return begin == 0 || !(text[begin - 1] == '.' || text[begin - 1] == 'e' || text[begin - 1] == 'E' ||
                         text[begin - 1] == '+' || (text[begin - 1] == '-' && begin >= 2 &&
                                                    (text[begin - 2] == 'e' || text[begin - 2] == 'E')));
}

// nlohmann's message without its exception tag, in the project's words where they differ.
std::string reason(const nlohmann::json::parse_error& e, const std::string& text) {
  std::string what = e.what();
  const std::string at = "parse error at ";
  if (auto p = what.find(at); p != std::string::npos) what = what.substr(p + at.size());
  if (auto p = what.find("; last read: "); p != std::string::npos && !printable(what.substr(p)))
    what = what.substr(0, p);  // the bytes themselves would be as broken as the text
  if (auto p = what.find("ill-formed UTF-8 byte"); p != std::string::npos)
    what.replace(p, 21, "invalid UTF-8");
  if (e.byte >= 1 && leadingZeroAt(text, e.byte - 1))
    what += " (a leading zero: JSON numbers do not start with 0 unless they are 0)";
  return what;
}

void writeNumber(std::ostringstream& os, double d) {
  if (!std::isfinite(d)) {
    os << "null";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, d);  // shortest exact: 1 for 1.0
  os.write(buf, r.ptr - buf);
}

void writeValue(std::ostringstream& os, const Ordered& v, int level) {
  const auto newline = [&](int lvl) { os << '\n' << std::string(static_cast<std::size_t>(2 * lvl), ' '); };
  if (v.is_number_float()) {
    writeNumber(os, v.get<double>());
  } else if (v.is_array()) {
    bool flat = true;  // short arrays of numbers stay on one line: [1, 1, 0.2]
    for (const auto& e : v) flat = flat && e.is_primitive() && !e.is_null();
    os << '[';
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) os << (flat ? ", " : ",");
      if (!flat) newline(level + 1);
      writeValue(os, v[i], level + 1);
    }
    if (!flat && !v.empty()) newline(level);
    os << ']';
  } else if (v.is_object()) {
    os << '{';
    bool first = true;
    for (const auto& [key, member] : v.items()) {
      if (!first) os << ',';
      first = false;
      newline(level + 1);
      os << Ordered(key).dump(-1, ' ', false, Ordered::error_handler_t::replace) << ": ";
      writeValue(os, member, level + 1);
    }
    if (!v.empty()) newline(level);
    os << '}';
  } else {
    // Strings (escaped by nlohmann, UTF-8 kept), integers, booleans, null.
    os << v.dump(-1, ' ', false, Ordered::error_handler_t::replace);
  }
}

}  // namespace

Document parse(const std::string& text) {
  // nlohmann's lexer takes a NUL byte for the end of the input and accepts the text up to
  // it, whatever follows; JSON text never holds one (inside a string it is \u0000).
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    const auto lineStart = text.rfind('\n', nul);
    const std::size_t line = 1 + std::size_t(std::count(text.begin(), text.begin() + long(nul), '\n'));
    const std::size_t column = nul - (lineStart == std::string::npos ? 0 : lineStart + 1) + 1;
    throw ParseError("", "line " + std::to_string(line) + ", column " + std::to_string(column) +
                             ": a NUL byte, which JSON text cannot hold (inside a string write \\u0000)");
  }
  try {
    return Document::parse(text, StrictWalk());
  } catch (const nlohmann::json::parse_error& e) {
    throw ParseError("", reason(e, text));
  } catch (const nlohmann::json::out_of_range& e) {
    // 1e999: beyond double; nlohmann names the number.
    std::string what = e.what();
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    throw ParseError("", what + " (beyond the range of a double)");
  }
}

std::string write(const Ordered& v) {
  std::ostringstream os;
  writeValue(os, v, 0);
  return os.str();
}

}  // namespace wmr::json
