#include "grid_options.h"

#include "option_checks.h"
#include "report.h"

#include "isomesh/core/error.h"
#include "isomesh/field/scene.h"
#include "isomesh/io/input_source.h"

#include <algorithm>
#include <string>

namespace isomesh::cli {

void add_grid_options(CLI::App& cmd, GridArgs& args, bool meshes) {
  auto* res = cmd.add_option("--resolution,-r", args.resolution, "Voxels across the longest side of a scene's bounds")
                  ->check(whole_in(1, 100000))
                  ->capture_default_str();
  cmd.add_option("--voxel-size", args.voxel_size, "Voxel edge length for scenes (instead of --resolution)")
      ->check(positive_real())
      ->excludes(res);
  cmd.add_option("--threads,-j", args.threads, "Worker threads (0 = all cores; at most 4 x the cores)")
      ->check(thread_count())
      ->capture_default_str();
  if (!meshes) return;
  cmd.add_option("--vertex-rule", args.vertex_rule,
                 "Vertices at samples equal to the threshold: separated (kept 1e-6 of an edge from the sample: no "
                 "coincident vertices or zero-area triangles) or raw (where interpolation puts them: on the sample)")
      ->check(one_of({"separated", "raw"}, "vertex rule"))
      ->capture_default_str();
  // The old name, refused with the new one (exit code 2), out of --help.
  cmd.add_flag_callback("--raw", [] { throw InputError("--raw: renamed --vertex-rule raw (vertices where interpolation puts them)"); })
      ->group("");
}

std::string GridArgs::option_text() const {
  return voxel_size > 0.0 ? "--voxel-size " + format_number(voxel_size) : "--resolution " + std::to_string(resolution);
}

GridGeometry GridArgs::grid_for(const Box3& bounds) const {
  // The voxelizer's own limit (10^7 cells an axis), said here without its 300-digit count.
  const Vec3 s = bounds.size();
  const double across = voxel_size > 0.0 ? std::max({s.x, s.y, s.z}) / voxel_size : 0.0;
  if (across > 1e7)
    throw InputError(option_text() + ": " + format_number(across, 3) + " voxels across the scene's bounds, more than 10^7");
  try {
    return voxel_grid(bounds, voxelize());
  } catch (const InputError& e) {
    throw InputError(option_text() + ": " + e.what());
  }
}

void GridArgs::check_scene_grid(const std::string& input, const ReadOptions& read) const {
  const InputKind kind = classify_input(input, read);
  if (kind == InputKind::volume_file) return;
  const Scene scene = kind == InputKind::builtin_scene ? builtin_scene(input) : load_scene_file(input);
  const Box3 bounds = scene.bounds.empty() ? scene.field->bounds() : scene.bounds;
  if (!is_finite_box(bounds)) return;  // the loader says what is wrong with it
  const GridGeometry g = grid_for(bounds);
  const double bytes = double(g.nx()) * double(g.ny()) * double(g.nz()) * double(sizeof(float));
  check_memory(bytes, option_text() + ": a grid of " + std::to_string(g.nx()) + " x " + std::to_string(g.ny()) + " x " +
                          std::to_string(g.nz()) + " float samples");
}

}  // namespace isomesh::cli
