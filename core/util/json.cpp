#include "core/util/json.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <unordered_set>

namespace wmr::json {

const Value* Value::find(const std::string& key) const {
  if (!isObject()) return nullptr;
  for (const auto& [k, v] : asObject())
    if (k == key) return &v;
  return nullptr;
}

const char* Value::typeName() const {
  if (isNull()) return "null";
  if (isBool()) return "a boolean";
  if (isNumber()) return "a number";
  if (isString()) return "a string";
  if (isArray()) return "an array";
  return "an object";
}

namespace {

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}

  Value document() {
    Value v = value(0);
    skipSpace();
    if (pos_ != s_.size()) fail("unexpected text after the end of the document");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    int line = 1, col = 1;
    for (std::size_t i = 0; i < pos_ && i < s_.size(); ++i) {
      if (s_[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    throw ParseError("JSON syntax error at line " + std::to_string(line) + ", column " +
                         std::to_string(col) + ": " + why,
                     line, col);
  }

  void skipSpace() {
    while (pos_ < s_.size() &&
           (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r'))
      ++pos_;
  }

  char peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }

  void expect(char c) {
    skipSpace();
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++pos_;
  }

  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(pos_, w.size(), w) == 0) {
      pos_ += w.size();
      return true;
    }
    return false;
  }

  Value value(int depth) {
    if (depth > 64) fail("nesting too deep");
    skipSpace();
    const char c = peek();
    if (c == '{') return object(depth);
    if (c == '[') return array(depth);
    if (c == '"') return Value(string());
    if (literal("true")) return Value(true);
    if (literal("false")) return Value(false);
    if (literal("null")) return Value(nullptr);
    if (c == '-' || (c >= '0' && c <= '9')) return Value(number());
    if (c == '\0') fail("unexpected end of the document");
    fail(std::string("unexpected character '") + c + "'");
  }

  Value object(int depth) {
    ++pos_;
    Object o;
    std::unordered_set<std::string> seen;
    skipSpace();
    if (peek() == '}') {
      ++pos_;
      return Value(std::move(o));
    }
    for (;;) {
      skipSpace();
      if (peek() != '"') fail("expected a quoted member name");
      std::string key = string();
      // A set beside the ordered members: one lookup per member, so that parsing stays
      // linear in the number of members (a scan of the members made it quadratic).
      if (!seen.insert(key).second) fail("duplicate member \"" + key + "\"");
      expect(':');
      o.emplace_back(std::move(key), value(depth + 1));
      skipSpace();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() == '}') {
        ++pos_;
        return Value(std::move(o));
      }
      fail("expected ',' or '}' in an object");
    }
  }

  Value array(int depth) {
    ++pos_;
    Array a;
    skipSpace();
    if (peek() == ']') {
      ++pos_;
      return Value(std::move(a));
    }
    for (;;) {
      a.push_back(value(depth + 1));
      skipSpace();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() == ']') {
        ++pos_;
        return Value(std::move(a));
      }
      fail("expected ',' or ']' in an array");
    }
  }

