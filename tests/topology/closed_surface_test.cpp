// Closed surfaces: every sign pattern of a cell embedded in a 4 x 4 x 4 grid
// whose 56 other samples (the grid's border) are all on one side, so the
// cell's surface closes inside the grid, and generic random fields whose
// border is outside. Every method's mesh must be closed, edge- and
// vertex-manifold, consistently oriented with normals towards lower values,
// free of degenerate triangles and coincident vertices, confirmed by CGAL's
// Polygon_mesh_processing (closed, outward oriented, no self-intersection),
// and have the trilinear reference's components and Euler characteristic.
#include "cgal_checks.h"
#include "topology_support.h"

#include "isomesh/mesh/tri_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace isomesh;
using namespace isomesh::test;

// How one method's mesh of one volume fails, if it does.
struct Check {
  Topology topology;
  bool topology_differs = false;
  bool not_closed = false, not_manifold = false, not_oriented = false, wrong_side = false;
  bool degenerate = false, coincident = false;
  bool cgal_ran = false, cgal_not_closed = false, cgal_wrong_orientation = false, cgal_self_intersects = false;
};

struct Item {
  bool skipped = false;
  Topology reference;
  std::vector<Check> methods;
};

// `inside_out`: the surface bounds outside pockets in an inside sea, so its
// normals (towards lower values) point into the pockets: signed volume < 0
// and CGAL calls it inward oriented.
Check check_mesh(const IndexedMesh& mesh, const Topology& reference, bool inside_out, bool with_cgal) {
  const MeshMeasures m = measure_mesh(mesh);
  Check c;
  c.topology = topology_of(m);
  c.topology_differs = c.topology != reference;
  c.not_closed = !m.closed() || m.invalid_triangles != 0;
  c.not_manifold = !m.manifold();
  c.not_oriented = !m.oriented();
  c.wrong_side = m.triangles > 0 && (inside_out ? !(m.volume < 0.0) : !(m.volume > 0.0));
  c.degenerate = m.degenerate_triangles != 0;
  c.coincident = m.coincident_vertices != 0;
  if (with_cgal && mesh.triangle_count() > 0) {
    const CgalChecks g = cgal_check(to_trimesh(mesh));
    c.cgal_ran = true;
    c.cgal_not_closed = !g.closed;
    c.cgal_wrong_orientation = g.outward_oriented == inside_out;
    c.cgal_self_intersects = g.self_intersects;
  }
  return c;
}

struct Totals {
  std::size_t items = 0, skipped = 0, cgal_runs = 0;
  std::vector<std::size_t> topology, closed, manifold, oriented, side, degenerate, coincident, cgal_closed, cgal_orientation, cgal_intersect;
};

