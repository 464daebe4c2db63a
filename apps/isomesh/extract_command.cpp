// isomesh extract INPUT [--iso V] [--method NAME] [--resolution N | --voxel-size H]
//                 -o OUT.{ply,obj,stl,off,vtp} [--stats FILE.json] [--threads T] [--ascii]
//                 [--vertex-rule separated|raw] [--nan-as outside|inside] [--inf-as sign|outside|inside]
#include "extract_command.h"

#include "distributed_extraction.h"
#include "memory_size.h"
#include "peak_memory.h"
#include "mpi_session.h"
#include "streamed_extraction.h"
#include "isomesh/io/slab_reader.h"
#include "isomesh/io/streamed_mesh_writer.h"

#include <sys/resource.h>

#include "command_summaries.h"

#include "non_finite_options.h"
#include "component_options.h"
#include "grid_options.h"
#include "option_checks.h"
#include "progress.h"
#include "volume_options.h"
#include "report.h"
#include "resolution_goal.h"
#include "sparse_input.h"
#include "threshold_choice.h"

#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/io/output_file.h"
#include "isomesh/io/input_source.h"
#include "isomesh/io/mesh_writer.h"
#include "isomesh/io/openvdb_volume.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesh/simplification.h"
#include "isomesh/mesh/surface_refinement.h"
#include "isomesh/mesh/tri_mesh.h"
#include "isomesh/mesher/method.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

namespace isomesh::cli {
namespace {

// An error bound as given: a number of voxels, or of world units with "mm".
struct ErrorBound {
  double value = 0.0;
  bool world = false;
};

std::optional<ErrorBound> parse_error_bound(std::string text) {
  ErrorBound b;
  if (text.size() > 2 && text.compare(text.size() - 2, 2, "mm") == 0) {
    b.world = true;
    text.resize(text.size() - 2);
  }
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), b.value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(b.value) || b.value < 0.0 ||
      b.value > 1e6)
    return std::nullopt;
  return b;
}

struct ExtractArgs {
  std::string input;
  std::optional<double> iso;
  std::string method = "mc";
  GridArgs grid;
  ResolutionGoalArgs goal;  // --tolerance / --max-triangles choose the resolution
  VolumeArgs volume;
  std::string output;
  std::string format;  // else from the output's extension
  std::string stats;
  bool ascii = false;
  bool quiet = false;
  NonFiniteArgs non_finite;
  // Output refinement, in this order (each optional):
  bool refine = false;         // vertices onto a procedural field's exact surface
  int smooth = 0;              // Taubin iterations (volume restored)
  std::string max_error = "0";  // decimate within this Hausdorff bound: voxels, or world units as "0.2mm"
  std::string save_volume;     // also write the meshed volume as .vdb
  ComponentArgs components;
  bool sparse = false;         // scenes: voxelize and mesh only the band around iso
  bool pieces = false;         // under mpirun: VTK's parallel pieces (.pvtp and a .vtp per rank)
  std::string memory_limit;    // stream the volume in slabs within this many bytes ("2G")
  Index slab_height = 0;       // cell layers per streamed slab (0: from the memory limit)
};

