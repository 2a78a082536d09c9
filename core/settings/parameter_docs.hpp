#pragma once
// The table of parameters as the docs and `wmr-nmpc-cli parameters` show it: docs/parameters.md
// holds this text between its markers, and a test fails when the two drift apart.
#include <string>

namespace wmr::settings {

// One Markdown row per parameter: its name (the study's axis and the panel's field), the file
// member and log key, the flag, the unit, the range and the help.
std::string parameterTableMarkdown();
// The same as aligned plain text, for a terminal.
std::string parameterTableText();

}  // namespace wmr::settings
