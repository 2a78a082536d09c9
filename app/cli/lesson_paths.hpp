#pragma once
// Where the CLI finds the lessons it lists without a folder: the installed ones
// (share/wmr-nmpc-lab/lessons), or, for a program run from its build tree, the copy there.
#include <string>

namespace wmr::cli {

std::string lessonRoot();

}  // namespace wmr::cli
