#pragma once
// The verbs of wmr-nmpc-cli. Each returns the process exit code.
#include <functional>
#include <string>
#include <vector>

namespace wmr::cli {

struct Verb {
  std::string name;
  std::string synopsis;  // the usage line shown by --help
  std::string summary;   // one line
  std::string details;   // options, one per line
  std::function<int(const std::vector<std::string>&)> run;
};

// Verbs are registered in one list so that --help can never miss one.
const std::vector<Verb>& verbs();

int scenariosVerb(const std::vector<std::string>& args);
int conditionsVerb(const std::vector<std::string>& args);
int runVerb(const std::vector<std::string>& args);
int reproduceVerb(const std::vector<std::string>& args);
int benchVerb(const std::vector<std::string>& args);
int sweepVerb(const std::vector<std::string>& args);

}  // namespace wmr::cli
