#include <algorithm>
#include <cstdlib>
#include <string>

#include "app/cli/transport.hpp"

namespace wmr::cli {

int mpiJobSize() {
  const auto number = [](const char* name) {
    const char* v = std::getenv(name);
    return v ? std::max(1, std::atoi(v)) : 0;
  };
  if (const int n = number("OMPI_COMM_WORLD_SIZE")) return n;  // mpirun of Open MPI
  // srun and other launchers through PMIx or PMI: the rank is set, the size perhaps.
  if (std::getenv("PMIX_RANK") || std::getenv("PMI_RANK"))
    for (const char* name : {"PMI_SIZE", "SLURM_NTASKS"})
      if (const int n = number(name)) return n;
  return std::getenv("PMIX_RANK") || std::getenv("PMI_RANK") ? 1 : 0;
}

}  // namespace wmr::cli
