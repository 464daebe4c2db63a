#pragma once
// isomesh under mpirun: MPI is started only when the process was launched by
// mpirun (its environment says so) and the build found MPI; otherwise the
// world is this one process. Only `extract` shares its work between ranks
// (distributed_extraction.h); the front end hands it to isomesh-full, which
// links MPI.
#include <cstdlib>

namespace isomesh::cli {

struct MpiWorld {
  int rank = 0;
  int size = 1;
  bool started = false;
};

// Whether mpirun (OpenMPI's, or a PMI launcher) started this process.
inline bool launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_SIZE");
}

// Starts MPI (finalized at exit) if launched_by_mpirun() and the build has
// MPI; a no-op otherwise.
void start_mpi_if_launched(int* argc, char*** argv);
const MpiWorld& mpi_world();
// Whether this build can share work between ranks.
bool built_with_mpi();

}  // namespace isomesh::cli