// The input file's bytes (0 for scenes and folders), for the reading rate.
double input_bytes(const std::string& input) {
  std::error_code ec;
  const std::uintmax_t n = std::filesystem::file_size(input, ec);
  return ec ? 0.0 : double(n);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string yes_no(bool b) { return b ? "yes" : "no"; }

// The surface's figures, in the order every extract path reports them:
// area, volume (an open mesh encloses nothing: its triangles' signed volume
// depends on where the origin is, so it is given as such), signed_volume,
// components, euler, boundary_edges. `unit`: "mm" on scans, else "".
struct SurfaceFigures {
  double area = 0.0, volume = 0.0;
  bool closed = false;
  std::uint64_t boundary_edges = 0, components = 0;
  long long euler = 0;
};
void add_surface_figures(Report& r, const SurfaceFigures& s, const std::string& unit) {
  r.add("area", s.area, format_number(s.area, 8) + (unit.empty() ? "" : " " + unit + "²"));
  const std::string volume_text = format_number(s.volume, 8) + (unit.empty() ? "" : " " + unit + "³");
  if (s.closed)
    r.add("volume", s.volume, volume_text);
  else
    r.add("volume", nullptr,
          "not defined: the mesh is open (" + std::to_string(s.boundary_edges) +
              (s.boundary_edges == 1 ? " boundary edge" : " boundary edges") + "); its triangles' signed volume is " + volume_text);
  r.add_json("signed_volume", s.volume);
  r.add("components", s.components);
  r.add("euler", s.euler);
  r.add("boundary_edges", s.boundary_edges);
}

// The length unit of a volume file's positions: "mm" in a patient frame.
std::string file_unit(const VolumeInfo& info) { return info.frame.empty() || info.frame == "index" ? "" : "mm"; }

// ---- streamed: --memory-limit, or a volume too big for the memory free ------

struct StreamPlan {
  std::unique_ptr<SlabReader> reader;
  VolumeInfo info;
  std::uint64_t limit = 0;
  bool automatic = false;
};

// What the in-core run would hold at least: the samples as floats or as
// stored, the inside mask, and a mesh of about one triangle per 20 samples.
std::uint64_t in_core_estimate(const GridGeometry& g) { return g.sample_count() * 6; }

// The options a streamed run cannot honour (each needs the whole volume or
// the whole mesh), named for the message; empty if none.
std::string stream_conflicts(const ExtractArgs& args, MeshFormat format) {
  std::vector<std::string> c;
  if (!args.iso) c.push_back("no --iso (the default threshold is computed from the whole volume)");
  if (args.sparse) c.push_back("--sparse");
  if (args.goal.requested()) c.push_back("--tolerance/--max-triangles");
  if (!args.volume.roi.empty()) c.push_back("--roi");
  if (args.volume.downsample != 1) c.push_back("--downsample");
  if (!args.save_volume.empty()) c.push_back("--save-volume");
  if (args.components.filter().active()) c.push_back("--keep-largest/--min-component");
  if (args.refine) c.push_back("--refine");
  if (args.smooth > 0) c.push_back("--smooth");
  if (args.max_error != "0" && parse_error_bound(args.max_error)->value > 0.0) c.push_back("--max-error");
  if (!args.non_finite.nan_as.empty() || !args.non_finite.inf_as.empty()) c.push_back("--nan-as/--inf-as");
  if (!args.pieces && !StreamedMeshWriter::can_stream(format))
    c.push_back("a " + std::filesystem::path(args.output).extension().string() + " output (PLY, OBJ and STL are written as made)");
  if (mpi_world().size > 1 && !args.pieces && format != MeshFormat::ply)
    c.push_back("a non-PLY output (the ranks' shared file is binary PLY; --pieces writes VTK's pieces)");
  if (written_in_place(args.output)) c.push_back("an output that is a device, a pipe or standard output");
  std::string out;
  for (const std::string& x : c) out += (out.empty() ? "" : ", ") + x;
  return out;
}

std::optional<StreamPlan> stream_plan(const ExtractArgs& args, MeshFormat format) {
  // Under mpirun with several ranks the work is shared: streamed by nature.
  const bool asked = !args.memory_limit.empty() || args.slab_height > 0 || mpi_world().size > 1 || args.pieces;
  StreamPlan plan;
  if (!args.memory_limit.empty()) {
    const auto limit = parse_memory_size(args.memory_limit);
    if (!limit) throw InputError("--memory-limit: '" + args.memory_limit + "' is not a size (e.g. 2G, 512M, 1000000)");
    plan.limit = *limit;
  }
  const bool file = args.volume.raw_dims.empty() ? is_volume_path(args.input) && !std::filesystem::is_directory(args.input)
                                                 : true;
  if (!file) {
    if (asked) throw InputError("--memory-limit: " + args.input + " is not a volume file (scenes and DICOM folders are made whole)");
    return std::nullopt;
  }
  plan.reader = SlabReader::open(args.input, args.volume.read_options(), &plan.info);
  if (!plan.reader) {
    if (asked)
      throw InputError("--memory-limit: " + args.input + " cannot be read in slabs (raw, NRRD, NIfTI and MetaImage files can; " +
                       volume_file_extension(args.input) + " files are read whole)");
    return std::nullopt;
  }
  const GridGeometry& g = plan.reader->geometry();
  if (!asked) {
    const auto free = available_memory();
    if (!free || in_core_estimate(g) < *free) return std::nullopt;
    plan.limit = *free / 2;
    plan.automatic = true;
  }
  const std::string conflicts = stream_conflicts(args, format);
  if (!conflicts.empty()) {
    if (mpi_world().size > 1) throw InputError("extract under mpirun: a mesh shared between ranks cannot have " + conflicts);
    if (!plan.automatic) throw InputError("--memory-limit: a streamed mesh cannot have " + conflicts);
    std::cerr << "isomesh extract: warning: the volume (" << memory_size_text(in_core_estimate(g))
              << " in memory) may not fit in the " << memory_size_text(*available_memory())
              << " free; it is read whole, since streaming it (--memory-limit) cannot have " << conflicts << "\n";
    return std::nullopt;
  }
  if (mpi_world().size > 1 && args.ascii && !args.pieces)
    throw InputError("extract under mpirun: the shared file is binary PLY (no --ascii)");
  if (plan.limit == 0) plan.limit = available_memory().value_or(std::uint64_t(1) << 31) / 2 / std::uint64_t(mpi_world().size);
  return plan;
}

// The slabs get what the process does not hold already (its code, the
// libraries, 64 MiB of buffers), less a fifth: measured peaks at 1 GiB were
// 7% above the limit without it (docs/large-volumes.md).
SlabPlan slab_plan(const ExtractArgs& args, const StreamPlan& plan) {
  SlabPlan slabs;
  slabs.height = args.slab_height;
  const std::uint64_t held = resident_bytes() + (std::uint64_t(64) << 20);
  slabs.memory_limit = plan.limit > held ? (plan.limit - held) / 5 * 4 : plan.limit / 4;
  slabs.sample_bytes = plan.reader->sample_bytes();
  return slabs;
}

void run_distributed_extract(const ExtractArgs& args, StreamPlan& plan, MeshMethod method) {
  const MpiWorld& world = mpi_world();
  ThreadLimit limit(args.grid.threads);
  const GridGeometry g = plan.reader->geometry();
  const SlabPlan slabs = slab_plan(args, plan);
  MeshOptions mopt = args.grid.mesh_options();
  mopt.progress = {};
  const auto t0 = std::chrono::steady_clock::now();
  DistributedFigures f;
  try {
    f = extract_distributed(*plan.reader, args.input, *args.iso, method, mopt, slabs, args.output, true, args.pieces);
  } catch (const RankFailed&) {
    std::exit(2);  // another rank failed and said why
  }
  if (world.rank != 0) return;
  const double wall = seconds_since(t0);
  Report r;
  r.add("input", args.input, args.input + " (volume file, shared between " + std::to_string(world.size) + " ranks)");
  add_grid(r, g);
  add_volume_file(r, plan.info);
  r.add("method", args.method);
  r.add("iso", *args.iso, format_number(*args.iso, 9));
  nlohmann::json ranks = nlohmann::json::array();
  std::string lines;
  for (const RankFigures& k : f.ranks) {
    ranks.push_back({{"rank", k.rank}, {"layers", {k.z0, k.z1}}, {"slabs", k.slabs}, {"bytes_read", k.bytes_read},
                     {"vertices", k.vertices}, {"triangles", k.triangles}, {"bytes_written", k.bytes_written},
                     {"bytes_sent", k.bytes_sent},
                     {"seconds", {{"read", k.read_seconds}, {"mesh", k.mesh_seconds}, {"write", k.write_seconds}, {"wait", k.wait_seconds}}}});
    lines += "\n  rank " + std::to_string(k.rank) + ": cell layers " + std::to_string(k.z0) + ".." + std::to_string(k.z1) + ", " +
             memory_size_text(k.bytes_read) + " read, " + memory_size_text(k.bytes_sent) + " sent, " +
             std::to_string(k.triangles) + " triangles, read " +
             format_number(k.read_seconds, 3) + " s, mesh " + format_number(k.mesh_seconds, 3) + " s, write " +
             format_number(k.write_seconds, 3) + " s, wait " + format_number(k.wait_seconds, 3) + " s";
  }
  r.add("ranks", world.size, std::to_string(world.size) + " (slabs along z, one per rank)" + lines);
  r.add_json("rank_figures", ranks);
  r.add("vertices", f.vertices);
  r.add("triangles", f.triangles);
  r.add("seconds", {{"wall", wall}}, "wall " + format_number(wall, 3));
  add_surface_figures(r, {f.area, f.volume, f.closed(), f.boundary_edges, f.components, f.euler}, file_unit(plan.info));
  r.add("non_manifold_edges", f.non_manifold_edges);
  r.add("closed", f.closed(), yes_no(f.closed()));
  r.add("output", args.output + (args.pieces ? " (with " + piece_path(args.output, 0).filename().string() + " .. " +
                                                   piece_path(args.output, world.size - 1).filename().string() + ")"
                                             : ""));
  if (!args.quiet) r.print(summary_stream({args.output, args.stats}));
  if (!args.stats.empty()) r.save(args.stats);
}

void run_streamed_extract(const ExtractArgs& args, StreamPlan& plan, MeshMethod method, MeshFormat format) {
  if (mpi_world().size > 1 || args.pieces) return run_distributed_extract(args, plan, method);
  ThreadLimit limit(args.grid.threads);
  ProgressLine progress("extract", args.quiet);
  const GridGeometry g = plan.reader->geometry();
  const SlabPlan slabs = slab_plan(args, plan);
  const double iso = *args.iso;
  MeshOptions mopt = args.grid.mesh_options();
  mopt.progress = {};
  MeshWriteOptions wopt;
  wopt.ascii = args.ascii;
  wopt.format = format;
  const StreamedFigures f = extract_streamed(*plan.reader, args.input, iso, method, mopt, slabs, args.output, format, wopt,
                                             progress.phase("meshing slabs", 1.0, ""));
  progress.done();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const std::uint64_t peak = std::uint64_t(usage.ru_maxrss) * 1024;

  Report r;
  r.add("input", args.input, args.input + " (volume file, read in slabs)");
  add_grid(r, g);
  add_volume_file(r, plan.info);
  r.add("method", args.method);
  r.add("iso", iso, format_number(iso, 9));
  r.add("vertex_rule", {{"raw", args.grid.raw()}, {"min_edge_fraction", mopt.min_edge_fraction}},
        args.grid.raw() ? "raw (--vertex-rule raw)" : "vertices kept " + format_number(mopt.min_edge_fraction) + " of an edge from samples");
  r.add("streamed",
        {{"memory_limit", plan.limit}, {"automatic", plan.automatic}, {"slab_height", f.slab_height}, {"slabs", f.slabs},
         {"bytes_read", f.bytes_read}, {"peak_resident_bytes", peak}},
        std::string(plan.automatic ? "automatically (the volume would not fit in the memory free): " : "") + std::to_string(f.slabs) +
            " slabs of " + (args.slab_height > 0 ? "" : "up to ") + std::to_string(f.slab_height) + " cell layers within " + memory_size_text(plan.limit) + ", " +
            memory_size_text(f.bytes_read) + " read, peak resident " + memory_size_text(peak));
  r.add("vertices", f.vertices);
  r.add("triangles", f.triangles);
  r.add("seconds", {{"read", f.read_seconds}, {"mesh", f.mesh_seconds}, {"write", f.write_seconds}},
        "read " + format_number(f.read_seconds, 3) + ", mesh " + format_number(f.mesh_seconds, 3) + ", write " +
            format_number(f.write_seconds, 3));
  add_surface_figures(r, {f.area, f.volume, f.closed(), f.boundary_edges, f.components, f.euler}, file_unit(plan.info));
  r.add("non_manifold_edges", f.non_manifold_edges);
  r.add("closed", f.closed(), yes_no(f.closed()));
  r.add("output", args.output);
  if (!args.quiet) r.print(summary_stream({args.output, args.stats}));
  if (!args.stats.empty()) r.save(args.stats);
}

void run_extract(const ExtractArgs& args) {
  // Check everything that can be checked before the long work starts.
  note_input_file(args.input);
  std::optional<MeshFormat> format = mesh_format_for(args.output);
  if (args.pieces) {
    // VTK's parallel polydata: the .pvtp names one .vtp per rank.
    if (std::filesystem::path(args.output).extension() != ".pvtp")
      throw InputError("--pieces: the output names the pieces: give OUT.pvtp (each rank writes OUT_<rank>.vtp beside it)");
    if (!mpi_world().started) throw InputError("--pieces: one piece per rank, under mpirun (mpirun -np N isomesh extract ...)");
    format = MeshFormat::vtp;
  }
  if (!args.format.empty()) {
    format = mesh_format_named(args.format);
    if (!format) throw InputError("--format: unknown mesh format '" + args.format + "' (use " + mesh_format_list() + ")");
  } else if (!format) {
    throw InputError(output_name(args.output) + ": unknown mesh format '" + std::filesystem::path(args.output).extension().string() +
                     "' (use " + mesh_format_list() + (written_in_place(args.output) ? ", or --format" : "") + ")");
  }
  check_mesh_format_writable(*format);
  check_output(args.output);
  if (!args.stats.empty()) check_output(args.stats);
  if (!args.save_volume.empty()) {
    if (std::filesystem::path(args.save_volume).extension() != ".vdb")
      throw InputError(args.save_volume + ": --save-volume writes OpenVDB files (.vdb)");
    check_openvdb_output(args.save_volume);
  }
  if (args.smooth < 0 || args.smooth > 10000) throw InputError("--smooth: the number of iterations must lie in 0..10000");
  if (args.iso && !std::isfinite(*args.iso)) throw InputError("--iso: the threshold must be a finite number");
  check_distinct_outputs({{"-o", args.output}, {"--stats", args.stats}, {"--save-volume", args.save_volume}});
  const MeshMethod method = mesh_method_from_name(args.method);
  std::optional<StreamPlan> plan;
  try {
    plan = stream_plan(args, *format);
  } catch (const InputError&) {
    // Under mpirun every rank meets the same bad input here: rank 0 says it.
    if (mpi_world().size > 1 && mpi_world().rank != 0) std::exit(2);
    throw;
  }
  if (plan) return run_streamed_extract(args, *plan, method, *format);
  if (mpi_world().size > 1) throw InputError("extract under mpirun: " + args.input + " is meshed whole; give a raw, NRRD, NIfTI or MetaImage file");
  ThreadLimit limit(args.grid.threads);
  ProgressLine progress("extract", args.quiet);

  // With a goal the search voxelizes at the resolutions it tries: load the
  // scene on a token grid only.
  const bool goal = args.goal.requested();
  if (goal && args.sparse) throw InputError("--sparse: cannot be combined with --tolerance or --max-triangles");
  if (goal && (!args.volume.roi.empty() || args.volume.downsample != 1))
    throw InputError("--tolerance, --max-triangles: take no --roi or --downsample (the search picks the grid)");
  if (args.sparse && (!args.volume.roi.empty() || args.volume.downsample != 1 || !args.volume.raw_dims.empty() ||
                      !args.volume.grid.empty() || !args.non_finite.nan_as.empty() || !args.non_finite.inf_as.empty()))
    throw InputError("--sparse: takes no volume-file options (--roi, --downsample, --raw-dims, --grid, --nan-as, --inf-as)");
  // The dense grid must fit before a sample is made (the search and --sparse size their own).
  if (!goal && !args.sparse) args.grid.check_scene_grid(args.input, args.volume.read_options());
  std::optional<SparseInput> sparse;
  if (args.sparse) sparse.emplace(load_sparse_input(args.input, args.grid.voxelize(), args.iso, args.quiet));
  // Integer scans are meshed at their stored type (no float copy) unless an
  // option works on floats: a region, downsampling, saving the volume.
  const bool keep_stored_type = args.volume.roi.empty() && args.volume.downsample == 1 && args.save_volume.empty();
  ReadOptions read = args.volume.read_options();
  if (!sparse && !goal) read.progress = progress.phase("reading", input_bytes(args.input), "B");
  LoadedInput in = sparse ? std::move(sparse->input)
                          : load_input(args.input, goal ? VoxelizeOptions{4, 0.0} : args.grid.voxelize(), read, keep_stored_type);
  std::optional<ResolutionChoice> searched;
  double search_seconds = 0.0;
  if (goal) {
    if (!in.scene)
      throw InputError(args.input + ": --tolerance and --max-triangles choose a procedural scene's resolution; " +
                       "this is a volume file (use --downsample or --max-error)");
    const auto t0 = std::chrono::steady_clock::now();
    searched = mesh_to_goal(args.goal, *in.scene, args.iso.value_or(in.scene->iso), method, args.grid.mesh_options(), args.quiet);
    search_seconds = seconds_since(t0);
    in.volume = std::move(searched->volume);
  }
  if (!sparse) args.volume.reduce(in);
  const GridGeometry grid = sparse ? sparse->geometry() : in.geometry();
  if (args.refine && !in.scene)
    throw InputError("--refine: " + args.input + " is not a procedural scene: there is no exact surface to refine onto");
  const ValueRange range = sparse ? sparse->range() : in.range();
  const NonFinitePlan non_finite = plan_non_finite(args.input, in.volume, range, args.non_finite);

  const ChosenThreshold chosen = choose_threshold(args.iso, in);
  const double iso = chosen.iso;
  if (sparse) {
    // The range is the band's, not the scene's: no warning from it.
    if (!sparse->has_active_blocks())
      std::cerr << "isomesh extract: warning: no block of the lattice holds threshold " << iso << ": the mesh is empty\n";
  } else if (!range.has_finite || iso < double(range.min) || iso > double(range.max))
    std::cerr << "isomesh extract: warning: threshold " << iso << " lies outside the value range ["
              << range.min << ", " << range.max << "]: the mesh is empty\n";
  else if (range.min == range.max && !non_finite.found.any())
    std::cerr << "isomesh extract: warning: the volume is constant (" << range.min
              << "), all inside at this threshold: the mesh is empty\n";

  auto t = std::chrono::steady_clock::now();
  non_finite.apply(in.volume, iso);
  const double replace_seconds = seconds_since(t);

  MeshOptions mopt = args.grid.mesh_options();
  if (!sparse) mopt.progress = progress.phase("meshing", double(grid.sample_count()), "samples");
  t = std::chrono::steady_clock::now();
  // The search's mesh is of these very samples unless non-finite ones were replaced.
  const bool searched_mesh = searched && !non_finite.rule;
  IndexedMesh indexed = searched_mesh ? std::move(searched->mesh)
                        : sparse      ? sparse->mesh(iso, method, mopt)
                        : in.stored   ? extract_isosurface(*in.stored, iso, method, mopt)
                                      : extract_isosurface(in.volume, iso, method, mopt);
  const double mesh_seconds = searched_mesh ? search_seconds : seconds_since(t);
  // The samples are not needed past meshing unless they are saved: their
  // memory goes back before the figures and the write.
  if (args.save_volume.empty() && !sparse) {
    in.stored.reset();
    in.volume = DenseVolume();
  }

  // Dropped pieces go first: no later step spends time on them.
  t = std::chrono::steady_clock::now();
  const ComponentFilter keep = args.components.filter();
  const ComponentFilterReport pieces = keep.active() ? filter_components(indexed, keep) : ComponentFilterReport{};
  const double pieces_seconds = seconds_since(t);

  // Refinement steps, each reported; the figures below are of the final mesh.
  const Vec3 h = grid.spacing;
  const double voxel = std::max({h.x, h.y, h.z});
  const ErrorBound max_error = *parse_error_bound(args.max_error);  // checked by the option's validator
  const double max_error_world = max_error.world ? max_error.value : max_error.value * voxel;
  nlohmann::json post = nlohmann::json::object();
  std::string post_line;
  t = std::chrono::steady_clock::now();
  if (args.refine) {
    const RefineReport rr = refine_to_surface(indexed, *in.scene->field, iso, {4, voxel});
    post["refine"] = {{"moved", rr.moved}, {"kept_too_far", rr.kept_too_far}, {"kept_would_flip", rr.kept_would_flip}};
    post_line += "refined: " + std::to_string(rr.moved) + " vertices onto the surface, " +
                 std::to_string(rr.kept_too_far + rr.kept_would_flip) + " kept";
  }
  // The half-edge mesh only where smoothing or decimation need its connectivity.
  std::optional<TriMesh> mesh;
  if (args.smooth > 0 || max_error.value > 0.0) mesh = to_trimesh(indexed);
  if (args.smooth > 0) {
    taubin_smooth(*mesh, args.smooth);
    post["smooth"] = args.smooth;
    post_line += std::string(post_line.empty() ? "" : "; ") + "Taubin " + std::to_string(args.smooth) + " iterations";
  }
  if (max_error.value > 0.0) {
    const std::size_t before = mesh->n_faces();
    decimate(*mesh, {max_error_world, 0});
    post["decimate"] = {{"max_error_voxels", max_error_world / voxel}, {"max_error", max_error_world}, {"triangles_before", before}};
    post_line += std::string(post_line.empty() ? "" : "; ") + "decimated " + std::to_string(before) + " -> " +
                 std::to_string(mesh->n_faces()) + " triangles within " + format_number(max_error_world / voxel) + " voxel (" +
                 format_number(max_error_world) + " world units)";
  }
  const bool post_processed = args.refine || args.smooth > 0 || max_error.value > 0.0;
  if (mesh) indexed = to_indexed(*mesh);
  const double post_seconds = seconds_since(t);

  t = std::chrono::steady_clock::now();
  const MeshMeasures m = measure_mesh(indexed, progress.phase("measuring", double(indexed.triangles.size()), "triangles"));
  const double measure_seconds = seconds_since(t);

  t = std::chrono::steady_clock::now();
  // The samples as meshed (after --roi, --downsample and any --nan-as/--inf-as replacement).
  if (!args.save_volume.empty()) {
    if (sparse)
      sparse->save(args.save_volume);  // the sparse grid itself
    else
      write_openvdb(args.save_volume, in.volume);
  }
  MeshWriteOptions wopt;
  wopt.ascii = args.ascii;
  wopt.format = format;
  wopt.progress = progress.phase("writing", double(indexed.positions.size() + indexed.triangles.size()), "vertices and triangles");
  write_mesh(args.output, indexed, wopt);
  const double write_seconds = seconds_since(t);
  progress.done();

  Report r;
  add_input(r, in, grid);
  if (sparse) sparse->add_to(r);
  r.add("value_range", {range.min, range.max}, "[" + format_number(range.min) + ", " + format_number(range.max) + "]");
  non_finite.report(r);
  r.add("method", args.method);
  r.add("iso", iso, format_number(iso, 9) + chosen.note);
  r.add("vertex_rule", {{"raw", args.grid.raw()}, {"min_edge_fraction", mopt.min_edge_fraction}},
        args.grid.raw() ? "raw (--vertex-rule raw): a sample equal to iso is inside and vertices may sit on it "
                   "(coincident vertices, zero-area triangles)"
                 : "a sample equal to iso is inside; vertices kept " + format_number(mopt.min_edge_fraction) +
                       " of an edge from samples (no coincident vertices, no zero-area triangles)");
  if (searched) add_resolution_search(r, args.goal, *searched);
  add_component_report(r, args.components, pieces, length_unit(in));
  if (post_processed) r.add("refinement", post, post_line);
  r.add("vertices", m.vertices);
  r.add("triangles", m.triangles);
  const std::string load_key = in.kind == InputKind::volume_file ? "read" : "voxelize";
  nlohmann::json seconds = {{load_key, in.seconds}};
  std::string seconds_line = load_key + " " + format_number(in.seconds, 3);
  if (non_finite.rule) {
    seconds["replace"] = replace_seconds;
    seconds_line += ", replace " + format_number(replace_seconds, 3);
  }
  seconds["mesh"] = mesh_seconds;
  if (keep.active()) seconds["pieces"] = pieces_seconds;
  // Named by the steps that ran (refine, smooth, decimate), not all called "refine".
  std::string post_steps;
  for (const auto& [ran, name] : {std::pair{args.refine, "refine"}, std::pair{args.smooth > 0, "smooth"}, std::pair{max_error.value > 0.0, "decimate"}})
    if (ran) post_steps += (post_steps.empty() ? "" : "+") + std::string(name);
  if (post_processed) seconds[post_steps] = post_seconds;
  seconds["measure"] = measure_seconds;
  seconds["write"] = write_seconds;
  seconds_line += ", mesh " + format_number(mesh_seconds, 3) +
                  (keep.active() ? ", pieces " + format_number(pieces_seconds, 3) : "") + (post_processed ? ", " + post_steps + " " + format_number(post_seconds, 3) : "") +
                  ", measure " + format_number(measure_seconds, 3) +
                  ", write " + format_number(write_seconds, 3);
  r.add("seconds", seconds, seconds_line);
  // Scans are in millimetres; scenes and other volumes in their own units.
  const std::string unit = length_unit(in);
  add_surface_figures(r, {m.area, m.volume, m.closed(), m.boundary_edges, m.components, m.euler}, unit);
  r.add("boundary_loops", m.boundary_loops);
  r.add("non_manifold_edges", m.non_manifold_edges);
  r.add("degenerate_triangles", m.degenerate_triangles);
  r.add("coincident_vertices", m.coincident_vertices);
  r.add("closed", m.closed(), yes_no(m.closed()));
  r.add("manifold", m.manifold(), yes_no(m.manifold()));
  r.add("oriented", m.oriented(), yes_no(m.oriented()));
  r.add("output", args.output + (args.save_volume.empty() ? "" : ", volume " + args.save_volume));
  if (!args.quiet) r.print(summary_stream({args.output, args.stats}));
  if (!args.stats.empty()) r.save(args.stats);
}

}  // namespace

