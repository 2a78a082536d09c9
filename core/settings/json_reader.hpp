#pragma once
// Strict reading of one JSON object of a scenario file. A member the reader was not asked
// for is an error (a misspelt key must not be a silently ignored setting), every value is
// checked against its range in limits.hpp, and every error names the member's JSON path
// ("controller.Q[2]") and the reason, as a ScenarioError.
#include <set>
#include <string>
#include <vector>

#include "core/scenario/limits.hpp"
#include "core/settings/scenario_io.hpp"
#include "core/util/json_io.hpp"

namespace wmr {

class JsonObjectReader {
 public:
  // `path` is the object's own JSON path, empty for the document.
  JsonObjectReader(const json::Document& v, std::string path);
  // Checks that every member was asked for: call it before returning what was read. A value
  // returned by copy elision while a destructor throws is never destroyed with g++ 12 (GCC
  // bug 33799, fixed in 13), so the check the destructor still makes, if finish() was not
  // called, would leak a refused object's strings and vectors there.
  void finish();
  ~JsonObjectReader() noexcept(false);

  std::string field(const std::string& key) const;
  // Members left to another reader: not unknown, not read here.
  void leave(const std::string& key);

  const json::Document* optional(const std::string& key);
  const json::Document& required(const std::string& key);

  std::string string(const std::string& key, const std::string& fallback, bool isRequired);
  bool boolean(const std::string& key, bool fallback);
  // A finite number inside one of the ranges of limits.hpp; with `whole`, also an integer.
  double number(const std::string& key, double fallback, bool isRequired, const limits::Range& range,
                bool whole = false);
  static double checkNumber(const json::Document& m, const std::string& name, const limits::Range& range,
                            bool whole = false);
  // An array of exactly n numbers in `range`.
  static std::vector<double> numbers(const json::Document& a, const std::string& path, std::size_t n,
                                     const limits::Range& range);

 private:
  const json::Document& v_;
  std::string path_;
  std::set<std::string> used_;
  bool finished_ = false;
};

}  // namespace wmr
