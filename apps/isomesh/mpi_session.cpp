#include "mpi_session.h"

#ifdef ISOMESH_HAVE_MPI
#include <mpi.h>
#endif

namespace isomesh::cli {
namespace {

MpiWorld world;

#ifdef ISOMESH_HAVE_MPI
void finalize() {
  int done = 0;
  MPI_Finalized(&done);
  if (!done) MPI_Finalize();
}
#endif

}  // namespace

void start_mpi_if_launched(int* argc, char*** argv) {
#ifdef ISOMESH_HAVE_MPI
  if (!launched_by_mpirun()) return;
  int provided = 0;
  // The worker threads (TBB) make no MPI calls: the main thread alone does.
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size);
  world.started = true;
  std::atexit(finalize);
#else
  (void)argc;
  (void)argv;
#endif
}

const MpiWorld& mpi_world() { return world; }

bool built_with_mpi() {
#ifdef ISOMESH_HAVE_MPI
  return true;
#else
  return false;
#endif
}

}  // namespace isomesh::cli
