#pragma once
// What the command lines of wmr-nmpc-cli, pioneer-emu and wmr-nmpc share, over CLI11: the
// help's layout ("usage:" lines, a verb list with each verb's synopsis), --version from
// wmr::kVersion, the hidden --write-man FILE that the build runs to make each man page
// from the same definitions as the help, and usage errors in the project's words. CLI11
// itself is included only where options are defined.
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI {
class App;
class ParseError;
}  // namespace CLI

namespace wmr::cli {

// A value that the parser accepted but the program cannot use; exits with kUsage.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One line of a man page's FILES or EXIT STATUS: a path or a code, and what it is.
struct ManEntry {
  std::string what;
  std::string meaning;
};

// The man page's parts that are not in the help.
struct ManInfo {
  std::string summary;      // NAME line: "wmr-nmpc-cli - ..."
  std::string description;  // DESCRIPTION, paragraphs separated by blank lines
  std::string seeAlso;      // SEE ALSO, e.g. "wmr-nmpc(1), pioneer-emu(1)"
  std::vector<ManEntry> files;  // FILES: installed paths (installedDocs(), installedScenarios())
  // EXIT STATUS: the codes this program exits with, each with its meaning for it; empty:
  // exit_codes.hpp's whole table (wmr-nmpc-cli, which has every one).
  std::vector<ManEntry> exits;
};

// Where the installed programs find their docs and example scenarios (the install dirs,
// /usr/share/doc/wmr-nmpc-lab and /usr/share/wmr-nmpc/scenarios in the package): what the
// help and the man pages point to.
std::string installedDocs();
std::string installedScenarios();
// The installed lessons (share/wmr-nmpc-lab/lessons, docs/lessons-format.md).
std::string installedLessons();

class Program {
 public:
  // Sets `app`'s formatter, --version and --write-man. Call before adding subcommands: they
  // take the formatter over.
  Program(CLI::App& app, ManInfo man);

  // Parses argv. Returns -1 when the program should go on, otherwise the exit code it
  // should return now: 0 after --help, --version or --write-man, kUsage after a usage
  // error (said on stderr with the usage line).
  int parse(int argc, char** argv);

  // "wmr-nmpc-cli run: <message>" and the usage line, on stderr; returns kUsage.
  int usageError(const CLI::App& at, const std::string& message) const;

 private:
  CLI::App& app_;
  ManInfo man_;
  std::string manFile_;
};

// "run --scenario NAME [options]": the name, the required options with their value names,
// "[options]" when there are others, "VERB" when there are subcommands.
std::string synopsis(const CLI::App& app);
// The man page (roff, man(7)) of `app`: NAME, SYNOPSIS, DESCRIPTION, ARGUMENTS (the
// positional ones), OPTIONS, one section per subcommand with its options, FILES, EXIT STATUS
// (exit_codes.hpp, or the program's own list), SEE ALSO. Every option's
// line is the help's: the same formatter makes both.
std::string manPage(const CLI::App& app, const ManInfo& man);

}  // namespace wmr::cli
