// VTK's label-map peers (peers/vtk_discrete_peer.h) on label volumes made in
// code: each label's surface is the marching cubes surface of its indicator
// (1 on the label, 0 elsewhere) at 0.5, triangle for triangle and vertex for
// vertex; both VTK filters agree; every sample type and value map gives the
// same. On mricron-data's atlas (data cache) the two filters are timed, at 1
// and 2 threads, and their figures printed.
#include "isomesh/io/volume_reader.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/marching_cubes.h"
#include "isomesh/volume/sample_volume.h"
#include "test_data.h"
#include "vtk_discrete_peer.h"
#include "vtk_peer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <numeric>
#include <tuple>

namespace isomesh {
namespace {

using peers::DiscreteResult;
using peers::VtkDiscreteFilter;
using peers::VtkDiscreteSurfaces;

constexpr VtkDiscreteFilter kFilters[] = {VtkDiscreteFilter::flying_edges, VtkDiscreteFilter::marching_cubes};
const char* name_of(VtkDiscreteFilter f) {
  return f == VtkDiscreteFilter::flying_edges ? "vtkDiscreteFlyingEdges3D" : "vtkDiscreteMarchingCubes";
}

using LabelAt = std::function<int(Index, Index, Index)>;

GridGeometry grid(const Index3& dims) {
  GridGeometry g;
  g.dims = dims;
  return g;
}

// A label volume of stored type `type` holding stored value label_at(i, j, k) - intercept.
SampleVolume label_volume(const GridGeometry& g, StoredType type, const LabelAt& label_at, double intercept = 0.0) {
  if (type == StoredType::float32) {
    DenseVolume floats(g);
    for (Index k = 0; k < g.nz(); ++k)
      for (Index j = 0; j < g.ny(); ++j)
        for (Index i = 0; i < g.nx(); ++i) floats.at(i, j, k) = float(label_at(i, j, k));
    return SampleVolume(std::move(floats));
  }
  SampleVolume v(g, type, 1.0, intercept);
  auto* bytes = static_cast<unsigned char*>(v.stored_data());
  for (Index k = 0; k < g.nz(); ++k)
    for (Index j = 0; j < g.ny(); ++j)
      for (Index i = 0; i < g.nx(); ++i) {
        const int s = label_at(i, j, k) - int(intercept);
        const std::size_t n = std::size_t(g.linear(i, j, k));
        switch (type) {
          case StoredType::uint8: bytes[n] = static_cast<std::uint8_t>(s); break;
          case StoredType::int8: reinterpret_cast<std::int8_t*>(bytes)[n] = static_cast<std::int8_t>(s); break;
          case StoredType::uint16: {
            const auto x = static_cast<std::uint16_t>(s);
            std::memcpy(bytes + 2 * n, &x, 2);
            break;
          }
          case StoredType::int16: {
            const auto x = static_cast<std::int16_t>(s);
            std::memcpy(bytes + 2 * n, &x, 2);
            break;
          }
          case StoredType::float32: break;
        }
      }
  return v;
}

DenseVolume indicator(const GridGeometry& g, const LabelAt& label_at, int label) {
  DenseVolume v(g);
  for (Index k = 0; k < g.nz(); ++k)
    for (Index j = 0; j < g.ny(); ++j)
      for (Index i = 0; i < g.nx(); ++i) v.at(i, j, k) = label_at(i, j, k) == label ? 1.0f : 0.0f;
  return v;
}

// The triangles of one label, with only the vertices they use.
IndexedMesh label_part(const IndexedMesh& all, const std::vector<std::int32_t>& labels, std::int32_t label) {
  IndexedMesh part;
  std::vector<VertexId> renumber(all.positions.size(), VertexId(-1));
  for (std::size_t t = 0; t < all.triangles.size(); ++t) {
    if (labels[t] != label) continue;
    Triangle tri{};
    for (int c = 0; c < 3; ++c) {
      VertexId& r = renumber[all.triangles[t][std::size_t(c)]];
      if (r == VertexId(-1)) {
        r = VertexId(part.positions.size());
        part.positions.push_back(all.positions[all.triangles[t][std::size_t(c)]]);
      }
      tri[std::size_t(c)] = r;
    }
    part.triangles.push_back(tri);
  }
  return part;
}

// Each triangle as its three corners in half-voxel units of the grid (edge
// midpoints are whole numbers there, whatever the geometry's rounding),
// rotated to start at the smallest (so winding counts), sorted: meshes with
// equal keys are the same triangles with the same orientation, however their
// vertices are numbered.
using Corner = std::array<Index, 3>;
std::vector<std::array<Corner, 3>> triangle_keys(const IndexedMesh& m, const GridGeometry& g) {
  std::vector<std::array<Corner, 3>> keys;
  for (const Triangle& t : m.triangles) {
    std::array<Corner, 3> k;
    for (int c = 0; c < 3; ++c) {
      const Vec3 q = g.grid_coords(Vec3(m.positions[t[std::size_t(c)]])) * 2.0;
      k[std::size_t(c)] = {Index(std::llround(q.x)), Index(std::llround(q.y)), Index(std::llround(q.z))};
    }
    std::rotate(k.begin(), std::min_element(k.begin(), k.end()), k.end());
    keys.push_back(k);
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

// Both filters on `volume` for `labels`: per-label counts, triangles and
// vertices equal to marching_cubes of each label's indicator.
void expect_labels_match_indicators(const SampleVolume& volume, const LabelAt& label_at, const std::vector<std::int32_t>& labels) {
  const GridGeometry& g = volume.geometry();
  std::map<std::int32_t, std::size_t> first_counts;
  for (const VtkDiscreteFilter filter : kFilters) {
    SCOPED_TRACE(name_of(filter));
    VtkDiscreteSurfaces vtk(volume, filter);
    const DiscreteResult r = vtk.run(labels);
    const IndexedMesh mesh = vtk.mesh();
    ASSERT_EQ(mesh.triangle_count(), r.triangles);
    ASSERT_EQ(vtk.triangle_labels().size(), r.triangles);
    EXPECT_EQ(r.triangles_per_label.size(), labels.size());
    std::size_t sum = 0;
    for (const auto& [label, n] : r.triangles_per_label) sum += n;
    EXPECT_EQ(sum, r.triangles);
    for (const std::int32_t label : labels) {
      SCOPED_TRACE("label " + std::to_string(label));
      MarchingCubesOptions plain;
      plain.compute_normals = false;
      const IndexedMesh ours = marching_cubes(indicator(g, label_at, label), 0.5, plain);
      EXPECT_EQ(r.triangles_per_label.at(label), ours.triangle_count());
      const IndexedMesh part = label_part(mesh, vtk.triangle_labels(), label);
      // Vertex for vertex: one per crossed edge, at its midpoint (marching
      // cubes merges coincident points across labels, not within one).
      EXPECT_EQ(part.vertex_count(), ours.vertex_count());
      // The same triangles, facing out of the label as ours do.
      EXPECT_EQ(triangle_keys(part, g), triangle_keys(ours, g));
      const MeshMeasures m = measure_mesh(part);
      EXPECT_TRUE(m.closed());
      EXPECT_TRUE(m.manifold());
      EXPECT_TRUE(m.oriented());
      EXPECT_GT(m.volume, 0.0);
      EXPECT_NEAR(m.volume, measure_mesh(ours).volume, 1e-9 * m.volume);
    }
    if (first_counts.empty())
      first_counts = r.triangles_per_label;
    else
      EXPECT_EQ(r.triangles_per_label, first_counts);  // both filters agree
  }
}

LabelAt box(Index lo_x, Index hi_x, Index lo_y, Index hi_y, Index lo_z, Index hi_z, int label, LabelAt rest) {
  return [=](Index i, Index j, Index k) {
    return (i >= lo_x && i <= hi_x && j >= lo_y && j <= hi_y && k >= lo_z && k <= hi_z) ? label : rest(i, j, k);
  };
}
const LabelAt kBackground = [](Index, Index, Index) { return 0; };

TEST(VtkDiscretePeer, OneCubeLikeItsIndicator) {
  const GridGeometry g = grid({7, 7, 7});
  const LabelAt cube = box(2, 4, 2, 4, 2, 4, 5, kBackground);
  const SampleVolume volume = label_volume(g, StoredType::uint8, cube);
  expect_labels_match_indicators(volume, cube, {5});
  // A 3x3x3 block of samples: 6 faces of 2x2 quads (48 triangles), 12 edges
  // of 2 bevels (48), 8 corners (8): 104 triangles.
  VtkDiscreteSurfaces vtk(volume, VtkDiscreteFilter::flying_edges);
  EXPECT_EQ(vtk.run({5}).triangles, 104u);
  // The background's surface is the cube's again (marching cubes does not
  // close it at the volume's border, where it fills every cell).
  const DiscreteResult both = vtk.run({0, 5});
  EXPECT_EQ(both.triangles_per_label.at(0), 104u);
  EXPECT_EQ(both.triangles, 208u);
}

TEST(VtkDiscretePeer, TouchingBoxesLikeTheirIndicators) {
  const GridGeometry g = grid({11, 8, 9});
  // Labels 1 and 2 share the face between x = 4 and x = 5; label 3, one
  // voxel thick, touches label 2 along an edge only.
  const LabelAt labels =
      box(2, 4, 2, 5, 2, 6, 1, box(5, 7, 2, 5, 2, 4, 2, box(8, 9, 6, 6, 2, 4, 3, kBackground)));
  const SampleVolume volume = label_volume(g, StoredType::uint8, labels);
  expect_labels_match_indicators(volume, labels, {1, 2, 3});

  // The shared face comes out twice, once per label, facing opposite ways:
  // label 1's flat triangles at x = 4.5 over label 2's extent (z <= 4) are
  // label 2's there, reversed.
  for (const VtkDiscreteFilter filter : kFilters) {
    SCOPED_TRACE(name_of(filter));
    VtkDiscreteSurfaces vtk(volume, filter);
    vtk.run({1, 2});
    const IndexedMesh mesh = vtk.mesh();
    IndexedMesh two = label_part(mesh, vtk.triangle_labels(), 2);
    for (Triangle& t : two.triangles) std::swap(t[1], t[2]);
    auto on_face = [&](const IndexedMesh& m) {
      std::vector<std::array<Corner, 3>> keys;
      for (const auto& k : triangle_keys(m, g))
        if (std::all_of(k.begin(), k.end(), [](const Corner& c) { return c[0] == 9 && c[2] <= 8; })) keys.push_back(k);
      return keys;
    };
    const auto from_one = on_face(label_part(mesh, vtk.triangle_labels(), 1));
    EXPECT_EQ(from_one.size(), 2u * 3u * 2u);  // 3 x 2 cells, two triangles each
    EXPECT_EQ(from_one, on_face(two));
  }
}

TEST(VtkDiscretePeer, LabelTouchingTheBorderIsOpenThere) {
  const GridGeometry g = grid({6, 6, 6});
  const LabelAt labels = box(0, 2, 0, 5, 0, 5, 4, kBackground);  // fills the x < 3 half
  const SampleVolume volume = label_volume(g, StoredType::uint8, labels);
  VtkDiscreteSurfaces vtk(volume, VtkDiscreteFilter::flying_edges);
  const DiscreteResult r = vtk.run({4});
  EXPECT_EQ(r.triangles, 2u * 5u * 5u);  // one plane of 5x5 quads at x = 2.5, open at the border
  EXPECT_EQ(measure_mesh(vtk.mesh()).boundary_edges, 4u * 5u);
}

TEST(VtkDiscretePeer, EverySampleTypeAndValueMap) {
  const GridGeometry g = grid({9, 8, 7});
  const LabelAt labels = box(1, 3, 1, 6, 1, 5, 7, box(4, 7, 2, 5, 2, 4, 9, kBackground));
  std::map<std::int32_t, std::size_t> reference;
  {
    const SampleVolume held1 = label_volume(g, StoredType::uint8, labels);  // VTK reads it in place: it must outlive vtk
    VtkDiscreteSurfaces vtk(held1, VtkDiscreteFilter::flying_edges);
    reference = vtk.run({7, 9}).triangles_per_label;
    ASSERT_GT(reference.at(7), 0u);
    ASSERT_GT(reference.at(9), 0u);
  }
  for (const StoredType type : {StoredType::int8, StoredType::uint16, StoredType::int16, StoredType::float32})
    for (const VtkDiscreteFilter filter : kFilters) {
      SCOPED_TRACE(std::string(to_string(type)) + " " + name_of(filter));
      const SampleVolume volume = label_volume(g, type, labels);
      ASSERT_EQ(volume.type(), type);
      VtkDiscreteSurfaces vtk(volume, filter);
      EXPECT_EQ(vtk.run({7, 9}).triangles_per_label, reference);
    }
  // Stored values 0, 7, 9 standing for 100, 107, 109 (intercept 100): labels are values.
  for (const VtkDiscreteFilter filter : kFilters) {
    const LabelAt shifted = [&](Index i, Index j, Index k) { return labels(i, j, k) + 100; };
    const SampleVolume volume = label_volume(g, StoredType::uint8, shifted, 100.0);
    ASSERT_EQ(volume.value(0, 0, 0), 100.0f);
    VtkDiscreteSurfaces vtk(volume, filter);
    const DiscreteResult r = vtk.run({107, 109, 7, 300});
    EXPECT_EQ(r.triangles_per_label.at(107), reference.at(7));
    EXPECT_EQ(r.triangles_per_label.at(109), reference.at(9));
    EXPECT_EQ(r.triangles_per_label.at(7), 0u);    // stored 7 is value 107
    EXPECT_EQ(r.triangles_per_label.at(300), 0u);  // no uint8 sample holds it
    EXPECT_EQ(r.triangles, reference.at(7) + reference.at(9));
  }
  // No label at all: an empty output.
  const SampleVolume held2 = label_volume(g, StoredType::uint8, labels);  // VTK reads it in place: it must outlive vtk
  VtkDiscreteSurfaces vtk(held2, VtkDiscreteFilter::flying_edges);
  EXPECT_EQ(vtk.run({}).triangles, 0u);
  EXPECT_EQ(vtk.mesh().triangle_count(), 0u);
}

TEST(VtkDiscretePeer, WorldGeometryOfTheVolume) {
  GridGeometry g = grid({8, 7, 6});
  g.spacing = Vec3(0.5, 1.25, 2.0);
  g.origin = Vec3(-10.0, 20.0, 3.5);
  g.axes = glm::dmat3(Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, 0, -1));  // rotated and mirrored
  const LabelAt labels = box(1, 4, 2, 4, 1, 3, 2, box(5, 6, 1, 5, 1, 4, 3, kBackground));
  expect_labels_match_indicators(label_volume(g, StoredType::int16, labels), labels, {2, 3});
}

// mricron-data's AAL atlas (181 x 217 x 181 uint8, labels 1..116), all labels
// in one run: the filters' times at 1 and 2 threads (printed, not asserted),
// their per-label counts equal, a few labels against their indicators.
TEST(VtkDiscreteAal, AllLabelsTimedAtOneAndTwoThreads) {
  const auto atlas = test::data_file("aal.nii.gz");
  if (!std::filesystem::exists(atlas)) GTEST_SKIP() << atlas.string() << " is not in the data cache (scripts/fetch_data.sh)";
  VolumeInfo info;
  const auto read_start = std::chrono::steady_clock::now();
  const SampleVolume volume = read_volume_samples(atlas, {}, &info);
  const double read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - read_start).count();
  ASSERT_EQ(volume.type(), StoredType::uint8);
  ASSERT_EQ(volume.dims(), (Index3{181, 217, 181}));
  std::vector<std::int32_t> labels(116);
  std::iota(labels.begin(), labels.end(), 1);
  std::printf("aal.nii.gz: %lld x %lld x %lld %s, read in %.3f s\n", (long long)volume.dims()[0],
              (long long)volume.dims()[1], (long long)volume.dims()[2], to_string(volume.type()), read_seconds);

  std::map<std::int32_t, std::size_t> fe_counts;
  for (const VtkDiscreteFilter filter : kFilters) {
    VtkDiscreteSurfaces vtk(volume, filter);
    for (const int threads : {1, 2}) {
      peers::set_vtk_threads(threads);
      // The best of three (the first also touches the output's memory).
      double best = 1e30, best_total = 1e30;
      DiscreteResult r;
      for (int repeat = 0; repeat < 3; ++repeat) {
        const auto start = std::chrono::steady_clock::now();
        r = vtk.run(labels);
        best_total = std::min(best_total, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        best = std::min(best, r.filter_seconds);
      }
      std::printf("%-25s %d thread%s: %zu triangles, %zu points, filter %.3f s (with the per-label count %.3f s)\n",
                  name_of(filter), threads, threads == 1 ? " " : "s", r.triangles, vtk.mesh().vertex_count(), best,
                  best_total);
      std::size_t sum = 0;
      for (const auto& [label, n] : r.triangles_per_label) {
        sum += n;
        EXPECT_GT(n, 0u) << "label " << label;
      }
      EXPECT_EQ(sum, r.triangles);
      if (fe_counts.empty())
        fe_counts = r.triangles_per_label;
      else
        EXPECT_EQ(r.triangles_per_label, fe_counts) << name_of(filter) << " " << threads;
    }
  }
  peers::set_vtk_threads(2);

  // A few labels against marching cubes of their indicator (the float copy's).
  const DenseVolume floats = read_volume(atlas);
  for (const std::int32_t label : {1, 2, 57, 116}) {
    DenseVolume ind(floats.geometry());
    for (std::size_t n = 0; n < floats.size(); ++n) ind.data()[n] = floats.data()[n] == float(label) ? 1.0f : 0.0f;
    MarchingCubesOptions plain;
    plain.compute_normals = false;
    EXPECT_EQ(fe_counts.at(label), marching_cubes(ind, 0.5, plain).triangle_count()) << "label " << label;
  }
}

}  // namespace
}  // namespace isomesh
