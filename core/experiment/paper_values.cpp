#include "core/experiment/paper_values.hpp"

#include <map>
#include <utility>

namespace wmr {

std::optional<PaperParkingRow> paperTableI(const std::string& scenario, TerminalDesign d) {
  using Key = std::pair<std::string, TerminalDesign>;
  constexpr auto E = TerminalDesign::Equality;
  constexpr auto R = TerminalDesign::Region;
  // Table I prints theta_r = 3 pi/2 as -pi/2.
  static const std::map<Key, PaperParkingRow> table = {
      {{"forward-0", E}, {0, 1, 0, 51, 5.5}},       {{"forward-90", E}, {-1, -3, 0, 41, 5.9}},
      {{"forward-180", E}, {36, -2, -0.02, 44, 8.1}}, {{"forward-270", E}, {0, 0, 0, 43, 7.4}},
      {{"forward-0", R}, {1, 13, -0.02, 41, 5.25}}, {{"forward-90", R}, {17, 0, 0.02, 44, 5.67}},
      {{"forward-180", R}, {-2, -1, 0.02, 45, 7}},  {{"forward-270", R}, {1, -4, -0.02, 45, 7.7}},
      {{"parallel-0", E}, {0, 0, 0, 47, 6.4}},      {{"parallel-90", E}, {1, 19, -0.04, 44, 5.5}},
      {{"parallel-180", E}, {-16, 0, 0.02, 45, 7.1}}, {{"parallel-270", E}, {0, -3, 0.02, 45, 4.7}},
      {{"parallel-0", R}, {1, 17, -0.02, 41, 6.9}}, {{"parallel-90", R}, {-4, 0, 0.02, 42, 5.3}},
      {{"parallel-180", R}, {-1, -15, 0.02, 44, 7}}, {{"parallel-270", R}, {-46, -1, -0.02, 44, 4}},
  };
  const auto it = table.find({scenario, d});
  if (it == table.end()) return std::nullopt;
  return it->second;
}

std::optional<PaperTrackingRow> paperTracking(const std::string& scenario, TerminalDesign d) {
  const bool eq = d == TerminalDesign::Equality, reg = d == TerminalDesign::Region;
  if (scenario == "circle" && eq) return PaperTrackingRow{0.025, 0.02};
  if (scenario == "circle" && reg) return PaperTrackingRow{0.03, 0.03};
  if (scenario == "eight" && eq) return PaperTrackingRow{0.035, 0.075};
  if (scenario == "eight" && reg) return PaperTrackingRow{0.05, 0.085};
  return std::nullopt;
}

}  // namespace wmr