void add_extract_command(CLI::App& app) {
  auto args = std::make_shared<ExtractArgs>();
  CLI::App* cmd = app.add_subcommand("extract", command_description("extract"));
  cmd->footer(std::string(
      "INPUT is a built-in scene name, a scene file (.json) or a volume file.\n") + volume_help + std::string(
      "Inside is where the value is at or above the threshold; distance fields are stored\n"
      "negated, so --iso 0 is their surface. A threshold outside the value range gives an\n"
      "empty mesh and a warning; so does a constant volume (all inside or all outside).\n"
      "Samples equal to the threshold are inside; by default every vertex is kept at least\n"
      "1e-6 of an edge from the samples, so the mesh has no coincident vertices and no\n"
      "zero-area triangles and stays closed where the surface stays inside the volume;\n"
      "--vertex-rule raw keeps the vertices where interpolation puts them (on such samples).\n") +
      non_finite_help +
      "\nOutput formats by extension: .ply and .stl binary (text with --ascii), .obj and .off\n"
      "text, .vtp VTK XML polydata (binary, text with --ascii).\n"
      "Outputs are written under a temporary name in their folder, synced to disk (unless\n"
      "--no-sync) and renamed into place: a failed or interrupted run leaves no partial file\n"
      "and an existing one untouched. Devices, FIFOs and '-' are written directly.\n"
      "Exit codes: 0 ok, 2 bad input or option or unwritable output, 1 failed write (disk full)\n"
      "or internal failure, 128 + N when stopped by signal N (130 SIGINT, 143 SIGTERM).");
  cmd->add_option("input", args->input, "Scene name, scene file (.json) or volume file")->required()->check(non_empty());
  cmd->add_option("--iso", args->iso, "Threshold (default: the scene's, or a volume's Otsu threshold, as `info` suggests)")->check(finite_real());
  cmd->add_option("--method", args->method, "Meshing method: " + join_names(mesh_method_names()))
      ->check(CLI::IsMember(mesh_method_names()))
      ->capture_default_str();
  add_grid_options(*cmd, args->grid);
  add_resolution_goal_options(*cmd, args->goal);
  add_component_options(*cmd, args->components);
  add_volume_options(*cmd, args->volume);
  cmd->add_option("-o,--output", args->output,
                  "Output mesh file (.ply, .obj, .stl, .off, .vtp); '-' is standard output (with --format; the summary then "
                  "goes to stderr)")
      ->required()
      ->check(non_empty());
  cmd->add_option("--format", args->format, "Mesh format when the output's name does not say it: " + mesh_format_list())->check(non_empty());
  cmd->add_option("--stats", args->stats, "Also write the printed figures as JSON to this file")->check(non_empty());
  add_non_finite_options(*cmd, args->non_finite);
  cmd->add_flag("--refine", args->refine,
                "Scenes only: move every vertex onto the field's exact surface (Newton steps along the gradient; "
                "topology and orientation kept)");
  cmd->add_option("--smooth", args->smooth, "Taubin smoothing iterations (lambda 0.5, mu -0.53; the enclosed volume is restored)")
      ->check(whole_in(0, 10000))
      ->capture_default_str();
  cmd->add_option("--max-error", args->max_error,
                  "Decimate (OpenMesh's quadric decimater) keeping the original vertices within this bound of the result: "
                  "voxels (0.5), or world units with mm (0.2mm); closed manifold meshes stay so (0: no decimation)")
      ->check(CLI::Validator(
          [](const std::string& t) {
            return parse_error_bound(t) ? std::string() : "voxels (0.5) or world units (0.2mm), 0 or more, not '" + t + "'";
          },
          "E[mm]"))
      ->capture_default_str();
  cmd->add_option("--save-volume", args->save_volume, "Also write the meshed samples as an OpenVDB file (.vdb, one FloatGrid)")
      ->check(non_empty());
  cmd->add_flag("--sparse", args->sparse,
                "Scenes only: voxelize only the blocks of 8^3 samples where the surface can be (proven from the field's "
                "bounds, its Lipschitz bound or the block's samples) into an OpenVDB grid and mesh those; the same mesh as "
                "without it, in another vertex order. With --save-volume, saves the sparse grid");
  cmd->add_option("--memory-limit", args->memory_limit,
                  "Read a raw, NRRD, NIfTI or MetaImage volume in slabs and write the mesh as it is made, within this much memory (2G, 512M); "
                  "the same output as without it. Chosen by itself when the volume would not fit in the memory free. Needs "
                  "--iso and a .ply, .obj or .stl output")
      ->check(non_empty());
  cmd->add_option("--slab-height", args->slab_height,
                  "With --memory-limit (or alone): cell layers per slab (default: as many as the limit allows)")
      ->check(whole_in(1, 1 << 30));
  cmd->add_flag("--pieces", args->pieces,
                "Under mpirun: write VTK's parallel pieces instead of one file: OUT.pvtp naming OUT_<rank>.vtp, one per rank "
                "(ParaView opens them as one dataset)");
  cmd->add_flag("--ascii", args->ascii, "Write text PLY/STL instead of binary");
  cmd->add_flag("--quiet,-q", args->quiet, "Do not print the summary");
  cmd->callback([args] { run_extract(*args); });
}

}  // namespace isomesh::cli
