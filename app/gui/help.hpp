#pragma once
// The Help menu: the user guide (docs/user-guide.md, opened with the desktop's viewer) and
// the About box.
#include <QString>

class QWidget;

namespace wmr::gui {

// The guide beside the build tree or the installed app; empty when none is found.
QString userGuidePath();
void openUserGuide(QWidget* parent);
void showAbout(QWidget* parent);

}  // namespace wmr::gui
