#include "widgets/common/design_style.hpp"

#include "widgets/common/view_style.hpp"

#include <iterator>

namespace wmr::widgets {

// Colour-blind safe (Okabe and Ito): blue and orange for the two designs the paper compares,
// then the rest of the palette for the baseline and the registered designs, in turn.
static QColor baseColor(TerminalDesign d) {
  static const QColor palette[] = {QColor(0, 114, 178), QColor(230, 120, 0), QColor(120, 80, 160),
                                   QColor(0, 158, 115), QColor(204, 121, 167), QColor(86, 180, 233)};
  return palette[std::size_t(d.index()) % std::size(palette)];
}

// Darker in presentation mode.
QColor designColor(TerminalDesign d) { return Theme::instance().color(baseColor(d)); }

QString designLabel(TerminalDesign d) { return QString::fromUtf8(toString(d).data()); }

QString designTitle(TerminalDesign d) { return QString::fromStdString(info(d).legend); }

}  // namespace wmr::widgets