Totals run_closed_set(const std::string& name, std::size_t n, const std::function<DenseVolume(std::size_t)>& make, double iso, bool inside_out,
                      std::size_t cgal_every, const TrilinearReferenceOptions& ref_options = {}) {
  const auto& methods = all_mesh_methods();
  const auto items = parallel_map<Item>(n, [&](std::size_t i) {
    const DenseVolume v = make(i);
    Item item;
    const TrilinearTopology t = trilinear_topology(v, iso, ref_options);
    item.skipped = !t.certified;
    item.reference = topology_of(t);
    for (MeshMethod m : methods) item.methods.push_back(check_mesh(extract_isosurface(v, iso, m), item.reference, inside_out, i % cgal_every == 0));
    return item;
  });
  Totals t;
  t.items = n;
  for (auto* v : {&t.topology, &t.closed, &t.manifold, &t.oriented, &t.side, &t.degenerate, &t.coincident, &t.cgal_closed, &t.cgal_orientation,
                  &t.cgal_intersect})
    v->assign(methods.size(), 0);
  std::vector<int> shown(methods.size(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Item& item = items[i];
    EXPECT_EQ(item.reference.boundary_loops, 0u) << name << " item " << i << ": the reference surface is not closed";
    for (std::size_t k = 0; k < methods.size(); ++k) {
      const Check& c = item.methods[k];
      t.cgal_runs += c.cgal_ran && k == 0;
      const bool topo = !item.skipped && c.topology_differs;
      t.topology[k] += topo;
      t.closed[k] += c.not_closed;
      t.manifold[k] += c.not_manifold;
      t.oriented[k] += c.not_oriented;
      t.side[k] += c.wrong_side;
      t.degenerate[k] += c.degenerate;
      t.coincident[k] += c.coincident;
      t.cgal_closed[k] += c.cgal_not_closed;
      t.cgal_orientation[k] += c.cgal_wrong_orientation;
      t.cgal_intersect[k] += c.cgal_self_intersects;
      const bool bad = c.not_closed || c.not_manifold || c.not_oriented || c.wrong_side || c.degenerate || c.coincident || c.cgal_not_closed ||
                       c.cgal_wrong_orientation || c.cgal_self_intersects ||
                       (topo && methods[k] != MeshMethod::mc);
      if (bad && shown[k]++ < 5)
        ADD_FAILURE() << name << ": " << to_string(methods[k]) << " on item " << i << ": topology " << to_string(c.topology) << " (reference "
                      << to_string(item.reference) << (item.skipped ? ", skipped" : "") << ")" << (c.not_closed ? ", not closed" : "")
                      << (c.not_manifold ? ", not manifold" : "") << (c.not_oriented ? ", not oriented" : "")
                      << (c.wrong_side ? ", wrong signed volume" : "") << (c.degenerate ? ", degenerate triangles" : "")
                      << (c.coincident ? ", coincident vertices" : "") << (c.cgal_not_closed ? ", CGAL: not closed" : "")
                      << (c.cgal_wrong_orientation ? ", CGAL: orientation" : "") << (c.cgal_self_intersects ? ", CGAL: self-intersection" : "")
                      << "; iso " << iso << ", " << describe(make(i));
    }
    t.skipped += item.skipped;
  }
  std::printf("[topology] %s: %zu items, %zu skipped as near-degenerate, CGAL on %zu\n", name.c_str(), n, t.skipped, t.cgal_runs);
  for (std::size_t k = 0; k < methods.size(); ++k)
    std::printf("[topology] %s: %s differs from the trilinear topology on %zu of %zu; not closed %zu, not manifold %zu, not oriented %zu, "
                "degenerate %zu, coincident %zu; CGAL: not closed %zu, orientation %zu, self-intersecting %zu\n",
                name.c_str(), to_string(methods[k]).c_str(), t.topology[k], n - t.skipped, t.closed[k], t.manifold[k], t.oriented[k],
                t.degenerate[k], t.coincident[k], t.cgal_closed[k], t.cgal_orientation[k], t.cgal_intersect[k]);
  return t;
}

// Every method is closed, manifold, oriented, clean and confirmed by CGAL;
// methods other than mc have the reference topology everywhere, mc differs
// on the counted number of items.
void check(const Totals& t, std::size_t expected_mc_differences) {
  EXPECT_LE(t.skipped * 1000, t.items);
  const auto& methods = all_mesh_methods();
  for (std::size_t k = 0; k < methods.size(); ++k) {
    SCOPED_TRACE(to_string(methods[k]));
    EXPECT_EQ(t.closed[k], 0u);
    EXPECT_EQ(t.manifold[k], 0u);
    EXPECT_EQ(t.oriented[k], 0u);
    EXPECT_EQ(t.side[k], 0u);
    EXPECT_EQ(t.degenerate[k], 0u);
    EXPECT_EQ(t.coincident[k], 0u);
    EXPECT_EQ(t.cgal_closed[k], 0u);
    EXPECT_EQ(t.cgal_orientation[k], 0u);
    EXPECT_EQ(t.cgal_intersect[k], 0u);
    if (methods[k] == MeshMethod::mc) {
      EXPECT_GT(t.topology[k], 0u);
      EXPECT_EQ(t.topology[k], expected_mc_differences) << "mc's count changed: mc, the reference or the seeds changed";
    } else {
      EXPECT_EQ(t.topology[k], 0u);
    }
  }
}

// The cell's corners are the 8 inner samples of the 4^3 grid; all 56 others
// outside: the inside is the cell's part of the interpolant, closed off by
// the neighbouring cells.
TEST(ClosedSurfaces, EverySignPatternInAnOutsideGrid) {
  const double iso = 1.5;
  const Totals t = run_closed_set(
      "embedded cells, border outside", 256 * 40,
      [&](std::size_t i) {
        Random r(11, i);
        return embed_cell(random_cell(int(i % 256), iso, r), iso, false, r);
      },
      iso, false, 1);
  check(t, 2192);
}

// All 56 others inside (above the threshold): the surface bounds the cell's
// outside part, a pocket in an inside sea, and is closed too.
TEST(ClosedSurfaces, EverySignPatternInAnInsideGrid) {
  const double iso = -0.25;
  const Totals t = run_closed_set(
      "embedded cells, border inside", 256 * 40,
      [&](std::size_t i) {
        Random r(12, i);
        return embed_cell(random_cell(int(i % 256), iso, r), iso, true, r);
      },
      iso, true, 1);
  check(t, 1451);
}

// White noise: every sample independently inside or outside, except the
// grid's border, which is outside.
DenseVolume noise_volume(Index nx, Index ny, Index nz, double iso, Random& r) {
  DenseVolume v = random_block(nx, ny, nz, iso, r);
  for (Index k = 0; k < nz; ++k)
    for (Index j = 0; j < ny; ++j)
      for (Index i = 0; i < nx; ++i)
        if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1) v.at(i, j, k) = float(iso - r.magnitude());
  return v;
}

