#include "app/cli/args.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace wmr::cli {

Args::Args(const std::vector<std::string>& argv, std::set<std::string> valued,
           std::set<std::string> flags) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + a + "'");
    if (a == "--") throw UsageError("'--' ends no option list here: every argument is an --option");
    std::string name = a.substr(2);
    std::string inlineValue;
    bool hasInline = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inlineValue = name.substr(eq + 1);
      name = name.substr(0, eq);
      hasInline = true;
    }
    if (valued.count(name)) {
      if (hasInline) {
        values_.emplace_back(name, inlineValue);
      } else {
        if (i + 1 >= argv.size()) throw UsageError("--" + name + " needs a value");
        values_.emplace_back(name, argv[++i]);
      }
    } else if (flags.count(name)) {
      if (hasInline) throw UsageError("--" + name + " takes no value (got '" + a + "')");
      flags_.insert(name);
    } else {
      throw UsageError("unknown option --" + name);
    }
  }
}

std::optional<std::string> Args::value(const std::string& name) const {
  std::optional<std::string> out;
  for (const auto& [k, v] : values_)
    if (k == name) out = v;  // the last one wins, as in most tools
  return out;
}

std::string Args::require(const std::string& name) const {
  auto v = value(name);
  if (!v) throw UsageError("--" + name + " is required");
  return *v;
}

bool Args::flag(const std::string& name) const { return flags_.count(name) > 0; }

double Args::number(const std::string& name, double fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  double d = 0.0;
  auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), d);
  if (ec != std::errc() || p != v->data() + v->size() || !std::isfinite(d))
    throw UsageError("--" + name + " expects a number, got '" + *v + "'");
  return d;
}

int Args::integer(const std::string& name, int fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  int n = 0;
  auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), n);
  if (ec != std::errc() || p != v->data() + v->size())
    throw UsageError("--" + name + " expects an integer, got '" + *v + "'");
  return n;
}

std::vector<int> Args::integers(const std::string& name, std::vector<int> fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  std::vector<int> out;
  std::stringstream ss(*v);
  std::string item;
  while (std::getline(ss, item, ',')) {
    int n = 0;
    auto [p, ec] = std::from_chars(item.data(), item.data() + item.size(), n);
    if (ec != std::errc() || p != item.data() + item.size() || n <= 0)
      throw UsageError("--" + name + " expects positive integers separated by commas");
    out.push_back(n);
  }
  if (out.empty()) throw UsageError("--" + name + " is empty");
  return out;
}

}  // namespace wmr::cli
