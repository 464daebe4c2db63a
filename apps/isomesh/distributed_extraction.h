#pragma once
// extract under mpirun -np N: the volume's cell layers split into N slabs
// along z, one per rank (rank r: layers [r (nz-1) / N, (r+1) (nz-1) / N));
// each rank reads its slab (seeking to it) and meshes it with the slab mesher
// (within --memory-limit, if given, in slabs of its own); the ranks then
// number their vertices and triangles by exclusive scans of their counts,
// each rank sends its bottom face's vertex numbers to the rank below (whose
// top-face triangles use them), and every rank writes its part of one binary
// PLY at its offsets with MPI-IO. Slabs, not 3-D bricks: a rank's vertices
// and triangles are then one run of the single-process mesh each, so the
// file is the single-process one byte for byte (3-D bricks would interleave
// the rows of several ranks); and a rank's halo is two layers of samples.
#include "streamed_extraction.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace isomesh::cli {

struct RankFigures {
  std::int64_t rank = 0, z0 = 0, z1 = 0;  // cell layers [z0, z1)
  std::uint64_t bytes_read = 0, vertices = 0, triangles = 0, bytes_written = 0, slabs = 0;
  // Sent to the neighbours: the bottom face's vertex numbers and positions
  // down, the top face's edges and component labels up (no samples: each
  // rank reads its two halo layers from the file).
  std::uint64_t bytes_sent = 0;
  double read_seconds = 0.0, mesh_seconds = 0.0, write_seconds = 0.0, wait_seconds = 0.0;
};

struct DistributedFigures {
  std::uint64_t vertices = 0, triangles = 0, edges = 0, boundary_edges = 0, non_manifold_edges = 0;
  std::uint64_t components = 0;  // rank 0 only
  long long euler = 0;
  double area = 0.0, volume = 0.0;
  bool closed() const { return boundary_edges == 0 && non_manifold_edges == 0; }
  std::vector<RankFigures> ranks;  // rank 0 only: every rank's, by rank
};

// Collective: every rank calls it with its own reader of the same file.
// Rank 0 returns the figures; a failure on any rank (an InputError, say)
// makes every rank throw: the failing ones their own error, the others a
// RankFailed, and no output is left.
//
// With `pieces`, the output is instead VTK's parallel polydata: `output`
// (.pvtp) names one piece per rank, OUT_<rank>.vtp beside it, each rank's
// triangles with the vertices they use (its own, and the rank above's bottom
// face again: ParaView opens the pieces as one dataset, the face's vertices
// once per piece).
struct RankFailed {};
DistributedFigures extract_distributed(SlabReader& reader, const std::string& source, double iso, MeshMethod method,
                                       const MeshOptions& options, const SlabPlan& plan, const std::filesystem::path& output,
                                       bool normals, bool pieces = false);
// The name of rank r's piece for the .pvtp `output`: OUT_<r>.vtp.
std::filesystem::path piece_path(const std::filesystem::path& output, int rank);

}  // namespace isomesh::cli
