#include "widgets/common/design_style.hpp"

#include "widgets/common/view_style.hpp"

namespace wmr::widgets {

static QColor baseColor(TerminalDesign d) {
  switch (d) {
    case TerminalDesign::Equality: return QColor(0, 114, 178);
    case TerminalDesign::Region: return QColor(230, 120, 0);
    case TerminalDesign::None: return QColor(120, 80, 160);
  }
  return QColor(Qt::black);
}

// Colour-blind safe pair (blue / orange) for the two designs the paper compares, darker
// in presentation mode.
QColor designColor(TerminalDesign d) { return Theme::instance().color(baseColor(d)); }

QString designLabel(TerminalDesign d) { return QString::fromUtf8(toString(d).data()); }

QString designTitle(TerminalDesign d) {
  switch (d) {
    case TerminalDesign::Equality: return QStringLiteral("equality (8)-(9)");
    case TerminalDesign::Region: return QStringLiteral("region (10),(12),(18)");
    case TerminalDesign::None: return QStringLiteral("no terminal ingredient");
  }
  return {};
}

}  // namespace wmr::widgets
