// OpenVDB writer: the grid archive goes through an OutputFile (checked
// writes, synced, renamed into place) rather than io::File's own ofstream.
#include "isomesh/io/openvdb_volume.h"

#include "isomesh/core/error.h"
#include "isomesh/io/output_file.h"
#include "isomesh/volume/vdb_archive.h"

#include <openvdb/openvdb.h>

#include <limits>
#include <stdexcept>

namespace isomesh {
namespace fs = std::filesystem;
namespace {

template <typename WriteArchive>
void write_vdb_file(const fs::path& path, WriteArchive write_archive) {
  OutputFile out(path);
  try {
    write_archive(out.stream());
  } catch (const openvdb::Exception& e) {
    out.commit();  // throws the failed write's own reason, if that is what stopped OpenVDB
    throw std::runtime_error(output_name(path) + ": OpenVDB could not write the grid (" + e.what() + ")");
  }
  out.commit();
}

}  // namespace

void check_openvdb_output(const fs::path& path) { check_output(path); }

void write_openvdb(const fs::path& path, const DenseVolume& volume, const std::string& grid_name) {
  const GridGeometry& g = volume.geometry();
  if (g.empty()) throw std::invalid_argument("write_openvdb: empty volume");
  for (Index d : g.dims)
    if (d > Index(std::numeric_limits<openvdb::Int32>::max()))
      throw std::invalid_argument("write_openvdb: dims beyond OpenVDB's 32-bit index range");
  openvdb::initialize();
  auto grid = openvdb::FloatGrid::create(0.0f);
  grid->setName(grid_name);
  grid->setTransform(vdb_transform(g));
  // Every sample active, so that a read gives back the same box.
  auto acc = grid->getAccessor();
  for (Index k = 0; k < g.dims[2]; ++k)
    for (Index j = 0; j < g.dims[1]; ++j)
      for (Index i = 0; i < g.dims[0]; ++i)
        acc.setValueOn(openvdb::Coord(openvdb::Int32(i), openvdb::Int32(j), openvdb::Int32(k)), volume.at(i, j, k));
  write_vdb_file(path, [&](std::ostream& os) { write_vdb_archive(os, grid); });
}

void write_openvdb(const fs::path& path, const SparseVolume& volume, const std::string& grid_name) {
  write_vdb_file(path, [&](std::ostream& os) { volume.write_vdb(os, grid_name); });
}

}  // namespace isomesh
