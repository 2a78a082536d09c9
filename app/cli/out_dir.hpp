#pragma once
// Where `reproduce` writes when no --out is given: a folder in the current directory when
// that is writable, else the same folder in $HOME (an installed tool started from `/` or
// from a read-only checkout). docs/reproduction.md documents the rule.
#include <string>

namespace wmr::cli {

inline constexpr const char* kDefaultReproductionFolder = "wmr-nmpc-reproduction";

// `cwd` and `home` are parameters so that the rule is testable without changing the
// process's directory; an empty `home` means $HOME is unset. Throws std::runtime_error,
// naming both places, when neither is writable.
std::string defaultReproductionDir(const std::string& cwd, const std::string& home);

// The same for this process: its current directory and $HOME.
std::string defaultReproductionDir();

}  // namespace wmr::cli
