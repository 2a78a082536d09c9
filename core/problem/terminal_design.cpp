#include "core/problem/terminal_design.hpp"

#include <algorithm>
#include <deque>
#include <stdexcept>

namespace wmr {

namespace {

// A deque: the infos' addresses stay valid while more are registered.
std::deque<TerminalDesignInfo>& designs() {
  static std::deque<TerminalDesignInfo> list{
      {"equality", "Terminal equality (8)-(9)", "equality (8)-(9)", "terminal equality x_e(T) = 0 (8)-(9)"},
      {"region", "Terminal region + terminal cost (10), (12), (18)", "region (10),(12),(18)",
       "terminal region (18) with terminal cost (12)"},
      {"none", "No terminal ingredient (baseline)", "no terminal ingredient", "no terminal ingredient (baseline)"},
  };
  return list;
}

}  // namespace

TerminalDesign TerminalDesign::at(int index) {
  if (index < 0 || index >= int(designs().size()))
    throw std::out_of_range("no terminal design at " + std::to_string(index) + " (" + terminalDesignNames() + ")");
  return TerminalDesign(index);
}

std::vector<TerminalDesign> terminalDesigns() {
  std::vector<TerminalDesign> out;
  for (int i = 0; i < int(designs().size()); ++i) out.push_back(TerminalDesign::at(i));
  return out;
}

const TerminalDesignInfo& info(TerminalDesign d) { return designs().at(std::size_t(d.index())); }

std::string_view toString(TerminalDesign d) { return info(d).name; }

std::string_view describe(TerminalDesign d) { return info(d).description; }

std::optional<TerminalDesign> parseTerminalDesign(std::string_view name) {
  for (const TerminalDesign d : terminalDesigns())
    if (info(d).name == name) return d;
  return std::nullopt;
}

std::string terminalDesignNames(std::string_view lastSeparator) {
  std::string out;
  const auto& list = designs();
  for (std::size_t i = 0; i < list.size(); ++i)
    out += (i == 0 ? "" : i + 1 == list.size() ? std::string(lastSeparator) : std::string(", ")) + list[i].name;
  return out;
}

TerminalDesign detail::addTerminalDesign(TerminalDesignInfo d) {
  const bool wellFormed = !d.name.empty() && std::all_of(d.name.begin(), d.name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
  if (!wellFormed)
    throw std::invalid_argument("a terminal design's name is lower-case letters, digits and _, not \"" + d.name + "\"");
  if (d.name == "compare")
    throw std::invalid_argument("compare names the paper's two designs side by side, not one design");
  if (parseTerminalDesign(d.name)) throw std::invalid_argument("a terminal design named " + d.name + " exists");
  if (d.label.empty()) d.label = d.name;
  if (d.legend.empty()) d.legend = d.name;
  if (d.description.empty()) d.description = d.name;
  designs().push_back(std::move(d));
  return TerminalDesign::at(int(designs().size()) - 1);
}

}  // namespace wmr