  std::string string() {
    ++pos_;  // opening quote
    std::string out;
    while (pos_ < s_.size()) {
      const char c = s_[pos_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character inside a string");
      if (static_cast<unsigned char>(c) >= 0x80) {
        utf8Sequence(c, out);
        continue;
      }
      if (c != '\\') {
        out.push_back(c);
        continue;
      }
      if (pos_ >= s_.size()) break;
      const char e = s_[pos_++];
      switch (e) {
        case '"': out.push_back('"'); break;
        case '\\': out.push_back('\\'); break;
        case '/': out.push_back('/'); break;
        case 'b': out.push_back('\b'); break;
        case 'f': out.push_back('\f'); break;
        case 'n': out.push_back('\n'); break;
        case 'r': out.push_back('\r'); break;
        case 't': out.push_back('\t'); break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xDC00 && cp <= 0xDFFF) fail("a low surrogate \\u escape without a high one");
          if (cp >= 0xD800 && cp <= 0xDBFF) {  // a surrogate pair: one code point
            if (pos_ + 2 > s_.size() || s_[pos_] != '\\' || s_[pos_ + 1] != 'u')
              fail("a high surrogate \\u escape without a low one");
            pos_ += 2;
            const unsigned low = hex4();
            if (low < 0xDC00 || low > 0xDFFF) fail("a high surrogate \\u escape without a low one");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          }
          appendUtf8(cp, out);
          break;
        }
        default: fail(std::string("unknown escape '\\") + e + "'");
      }
    }
    fail("unterminated string");
  }

  unsigned hex4() {
    if (pos_ + 4 > s_.size()) fail("short \\u escape");
    unsigned cp = 0;
    for (int i = 0; i < 4; ++i) {
      const char h = s_[pos_++];
      cp <<= 4;
      if (h >= '0' && h <= '9') cp |= static_cast<unsigned>(h - '0');
      else if (h >= 'a' && h <= 'f') cp |= static_cast<unsigned>(h - 'a' + 10);
      else if (h >= 'A' && h <= 'F') cp |= static_cast<unsigned>(h - 'A' + 10);
      else fail("bad hex digit in \\u escape");
    }
    return cp;
  }

  static void appendUtf8(unsigned cp, std::string& out) {
    if (cp < 0x80) {
      out.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
      out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
      out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
  }

  // One multi-byte UTF-8 character whose lead byte is `lead`, checked (RFC 3629: no
  // overlong forms, no surrogates, nothing above U+10FFFF) and copied, so that invalid
  // bytes never reach a name that is echoed into JSON output.
  void utf8Sequence(char lead, std::string& out) {
    const auto b0 = static_cast<unsigned char>(lead);
    int more = 0;
    unsigned cp = 0;
    if (b0 >= 0xC2 && b0 <= 0xDF) more = 1, cp = b0 & 0x1F;
    else if (b0 >= 0xE0 && b0 <= 0xEF) more = 2, cp = b0 & 0x0F;
    else if (b0 >= 0xF0 && b0 <= 0xF4) more = 3, cp = b0 & 0x07;
    else fail("invalid UTF-8 in a string");
    if (pos_ + more > s_.size()) fail("invalid UTF-8 in a string");
    for (int i = 0; i < more; ++i) {
      const auto b = static_cast<unsigned char>(s_[pos_ + i]);
      if ((b & 0xC0) != 0x80) fail("invalid UTF-8 in a string");
      cp = (cp << 6) | (b & 0x3F);
    }
    const unsigned minimum[] = {0, 0x80, 0x800, 0x10000};
    if (cp < minimum[more] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
      fail("invalid UTF-8 in a string");
    out.push_back(lead);
    out.append(s_, pos_, more);
    pos_ += more;
  }

  double number() {
    const std::size_t start = pos_;
    if (peek() == '-') ++pos_;
    if (!(peek() >= '0' && peek() <= '9')) fail("expected a digit");
    // JSON has no leading zeros: 0030 is not thirty.
    if (peek() == '0' && pos_ + 1 < s_.size() && s_[pos_ + 1] >= '0' && s_[pos_ + 1] <= '9')
      fail("a number with a leading zero");
    while (peek() >= '0' && peek() <= '9') ++pos_;
    if (peek() == '.') {
      ++pos_;
      if (!(peek() >= '0' && peek() <= '9')) fail("expected a digit after '.'");
      while (peek() >= '0' && peek() <= '9') ++pos_;
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      if (!(peek() >= '0' && peek() <= '9')) fail("expected a digit in the exponent");
      while (peek() >= '0' && peek() <= '9') ++pos_;
    }
    double d = 0.0;
    const auto r = std::from_chars(s_.data() + start, s_.data() + pos_, d);
    if (r.ec != std::errc()) fail("number out of range");
    return d;
  }

  const std::string& s_;
  std::size_t pos_ = 0;
};

void writeString(std::ostringstream& os, const std::string& s) {
  os << '"';
  for (const char c : s) {
    switch (c) {
      case '"': os << "\\\""; break;
      case '\\': os << "\\\\"; break;
      case '\n': os << "\\n"; break;
      case '\r': os << "\\r"; break;
      case '\t': os << "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          os << buf;
        } else {
          os << c;
        }
    }
  }
  os << '"';
}

void writeValue(std::ostringstream& os, const Value& v, int indent, int level) {
  const auto newline = [&](int lvl) {
    if (indent <= 0) return;
    os << '\n' << std::string(static_cast<std::size_t>(indent * lvl), ' ');
  };
  if (v.isNull()) {
    os << "null";
  } else if (v.isBool()) {
    os << (v.asBool() ? "true" : "false");
  } else if (v.isNumber()) {
    const double d = v.asNumber();
    if (!std::isfinite(d)) {
      os << "null";  // JSON has no NaN or infinity
    } else {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, d);
      os.write(buf, r.ptr - buf);
    }
  } else if (v.isString()) {
    writeString(os, v.asString());
  } else if (v.isArray()) {
    const Array& a = v.asArray();
    bool flat = true;  // short arrays of numbers stay on one line: [1, 1, 0.2]
    for (const auto& e : a) flat = flat && (e.isNumber() || e.isString() || e.isBool());
    os << '[';
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (i) os << (flat ? ", " : ",");
      if (!flat) newline(level + 1);
      writeValue(os, a[i], indent, level + 1);
    }
    if (!flat && !a.empty()) newline(level);
    os << ']';
  } else {
    const Object& o = v.asObject();
    os << '{';
    for (std::size_t i = 0; i < o.size(); ++i) {
      if (i) os << ',';
      newline(level + 1);
      writeString(os, o[i].first);
      os << (indent > 0 ? ": " : ":");
      writeValue(os, o[i].second, indent, level + 1);
    }
    if (!o.empty()) newline(level);
    os << '}';
  }
}

}  // namespace

Value parse(const std::string& text) { return Parser(text).document(); }

std::string write(const Value& v, int indent) {
  std::ostringstream os;
  writeValue(os, v, indent, 0);
  return os.str();
}

}  // namespace wmr::json
