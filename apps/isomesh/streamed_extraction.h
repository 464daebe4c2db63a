#pragma once
// extract --memory-limit: a volume file meshed slab by slab (SlabReader ->
// SlabMesher -> StreamedMeshWriter), so that neither the volume nor its mesh
// is held whole. The output is the in-core command's, byte for byte. Figures
// that need the whole mesh at once are counted on the fly, since a slab's
// mesh meets only its neighbours' (edges, boundary and non-manifold edges,
// so Euler characteristic and closed; components, by a union-find joined
// over the faces the slabs share).
#include "isomesh/io/mesh_writer.h"
#include "isomesh/io/slab_reader.h"
#include "isomesh/mesher/method.h"
#include "isomesh/mesher/slab_mesher.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace isomesh {

struct StreamedFigures {
  std::uint64_t vertices = 0, triangles = 0, edges = 0;
  std::uint64_t boundary_edges = 0, non_manifold_edges = 0, components = 0;
  long long euler = 0;
  double area = 0.0, volume = 0.0;  // volume about the vertices' box centre, as measure_mesh
  Index slab_height = 0, slabs = 0;  // the highest slab's cell layers, and how many slabs
  std::uint64_t bytes_read = 0;
  double read_seconds = 0.0, mesh_seconds = 0.0, write_seconds = 0.0;
  bool closed() const { return boundary_edges == 0 && non_manifold_edges == 0; }
};

// Cell layers per slab that keep one slab's samples, their copies and its
// mesh (`mesh_bytes_per_layer` of it per cell layer) within `memory_limit`
// bytes (at least 1).
Index slab_height_for(const GridGeometry& grid, std::size_t sample_bytes, std::uint64_t memory_limit, double mesh_bytes_per_layer);

// How high the slabs are: `height` cell layers each, or (height 0) as many
// as keep each slab within `memory_limit`, from the mesh bytes per layer the
// slabs so far made.
struct SlabPlan {
  Index height = 0;
  std::uint64_t memory_limit = 0;
  std::size_t sample_bytes = 4;  // the file's sample size
};

// Reads and meshes cell layers [z_begin, z_end) slab by slab, `take`
// hearing each call's output; `reader` must stand at
// mesher.window_first(z_begin). Counts the slabs, their seconds and the bytes
// read into `f`; the caller finishes the mesher.
void mesh_slabs(SlabReader& reader, SlabMesher& mesher, const SlabPlan& plan, Index z_begin, Index z_end, const std::string& source,
                StreamedFigures& f, const std::function<void(SlabOutput&)>& take, const std::function<void(double)>& progress = {});

// Meshes every slab of `reader` into `output`. `progress` hears the fraction
// of layers done. A non-finite sample is an InputError naming `source` and
// the sample; nothing is written then.
StreamedFigures extract_streamed(SlabReader& reader, const std::string& source, double iso, MeshMethod method,
                                 const MeshOptions& options, const SlabPlan& plan, const std::filesystem::path& output,
                                 MeshFormat format, const MeshWriteOptions& write, const std::function<void(double)>& progress = {});

}  // namespace isomesh
