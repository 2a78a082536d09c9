#pragma once
// Where the points of `sweep` and `robustness` run: over the ranks of an MPI job when an MPI
// launcher (mpirun, srun) started the program, on this process's threads otherwise. The MPI
// side is this folder's (transport_mpi.cpp, built when CMake finds MPI, WMR_WITH_MPI);
// core sees only study::PointTransport and stays free of MPI.
#include <memory>
#include <string>

#include "core/experiment/study/point_pool.hpp"

namespace wmr::cli {

// The size of the MPI job that launched this process (from the launcher's environment:
// Open MPI's, PMIx's or PMI's), 0 when none did.
int mpiJobSize();
// Why this build cannot spread points over MPI ranks; empty when it can.
std::string mpiUnavailable();
// The job's ranks when mpiJobSize() > 1 (rank 0 hands out the points one at a time and
// writes; MPI is initialised now), else `threads` threads. Throws std::runtime_error for a job of
// several ranks in a build without MPI, whose ranks would each run the whole study.
std::unique_ptr<study::PointTransport> makeTransport(int threads);

}  // namespace wmr::cli
