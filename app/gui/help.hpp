#pragma once
// The Help menu's About box, and where the user guide is on disk (the built-in help,
// help_browser.*, shows the copy compiled into the resources and falls back to this one).
#include <QString>

class QWidget;

namespace wmr::gui {

// The guide beside the build tree or the installed app; empty when none is found.
QString userGuidePath();
void showAbout(QWidget* parent);

}  // namespace wmr::gui
