#pragma once
// Marching cubes (mc or mc33) over a volume that comes slab by slab: z-layers
// of samples read one window at a time, the mesh handed out as it is made,
// so that neither the volume nor its mesh is ever held whole (extract
// --memory-limit streams files through it).
//
// The result is extract_isosurface's on the whole volume, exactly: the same
// vertices (positions and normals to the bit), the same triangles, both in
// the same order, whatever the slab heights and the thread count. A slab's
// top layer of vertices is handed out with the next slab (whose first rows
// they are in the whole mesh's order), so each slab's triangles wait for the
// next slab's call.
//
//   SlabMesher mesher(geometry, iso, method, options);
//   for each slab of cell layers [z0, z1), in order, covering [0, nz - 1):
//     mesher.add(z0, z1, window, out);   // window: sample layers window_first(z0) .. window_last(z1)
//     write out's vertices and triangles, clear it
//   mesher.finish(out);                  // the last slab's triangles
#include "isomesh/mesh/indexed_mesh.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/dense_volume.h"

#include <array>
#include <cstdint>
#include <vector>

namespace isomesh {

// What a call hands out: vertices numbered from the count handed out before,
// triangles indexing every vertex handed out so far.
struct SlabOutput {
  std::vector<Vec3f> positions;
  std::vector<Vec3f> normals;  // one per position when normals are computed
  std::vector<Triangle> triangles;
  // The vertices of this slab's bottom face (the face it shares with the slab
  // below), in order: the previous call's triangles may share edges between
  // them with this call's (figures counted slab by slab need them).
  std::vector<std::uint64_t> bottom_face;
  void clear() {
    positions.clear();
    normals.clear();
    triangles.clear();
    bottom_face.clear();
  }
};

class SlabMesher {
 public:
  // geometry: the whole volume's. Throws std::invalid_argument for options it
  // cannot honour (block ranges or a cell selection of the whole volume).
  // `first_layer` > 0 meshes a part of the volume from that cell layer on
  // (a rank's brick, mpi): its bottom face's vertices are its own, numbered
  // from 0 with the rest, and listed in the first call's bottom_face for the
  // part below, whose triangles use them.
  SlabMesher(const GridGeometry& geometry, double iso, MeshMethod method, const MeshOptions& options = {},
             Index first_layer = 0);

  // The sample layers the window for cell layers [z0, z1) must hold: one more
  // each way where the volume has it (the normals' central differences).
  Index window_first(Index z0) const { return z0 > 0 ? z0 - 1 : 0; }
  Index window_last(Index z1) const { return z1 + 1 < nz_ ? z1 + 1 : z1; }

  // Meshes cell layers [z0, z1): z0 is where the previous call stopped (0 at
  // first), z0 < z1 <= nz - 1. `window` holds sample layers window_first(z0)
  // .. window_last(z1) whole, as floats (the values the whole volume's mesher
  // would read); its geometry is window_geometry's. Appends to `out`.
  void add(Index z0, Index z1, const DenseVolume& window, SlabOutput& out);
  // The geometry of a window of `layers` sample layers: the volume's spacing
  // and axes (the vertices are placed on the whole volume's grid).
  GridGeometry window_geometry(Index layers) const;
  // After the last slab (z1 = nz - 1): its triangles.
  void finish(SlabOutput& out);
  // After the last slab of a part that stops below the volume's top: its
  // triangles, with the vertices of its top face (the part above's bottom
  // face, numbered there) as pending_base + n for the n-th of them.
  static constexpr std::uint64_t pending_base = std::uint64_t(1) << 40;
  std::vector<std::array<std::uint64_t, 3>> finish_open();

  std::uint64_t vertices_handed_out() const { return emitted_; }
  std::uint64_t triangles_handed_out() const { return triangles_out_; }

 private:
  GridGeometry g_;
  double iso_;
  MeshMethod method_;
  MeshOptions options_;
  Index nz_;
  Index first_layer_ = 0;
  Index next_z_ = 0;               // the z0 the next call must give
  std::uint64_t emitted_ = 0;      // vertices handed out
  std::uint64_t triangles_out_ = 0;
  // The previous slab's triangles, their vertices as numbers handed out, or
  // as kPending + n for the n-th vertex of its top layer (numbered by the
  // next call), and how many such vertices there are.
  std::vector<std::array<std::uint64_t, 3>> waiting_;
  std::uint64_t pending_count_ = 0;
};

}  // namespace isomesh
