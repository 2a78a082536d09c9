#pragma once
// The app's settings (QSettings: window layout, last folder, robot address, speed) in a
// JSON file, wmr-nmpc.json in the user's configuration folder, read and written through
// core/util/json_io like every other JSON of the project.
#include <QSettings>

namespace wmr::gui {

// The format, registered with QSettings on first use.
QSettings::Format jsonSettingsFormat();
// Makes it the format of every default-constructed QSettings of the process.
void useJsonSettings();

}  // namespace wmr::gui
