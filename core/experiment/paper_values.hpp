#pragma once
// The paper's published figures (Table I and section V), printed beside ours.
#include <optional>
#include <string>

#include "core/scenario/scenario.hpp"

namespace wmr {

struct PaperParkingRow {
  double xeMm, yeMm, thetaeRad, cMs, gamma;
};
// Table I, for the catalogue's parking scenarios and the two stabilizing designs.
std::optional<PaperParkingRow> paperTableI(const std::string& scenario, TerminalDesign d);

struct PaperTrackingRow {
  double positionBandM, orientationBandRad;
};
// Section V's steady-state bands on the Pioneer 3-AT.
std::optional<PaperTrackingRow> paperTracking(const std::string& scenario, TerminalDesign d);

}  // namespace wmr
