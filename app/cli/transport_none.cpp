// A build without MPI (CMake found none, or WMR_WITH_MPI=OFF): the points run on threads.
#include <stdexcept>

#include "app/cli/transport.hpp"

namespace wmr::cli {

std::string mpiUnavailable() { return "this build has no MPI (Open MPI's libopenmpi-dev was not found)"; }

std::unique_ptr<study::PointTransport> makeTransport(int threads) {
  if (mpiJobSize() > 1)
    throw std::runtime_error("started as one of " + std::to_string(mpiJobSize()) + " MPI ranks, but " +
                             mpiUnavailable() + "; run it without mpirun or srun");
  return std::make_unique<study::LocalTransport>(threads);
}

}  // namespace wmr::cli
