#pragma once
// --resolution / --voxel-size, --threads and --vertex-rule, shared by the
// commands that voxelize an input and mesh it.
#include "isomesh/core/grid_geometry.h"
#include "isomesh/io/volume_reader.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/voxelizer.h"

#include <CLI/CLI.hpp>

#include <string>

namespace isomesh::cli {

struct GridArgs {
  Index resolution = 128;
  double voxel_size = 0.0;
  int threads = 0;
  std::string vertex_rule = "separated";  // or "raw"

  // Vertices where interpolation puts them (min_edge_fraction 0).
  bool raw() const { return vertex_rule == "raw"; }

  VoxelizeOptions voxelize() const { return {resolution, voxel_size}; }
  // "--resolution 128" or "--voxel-size 0.01", for messages.
  std::string option_text() const;
  // The grid voxelize() makes over `bounds`; its errors name the option.
  GridGeometry grid_for(const Box3& bounds) const;
  // For a scene INPUT (not a volume file): throws InputError naming the
  // option when the grid is impossible or would not fit in memory, before
  // any sample is made.
  void check_scene_grid(const std::string& input, const ReadOptions& read) const;
  // The mesher options these arguments ask for (min_edge_fraction 0 with --vertex-rule raw).
  MeshOptions mesh_options() const {
    MeshOptions o;
    if (raw()) o.min_edge_fraction = 0.0;
    return o;
  }
};

// `meshes`: the command makes a mesh, so it takes --vertex-rule (info and
// render do not).
void add_grid_options(CLI::App& cmd, GridArgs& args, bool meshes = true);

}  // namespace isomesh::cli
