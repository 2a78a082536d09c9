#pragma once
// One colour and one label per terminal design, shared by the map, the plots and the
// metrics table so that a design looks the same everywhere in compare mode.
#include <QColor>
#include <QString>

#include "core/scenario/scenario.hpp"

namespace wmr::widgets {

QColor designColor(TerminalDesign d);
QString designLabel(TerminalDesign d);     // "equality", "region", "none"
QString designTitle(TerminalDesign d);     // with the equation numbers, for legends

}  // namespace wmr::widgets
