#include "core/settings/parameter_docs.hpp"

#include <algorithm>
#include <sstream>

#include "core/settings/parameter.hpp"

namespace wmr::settings {

namespace {

std::string memberOf(const Parameter& p) { return p.inFile() ? p.path() : "(a study's knob)"; }
std::string flagOf(const Parameter& p) {
  if (!p.inFile()) return "--param " + std::string(p.name) + "=...";
  return p.flag() + (p.alias.empty() ? "" : "`, `--" + std::string(p.alias));
}

// The help, and whose a design's own parameter is.
std::string helpOf(const Parameter& p) {
  return std::string(p.help) + (p.design ? " (the " + std::string(toString(*p.design)) + " design's only)" : "");
}

}  // namespace

std::string parameterTableMarkdown() {
  std::ostringstream os;
  os << "| name | file member and log key | flag | unit | range | what it is |\n"
     << "|---|---|---|---|---|---|\n";
  for (const Parameter& p : parameters())
    os << "| `" << p.name << "` | `" << memberOf(p) << "` | `" << flagOf(p) << "` | " << (p.unit.empty() ? "-" : p.unit)
       << " | " << p.range.text() << (p.integer ? ", whole" : "") << " | " << helpOf(p) << " |\n";
  return os.str();
}

std::string parameterTableText() {
  std::size_t name = 4, member = 6;
  for (const Parameter& p : parameters()) {
    name = std::max(name, p.name.size());
    member = std::max(member, memberOf(p).size());
  }
  std::ostringstream os;
  const auto pad = [](std::string s, std::size_t n) { return s + std::string(n > s.size() ? n - s.size() : 0, ' '); };
  os << pad("name", name + 2) << pad("member", member + 2) << pad("unit", 8) << "range\n";
  for (const Parameter& p : parameters())
    os << pad(std::string(p.name), name + 2) << pad(memberOf(p), member + 2)
       << pad(p.unit.empty() ? "-" : std::string(p.unit), 8) << p.range.text() << (p.integer ? ", whole" : "")
       << "\n    " << helpOf(p) << "\n";
  return os.str();
}

}  // namespace wmr::settings
