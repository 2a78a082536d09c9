#pragma once
// The scroll area every panel of a dock sits in, so that a panel taller or wider than its
// dock scrolls instead of pushing the map and the other docks off a small screen.
#include <QFrame>
#include <QScrollArea>

namespace wmr::gui {

inline QScrollArea* dockScrollArea(QWidget* content) {
  auto* area = new QScrollArea;
  area->setWidget(content);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  // Small enough for a 1024 x 600 screen at scale 2 (512 x 300): the panel scrolls there.
  area->setMinimumSize(80, 48);
  return area;
}

}  // namespace wmr::gui
