// Without MPI: extract under mpirun says so (distributed_extraction.h).
#include "distributed_extraction.h"

#include "isomesh/core/error.h"

namespace isomesh::cli {

DistributedFigures extract_distributed(SlabReader&, const std::string&, double, MeshMethod, const MeshOptions&, const SlabPlan&,
                                       const std::filesystem::path&, bool, bool) {
  throw InputError("this isomesh was built without MPI (libopenmpi-dev): it cannot share extract between ranks");
}

std::filesystem::path piece_path(const std::filesystem::path& output, int rank) {
  std::filesystem::path p = output;
  return p.replace_filename(output.stem().string() + "_" + std::to_string(rank) + ".vtp");
}

}  // namespace isomesh::cli
