#include "core/settings/json_reader.hpp"

#include <cmath>
#include <exception>
#include <sstream>

#include <nlohmann/json.hpp>

namespace wmr {

JsonObjectReader::JsonObjectReader(const json::Document& v, std::string path) : v_(v), path_(std::move(path)) {
  if (!v_.is_object())
    throw ScenarioError(path_.empty() ? "(document)" : path_, std::string("must be an object, got ") + v_.type_name());
}

void JsonObjectReader::finish() {
  finished_ = true;
  for (const auto& [k, val] : v_.items())
    if (!used_.count(k)) throw ScenarioError(field(k), "unknown member");
}

JsonObjectReader::~JsonObjectReader() noexcept(false) {
  if (!finished_ && std::uncaught_exceptions() == 0) finish();
}

std::string JsonObjectReader::field(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void JsonObjectReader::leave(const std::string& key) { used_.insert(key); }

const json::Document* JsonObjectReader::optional(const std::string& key) {
  used_.insert(key);
  const auto it = v_.find(key);
  return it == v_.end() ? nullptr : &*it;
}

const json::Document& JsonObjectReader::required(const std::string& key) {
  const json::Document* m = optional(key);
  if (!m) throw ScenarioError(field(key), "missing");
  return *m;
}

std::string JsonObjectReader::string(const std::string& key, const std::string& fallback, bool isRequired) {
  const json::Document* m = isRequired ? &required(key) : optional(key);
  if (!m) return fallback;
  if (!m->is_string()) throw ScenarioError(field(key), std::string("must be a string, got ") + m->type_name());
  return m->get<std::string>();
}

bool JsonObjectReader::boolean(const std::string& key, bool fallback) {
  const json::Document* m = optional(key);
  if (!m) return fallback;
  if (!m->is_boolean())
    throw ScenarioError(field(key), std::string("must be true or false, got ") + m->type_name());
  return m->get<bool>();
}

double JsonObjectReader::number(const std::string& key, double fallback, bool isRequired,
                                const limits::Range& range, bool whole) {
  const json::Document* m = isRequired ? &required(key) : optional(key);
  if (!m) return fallback;
  return checkNumber(*m, field(key), range, whole);
}

double JsonObjectReader::checkNumber(const json::Document& m, const std::string& name, const limits::Range& range,
                                     bool whole) {
  if (!m.is_number()) throw ScenarioError(name, std::string("must be a number, got ") + m.type_name());
  const double d = m.get<double>();
  if (!std::isfinite(d)) throw ScenarioError(name, "must be finite");
  if (!range.contains(d)) {
    std::ostringstream os;
    os.precision(15);  // all of the value: 1000001 must not print as 1e+06
    os << "out of range: " << d << " is not in " << range.text();
    throw ScenarioError(name, os.str());
  }
  if (whole && d != std::floor(d)) throw ScenarioError(name, "must be a whole number");
  return d;
}

std::vector<double> JsonObjectReader::numbers(const json::Document& a, const std::string& path, std::size_t n,
                                              const limits::Range& range) {
  if (!a.is_array()) throw ScenarioError(path, std::string("must be an array, got ") + a.type_name());
  if (a.size() != n)
    throw ScenarioError(path, "must have " + std::to_string(n) + " entries, got " + std::to_string(a.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(checkNumber(a[i], path + "[" + std::to_string(i) + "]", range));
  return out;
}

}  // namespace wmr
