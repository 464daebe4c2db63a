// The front end's stand-ins for sparse_input.cpp (sparse_input.h), whose
// sparse grid is OpenVDB's: `extract --sparse` goes on to isomesh-full
// before any work. Only load_sparse_input makes a SparseInput, so the
// members below it are never reached here.
#include "distributed_extraction.h"
#include "mpi_session.h"
#include "sparse_input.h"

#include "isomesh/io/without_libraries.h"

#include <stdexcept>

namespace isomesh::cli {

struct SparseInput::Grid {};

SparseInput load_sparse_input(const std::string&, const VoxelizeOptions&, const std::optional<double>&, bool) {
  throw LibraryNeeded{"OpenVDB, for --sparse"};
}

namespace {
[[noreturn]] void unreachable() { throw std::logic_error("front end: a sparse input exists only in isomesh-full"); }
}  // namespace

SparseInput::SparseInput(std::unique_ptr<Grid> grid) : grid_(std::move(grid)) {}
SparseInput::SparseInput(SparseInput&&) noexcept = default;
SparseInput::~SparseInput() = default;
const GridGeometry& SparseInput::geometry() const { unreachable(); }
ValueRange SparseInput::range() const { unreachable(); }
bool SparseInput::has_active_blocks() const { unreachable(); }
IndexedMesh SparseInput::mesh(double, MeshMethod, const MeshOptions&) const { unreachable(); }
void SparseInput::save(const std::string&) const { unreachable(); }
void SparseInput::add_to(Report&) const { unreachable(); }

// One process: the front end hands runs under mpirun to isomesh-full.
namespace {
const MpiWorld one_process;
}  // namespace
void start_mpi_if_launched(int*, char***) {}
const MpiWorld& mpi_world() { return one_process; }
std::filesystem::path piece_path(const std::filesystem::path&, int) { unreachable(); }
bool built_with_mpi() { return false; }
DistributedFigures extract_distributed(SlabReader&, const std::string&, double, MeshMethod, const MeshOptions&, const SlabPlan&,
                                       const std::filesystem::path&, bool, bool) {
  unreachable();
}

}  // namespace isomesh::cli