TEST(ClosedSurfaces, WhiteNoiseFields) {
  const Totals t = run_closed_set(
      "white noise 6x7x8", 400,
      [](std::size_t i) {
        Random r(13, i);
        return noise_volume(6, 7, 8, 0.0, r);
      },
      0.0, false, 1);
  check(t, 399);
}

// Larger white-noise fields: many tunnels next to each other.
TEST(ClosedSurfaces, LargerWhiteNoiseFields) {
  const Totals t = run_closed_set(
      "white noise 10x11x12", 80,
      [](std::size_t i) {
        Random r(15, i);
        return noise_volume(10, 11, 12, 0.0, r);
      },
      0.0, false, 1);
  check(t, 80);
}

// A smooth random field (sums of sines with random directions and phases)
// fading to outside at the grid's border, at several thresholds.
DenseVolume smooth_volume(Index n, std::uint64_t seed) {
  Random r(14, seed);
  struct Wave {
    double kx, ky, kz, phase, amp;
  };
  std::vector<Wave> waves;
  for (int w = 0; w < 8; ++w)
    waves.push_back({(r.uniform() - 0.5) * 2.4, (r.uniform() - 0.5) * 2.4, (r.uniform() - 0.5) * 2.4, r.uniform() * 6.283185307179586, 0.5 + r.uniform()});
  DenseVolume v = make_volume(n, n, n);
  for (Index k = 0; k < n; ++k)
    for (Index j = 0; j < n; ++j)
      for (Index i = 0; i < n; ++i) {
        double s = 0.0;
        for (const Wave& w : waves) s += w.amp * std::sin(w.kx * double(i) + w.ky * double(j) + w.kz * double(k) + w.phase);
        // Distance to the border in samples; the border itself is at -10.
        const double edge = double(std::min({i, j, k, n - 1 - i, n - 1 - j, n - 1 - k}));
        v.at(i, j, k) = float(edge == 0.0 ? -10.0 : s - 4.0 / edge);
      }
  return v;
}

TEST(ClosedSurfaces, SmoothRandomFields) {
  const std::vector<double> isos{-1.5, -0.5, 0.0, 0.7, 1.6};
  const Totals t = run_closed_set(
      "smooth fields 14^3", 12 * isos.size(),
      [&](std::size_t i) {
        DenseVolume v = smooth_volume(14, i / isos.size());
        for (std::size_t s = 0; s < v.size(); ++s) v.data()[s] -= float(isos[i % isos.size()]);
        return v;
      },
      0.0, false, 1);
  check(t, 34);
}

}  // namespace
