#include "sparse_input.h"

#include "progress.h"

#include "isomesh/core/error.h"
#include "isomesh/io/openvdb_volume.h"
#include "isomesh/mesher/sparse_marching_cubes.h"
#include "isomesh/volume/sparse_voxelizer.h"

#include <chrono>
#include <filesystem>
#include <iostream>

namespace isomesh::cli {

struct SparseInput::Grid {
  SparseVolume volume;
  SparseVoxelizeReport report;
};

SparseInput::SparseInput(std::unique_ptr<Grid> grid) : grid_(std::move(grid)) {}
SparseInput::SparseInput(SparseInput&&) noexcept = default;
SparseInput::~SparseInput() = default;

const GridGeometry& SparseInput::geometry() const { return grid_->volume.geometry(); }
ValueRange SparseInput::range() const { return grid_->volume.range(); }
bool SparseInput::has_active_blocks() const { return !grid_->volume.active_blocks().empty(); }

IndexedMesh SparseInput::mesh(double iso, MeshMethod method, const MeshOptions& options) const {
  return sparse_extract_isosurface(grid_->volume, iso, method, {options, {}});
}

void SparseInput::save(const std::string& path) const { write_openvdb(path, grid_->volume); }

SparseInput load_sparse_input(const std::string& input, const VoxelizeOptions& voxelize, const std::optional<double>& iso,
                              bool quiet) {
  auto grid_out = std::make_unique<SparseInput::Grid>();
  LoadedInput in;
  in.input = input;
  in.kind = classify_input(input);
  if (in.kind == InputKind::volume_file)
    throw InputError(input + ": --sparse voxelizes scenes (built-in names or .json files); a volume file is read whole");
  Scene scene = in.kind == InputKind::builtin_scene ? builtin_scene(input) : load_scene_file(std::filesystem::path(input));
  in.description = scene.description;
  in.default_iso = scene.iso;
  const Box3 box = scene.bounds.empty() ? scene.field->bounds() : scene.bounds;
  const GridGeometry grid = voxel_grid(box, voxelize);  // the dense path's lattice

  const auto start = std::chrono::steady_clock::now();
  SparseVoxelizeOptions options;
  ProgressLine progress("extract", quiet);
  options.progress = progress.phase("sparse voxelizing", double(grid.sample_count()), "samples");
  grid_out->volume = voxelize_sparse(*scene.field, grid, iso.value_or(scene.iso), options, &grid_out->report);
  in.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  in.scene = std::move(scene);

  const ValueRange range = grid_out->volume.range();
  if (range.nan_count + range.inf_count > 0)
    throw InputError(input + ": " + std::to_string(range.nan_count) + " NaN and " + std::to_string(range.inf_count) +
                     " Inf samples in the band; drop --sparse and pass --nan-as outside or --nan-as inside");
  SparseInput out(std::move(grid_out));
  out.input = std::move(in);
  return out;
}

void SparseInput::add_to(Report& r) const {
  const SparseVolume& v = grid_->volume;
  const SparseVoxelizeReport& s = grid_->report;
  const double lattice = double(v.geometry().sample_count());
  const double share = lattice > 0.0 ? double(v.stored_sample_count()) / lattice : 0.0;
  const nlohmann::json j = {{"stored_samples", v.stored_sample_count()}, {"lattice_samples", v.geometry().sample_count()},
                            {"stored_share", share}, {"leaves", v.leaf_count()}, {"memory_bytes", v.memory_bytes()},
                            {"blocks", s.blocks}, {"active_blocks", s.active_blocks},
                            {"discarded_by_bounds", s.by_bounds}, {"discarded_by_lipschitz", s.by_lipschitz},
                            {"discarded_by_sampling", s.by_sampling}, {"field_evaluations", s.field_evaluations}};
  r.add("sparse", j,
        std::to_string(v.stored_sample_count()) + " of " + std::to_string(v.geometry().sample_count()) + " samples stored (" +
            format_number(100.0 * share, 3) + "%), " + std::to_string(s.active_blocks) + " of " + std::to_string(s.blocks) +
            " blocks active; discarded by bounds " + std::to_string(s.by_bounds) + ", Lipschitz " + std::to_string(s.by_lipschitz) +
            ", sampling " + std::to_string(s.by_sampling) + "; " + format_number(double(v.memory_bytes()) / 1048576.0, 3) + " MiB");
}

}  // namespace isomesh::cli
