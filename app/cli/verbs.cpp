#include "app/cli/verbs.hpp"

namespace wmr::cli {

const std::vector<Verb>& verbs() {
  static const std::vector<Verb> list = {
      {"scenarios", "scenarios [--json]", "list the paper's experiments by name", "", scenariosVerb},
      {"conditions", "conditions --scenario NAME [--json]",
       "print the stability conditions (17a), (17b), the admissible alpha and beta, region (18)",
       "      --scenario NAME   catalogue name or scenario file\n"
       "      --json            machine-readable report\n",
       conditionsVerb},
  };
  return list;
}

}  // namespace wmr::cli
