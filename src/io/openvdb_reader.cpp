// OpenVDB reader: OpenVDB's io::Stream, densified with
// tools::copyToDense into the project's x-fastest DenseVolume.
//
// OpenVDB trusts its input: a damaged or truncated file makes it read
// lengths and counts from garbage, allocate gigabytes, loop for minutes or
// crash. So the file is read in a child process (fork) with bounded memory
// and CPU time (detail::ReadingChild), which sends the dense box back through a pipe; whatever goes
// wrong there ends as one InputError line here.
#include "isomesh/io/openvdb_volume.h"

#include "isomesh/core/error.h"

#include "volume_file.h"
#include "reading_child.h"

#include <openvdb/io/File.h>
#include <openvdb/io/Stream.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Count.h>
#include <openvdb/tools/Dense.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define ISOMESH_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ISOMESH_ASAN 1
#endif
#endif

namespace isomesh {
namespace fs = std::filesystem;
namespace {

constexpr std::uint64_t kMaxDenseSamples = std::uint64_t(1) << 33;
// Index axes whose directions' cosine is below this count as orthogonal.
constexpr double kOrthogonalTolerance = 1e-8;

using detail::fail;
using detail::regular_file_size;

void check_regular_file(const fs::path& path) {
  if (regular_file_size(path, path, "") == 0) fail(path, "empty file");
}

// OpenVDB's messages (and names in damaged files) can span lines or hold
// any byte; the project's messages are one short line of text.
std::string one_line(const std::string& s, std::size_t max = 300) {
  std::string out;
  for (char c : s.substr(0, max)) out += (static_cast<unsigned char>(c) < 32 || c == 127) ? ' ' : c;
  if (s.size() > max) out += "...";
  return out;
}

std::string quoted(const std::string& name) { return "'" + one_line(name, 60) + "'"; }

// "density (float), v (vec3s)", at most ten.
std::string grid_list(const openvdb::GridPtrVec& grids) {
  if (grids.empty()) return "the file holds no grids";
  std::string out = "the file holds ";
  for (std::size_t i = 0; i < grids.size() && i < 10; ++i) {
    if (i) out += ", ";
    out += quoted(grids[i]->getName()) + " (" + one_line(grids[i]->valueType(), 40) + ")";
  }
  if (grids.size() > 10) out += " and " + std::to_string(grids.size() - 10) + " more";
  return out;
}

bool is_float_grid(const openvdb::GridBase& g) {
  return g.isType<openvdb::FloatGrid>() || g.isType<openvdb::DoubleGrid>();
}

// Geometry of the dense box `bbox` of a grid with transform `xf`.
GridGeometry box_geometry(const fs::path& path, const std::string& name, const openvdb::math::Transform& xf,
                          const openvdb::CoordBBox& bbox) {
  if (!xf.isLinear()) fail(path, "grid " + name + " has a non-linear transform (" + xf.mapType() + ")");
  // World = index * M (row vectors): row r of M is index axis r's world step.
  const openvdb::Mat4d m = xf.baseMap()->getAffineMap()->getConstMat4();
  GridGeometry g;
  for (int r = 0; r < 3; ++r) {
    const Vec3 step(m(r, 0), m(r, 1), m(r, 2));
    const double length = glm::length(step);
    if (!(length > 0.0) || !std::isfinite(length)) fail(path, "grid " + name + " has a degenerate transform");
    g.spacing[r] = length;
    g.axes[r] = step / length;
  }
  for (int r = 0; r < 3; ++r) {
    const int s = (r + 1) % 3;
    if (std::abs(glm::dot(g.axes[r], g.axes[s])) > kOrthogonalTolerance)
      fail(path, "grid " + name + "'s transform shears the index axes (isomesh grids need orthogonal axes)");
  }
  const openvdb::Vec3d origin = xf.indexToWorld(bbox.min());
  g.origin = Vec3(origin.x(), origin.y(), origin.z());
  for (int a = 0; a < 3; ++a) g.dims[a] = Index(bbox.max()[a]) - Index(bbox.min()[a]) + 1;
  return g;
}

float to_float(double v) {
  // Out of float's range: infinity, explicitly (the cast would be undefined).
  if (std::isfinite(v) && std::abs(v) > double(std::numeric_limits<float>::max()))
    return std::signbit(v) ? -std::numeric_limits<float>::infinity() : std::numeric_limits<float>::infinity();
  return static_cast<float>(v);
}

// ---- the child: reads the grid, sends the dense box ------------------------

// Child to parent, in order: a status byte; for kFailed one message; for kOk
// the geometry, the sample type, the notes, then the samples slab by slab.
enum : unsigned char { kOk = 0, kFailed = 1 };

using detail::child_send;
using detail::child_write;

// Densifies z-slabs of at most 2^24 samples and sends each.
template <class GridT>
void send_samples(int fd, const GridT& grid, const openvdb::CoordBBox& bbox, const Index3& dims, bool negate) {
  using ValueT = typename GridT::ValueType;
  const Index plane = dims[0] * dims[1];
  const Index slab = std::max<Index>(1, std::min<Index>(dims[2], Index(1 << 24) / plane));
  std::vector<float> out;
  for (Index z0 = 0; z0 < dims[2]; z0 += slab) {
    const Index z1 = std::min(dims[2], z0 + slab);
    openvdb::CoordBBox sub = bbox;
    sub.min()[2] = bbox.min()[2] + openvdb::Int32(z0);
    sub.max()[2] = bbox.min()[2] + openvdb::Int32(z1 - 1);
    openvdb::tools::Dense<ValueT, openvdb::tools::LayoutXYZ> dense(sub);
    // Serial: TBB's worker threads do not exist in a forked child.
    openvdb::tools::copyToDense(grid, dense, /*serial=*/true);
    const std::size_t n = std::size_t(plane * (z1 - z0));
    out.resize(n);
    const ValueT* in = dense.data();
    for (std::size_t i = 0; i < n; ++i) {
      const float f = to_float(double(in[i]));
      out[i] = negate ? -f : f;
    }
    child_write(fd, out.data(), n * sizeof(float));
  }
}

template <class GridT>
void send_grid(int fd, const fs::path& path, const GridT& grid) {
  const std::string name = quoted(grid.getName());
  openvdb::CoordBBox bbox;
  if (!grid.tree().evalActiveVoxelBoundingBox(bbox)) fail(path, "grid " + name + " has no active voxels");
  const GridGeometry g = box_geometry(path, name, grid.transform(), bbox);
  const std::uint64_t samples = std::uint64_t(g.dims[0]) * std::uint64_t(g.dims[1]) * std::uint64_t(g.dims[2]);
  if (samples > kMaxDenseSamples)
    fail(path, "grid " + name + "'s active voxels span " + std::to_string(g.dims[0]) + " x " + std::to_string(g.dims[1]) +
                   " x " + std::to_string(g.dims[2]) + " = " + std::to_string(samples) +
                   " samples, more than 2^33 to densify");
  // A level set is negative inside; isomesh's inside is f >= iso.
  const bool level_set = grid.getGridClass() == openvdb::GRID_LEVEL_SET;
  const openvdb::Coord lo = bbox.min(), hi = bbox.max();
  std::vector<std::string> notes;
  notes.push_back("grid " + name + " (" + openvdb::GridBase::gridClassToString(grid.getGridClass()) + "), " +
                  std::to_string(openvdb::tools::countActiveVoxels(grid.tree(), /*threaded=*/false)) +
                  " active voxels in index box [" + std::to_string(lo.x()) + ", " + std::to_string(lo.y()) + ", " +
                  std::to_string(lo.z()) + "] .. [" + std::to_string(hi.x()) + ", " + std::to_string(hi.y()) + ", " +
                  std::to_string(hi.z()) + "], densified");
  if (level_set) notes.push_back("level set: values negated (positive inside)");

  child_send(fd, kOk);
  child_send(fd, g.dims);
  child_send(fd, g.spacing);
  child_send(fd, g.origin);
  child_send(fd, g.axes);
  child_send(fd, (unsigned char)(std::is_same_v<GridT, openvdb::DoubleGrid>));
  child_send(fd, (unsigned char)(level_set));
  child_send(fd, std::uint32_t(notes.size()));
  for (const std::string& note : notes) detail::child_send_string(fd, note);
  send_samples(fd, grid, bbox, g.dims, level_set);
}

void read_in_child(int fd, const fs::path& path, const std::string& grid_name) {
  openvdb::GridBase::Ptr grid;
  try {
    // OpenVDB reads its counts (of metadata, grids, tiles, children) from
    // the file and loops over them without looking at the stream's state: a
    // damaged count (a root with 0xFFFFFFFF tiles) is minutes of reads that
    // fail. Every read consumes bytes, so a stream that throws at its end
    // bounds every such loop by the file's size.
    std::ifstream in(path, std::ios::binary);
    in.exceptions(std::ios::badbit | std::ios::failbit | std::ios::eofbit);
    // No delayed loading: the file is read now, not mapped for later.
    openvdb::io::Stream stream(in, /*delayLoad=*/false);
    const openvdb::GridPtrVecPtr grids = stream.getGrids();
    if (!grids) fail(path, "OpenVDB cannot read it");
    // By name, as io::File lists them: "the first float grid" does not
    // depend on the order the grids were written in.
    std::stable_sort(grids->begin(), grids->end(), [](const auto& a, const auto& b) { return a->getName() < b->getName(); });
    if (grid_name.empty()) {
      for (const auto& g : *grids)
        if (!grid && g->isType<openvdb::FloatGrid>()) grid = g;
      for (const auto& g : *grids)
        if (!grid && g->isType<openvdb::DoubleGrid>()) grid = g;
      if (!grid) fail(path, "no float or double grid; " + grid_list(*grids));
    } else {
      for (const auto& g : *grids)
        if (!grid && g->getName() == grid_name) grid = g;
      if (!grid) fail(path, "no grid named " + quoted(grid_name) + "; " + grid_list(*grids));
      if (!is_float_grid(*grid))
        fail(path, "grid " + quoted(grid_name) + " holds " + one_line(grid->valueType(), 40) +
                       " values, not float or double; " + grid_list(*grids));
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::ios_base::failure&) {
    fail(path, "OpenVDB cannot read it (a count or size in the file reaches past its end: a damaged or truncated file)");
  } catch (const std::exception& e) {
    fail(path, "OpenVDB cannot read it (" + one_line(e.what()) + ")");
  }
  if (!grid) fail(path, "OpenVDB cannot read it");
  if (grid->isType<openvdb::DoubleGrid>()) send_grid(fd, path, *openvdb::gridPtrCast<openvdb::DoubleGrid>(grid));
  else send_grid(fd, path, *openvdb::gridPtrCast<openvdb::FloatGrid>(grid));
}

// Bounds for the child: address space (not under AddressSanitizer, whose
// shadow memory needs terabytes of it) and CPU time.
void limit_child(std::uint64_t file_size, int cpu_seconds) {
#ifndef ISOMESH_ASAN
  std::uint64_t pages = 0;
  if (std::ifstream statm("/proc/self/statm"); statm >> pages) {
    const std::uint64_t budget = (std::uint64_t(512) << 20) + 64 * file_size;
    const rlimit as{rlim_t(pages * std::uint64_t(::sysconf(_SC_PAGESIZE)) + budget), RLIM_INFINITY};
    ::setrlimit(RLIMIT_AS, &as);
  }
#else
  (void)file_size;
#endif
  const rlimit cpu{rlim_t(cpu_seconds), rlim_t(cpu_seconds + 5)};
  ::setrlimit(RLIMIT_CPU, &cpu);
}

}  // namespace

DenseVolume read_openvdb(const fs::path& path, const std::string& grid_name, VolumeInfo* info) {
  check_regular_file(path);
  std::error_code ec;
  const std::uint64_t file_size = fs::file_size(path, ec);
  openvdb::initialize();
  // Time to read a sound file: generous (the machine may be busy).
  const int seconds = int(std::min<std::uint64_t>(3600, 60 + file_size / (4u << 20)));

  detail::ReadingChild child(path, "OpenVDB", seconds, [&](int fd) {
    limit_child(file_size, seconds);
    try {
      read_in_child(fd, path, grid_name);
    } catch (const InputError& e) {
      child_send(fd, kFailed);
      detail::child_send_string(fd, one_line(e.what(), 1 << 15));
    } catch (const std::exception& e) {
      child_send(fd, kFailed);
      detail::child_send_string(fd, path.string() + ": OpenVDB cannot read it (" + one_line(e.what()) + "; a damaged file?)");
    }
  });

  if (child.get<unsigned char>() != kOk) throw InputError(child.get_string(1 << 16));
  GridGeometry g;
  g.dims = child.get<Index3>();
  g.spacing = child.get<Vec3>();
  g.origin = child.get<Vec3>();
  g.axes = child.get<glm::dmat3>();
  const bool is_double = child.get<unsigned char>() != 0;
  const bool level_set = child.get<unsigned char>() != 0;
  const auto note_count = child.get<std::uint32_t>();
  if (note_count > 16) fail(path, "OpenVDB reader: bad message from the reading process");
  std::vector<std::string> notes(note_count);
  for (std::string& note : notes) note = child.get_string(1 << 16);
  DenseVolume volume(g);
  child.read(volume.data(), volume.size() * sizeof(float));
  child.finish();

  if (info) {
    *info = VolumeInfo{};
    info->format = "OpenVDB";
    info->sample_type = is_double ? "float64" : "float32";
    info->files = {path};
    info->notes = std::move(notes);
    if (level_set) info->rescale_slope = -1.0;
  }
  return volume;
}

}  // namespace isomesh
