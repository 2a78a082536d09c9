#pragma once
// JSON is read and written by nlohmann-json. What the project adds: strict reading (a
// duplicate member, nesting past 64 levels and a number beyond double are errors, each
// with where and why), and the layout of written files (short arrays on one line, numbers
// in their shortest exact form). Only nlohmann's forward declarations here: its full header
// costs seconds per translation unit, so only the files that build or read documents
// include <nlohmann/json.hpp>.
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>

namespace wmr::json {

// What is written keeps its members in the order they were given: saved files read naturally.
using Ordered = nlohmann::ordered_json;
// What is read looks members up by name; a std::map, so that an object of 100000 members
// parses in n log n (ordered_json searches linearly on every insert).
using Document = nlohmann::json;

// Text that is not strict JSON. `path` is the JSON path of the offending member
// ("controller.Q[2]") when there is one (a duplicate member), empty for a syntax error,
// whose reason starts with "line L, column C".
struct ParseError : std::runtime_error {
  ParseError(std::string path, std::string reason)
      : std::runtime_error(path.empty() ? reason : path + ": " + reason),
        path(std::move(path)),
        reason(std::move(reason)) {}
  std::string path;
  std::string reason;
};

// Throws ParseError.
Document parse(const std::string& text);
// Two-space indent; arrays of scalars on one line ([1, 1, 0.2]); numbers round-trip
// exactly; NaN and infinities, which JSON cannot hold, are written as null.
std::string write(const Ordered& v);

}  // namespace wmr::json
