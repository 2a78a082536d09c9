#pragma once
// Command-line options of one verb: "--name value" pairs and bare "--flag"s.
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace wmr::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // `valued` names the options that take a value, `flags` those that do not; anything
  // else is a usage error, so that a typo never runs with defaults silently.
  Args(const std::vector<std::string>& argv, std::set<std::string> valued,
       std::set<std::string> flags);

  std::optional<std::string> value(const std::string& name) const;
  std::string require(const std::string& name) const;
  bool flag(const std::string& name) const;
  double number(const std::string& name, double fallback) const;
  int integer(const std::string& name, int fallback) const;
  // A comma-separated list of integers, for example "--N 10,30,60".
  std::vector<int> integers(const std::string& name, std::vector<int> fallback) const;

 private:
  std::vector<std::pair<std::string, std::string>> values_;
  std::set<std::string> flags_;
};

}  // namespace wmr::cli
