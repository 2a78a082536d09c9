#pragma once
// The verbs of wmr-nmpc-cli. A verb's define function puts its options on the verb's CLI11
// subcommand (which makes its --help and its part of the man page too) and returns the
// action that runs it once the command line has been parsed; the action returns the exit
// code (app/common/exit_codes.hpp). Adding a verb takes a verb_NAME.cpp with its define
// function, its declaration below, a line in verbs() (verbs.cpp) and the file in
// app/CMakeLists.txt.
#include <functional>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace wmr::cli {

using VerbAction = std::function<int()>;

struct Verb {
  const char* name;
  const char* summary;  // one line, in the help's verb list and the man page
  VerbAction (*define)(CLI::App& verb);
};

// Every verb, in the order the help lists them.
const std::vector<Verb>& verbs();

VerbAction defineScenarios(CLI::App& verb);
VerbAction defineParameters(CLI::App& verb);
VerbAction defineConditions(CLI::App& verb);
VerbAction defineRun(CLI::App& verb);
VerbAction defineReproduce(CLI::App& verb);
VerbAction defineBench(CLI::App& verb);
VerbAction defineSweep(CLI::App& verb);
VerbAction defineRobustness(CLI::App& verb);
VerbAction defineLesson(CLI::App& verb);

}  // namespace wmr::cli
