#pragma once
// Helpers for the hostile-input suites: volumes built from a function of the
// sample index, the meshing entry point for every registered method, and the
// checks every clean closed surface must pass.
#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/dense_volume.h"
#include "trilinear_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>

namespace isomesh::stability {

// Every test that takes a method runs once per registered method.
class PerMethod : public ::testing::TestWithParam<MeshMethod> {
 protected:
  MeshMethod method() const { return GetParam(); }
  IndexedMesh mesh(const DenseVolume& v, double iso, double min_edge_fraction = MeshOptions{}.min_edge_fraction) const {
    MeshOptions o;
    o.min_edge_fraction = min_edge_fraction;
    return extract_isosurface(v, iso, method(), o);
  }
  MeshMeasures measure(const DenseVolume& v, double iso, double min_edge_fraction = MeshOptions{}.min_edge_fraction) const {
    return measure_mesh(mesh(v, iso, min_edge_fraction));
  }
};

inline std::string method_name(const ::testing::TestParamInfo<MeshMethod>& info) { return to_string(info.param); }

#define ISOMESH_FOR_EVERY_METHOD(Suite) \
  INSTANTIATE_TEST_SUITE_P(Methods, Suite, ::testing::ValuesIn(::isomesh::all_mesh_methods()), ::isomesh::stability::method_name)

// A defect of one method that a test here found and that is not fixed yet:
// the test is skipped for that method, reported as SKIPPED with the reason,
// so the suite stays green and the defect stays visible. Set the environment
// variable ISOMESH_RUN_KNOWN_DEFECTS=1 to run them anyway; remove the line
// when the method is fixed (the regression tests in defects_test.cpp show it).
inline bool run_known_defects() {
  const char* e = std::getenv("ISOMESH_RUN_KNOWN_DEFECTS");
  return e && *e && std::string(e) != "0";
}
#define ISOMESH_KNOWN_DEFECT(which, reason)                  \
  if (method() == (which) && !::isomesh::stability::run_known_defects()) \
  GTEST_SKIP() << "known defect of " << to_string(which) << ": " << (reason)

inline GridGeometry cube_grid(Index nx, Index ny, Index nz, Vec3 spacing = Vec3(1.0), Vec3 origin = Vec3(0.0)) {
  GridGeometry g;
  g.dims = {nx, ny, nz};
  g.spacing = spacing;
  g.origin = origin;
  return g;
}

// A volume whose sample (i, j, k) is f(i, j, k).
template <typename F>
DenseVolume make_volume(const GridGeometry& g, F&& f) {
  DenseVolume v(g);
  for (Index k = 0; k < g.nz(); ++k)
    for (Index j = 0; j < g.ny(); ++j)
      for (Index i = 0; i < g.nx(); ++i) v.at(i, j, k) = float(f(i, j, k));
  return v;
}

inline bool on_border(const GridGeometry& g, Index i, Index j, Index k) {
  return i == 0 || j == 0 || k == 0 || i == g.nx() - 1 || j == g.ny() - 1 || k == g.nz() - 1;
}

inline std::string describe(const MeshMeasures& m) {
  std::ostringstream s;
  s << "V " << m.vertices << " F " << m.triangles << " E " << m.edges << " components " << m.components << " euler " << m.euler
    << " boundary_edges " << m.boundary_edges << " boundary_loops " << m.boundary_loops << " non_manifold_edges "
    << m.non_manifold_edges << " non_manifold_vertices " << m.non_manifold_vertices << " inconsistent_edges "
    << m.inconsistent_edges << " degenerate " << m.degenerate_triangles << " coincident " << m.coincident_vertices
    << " isolated " << m.isolated_vertices << " invalid " << m.invalid_triangles << " area " << m.area << " volume " << m.volume;
  return s.str();
}

// What every default-mode mesh of a surface that stays inside the volume must
// be: closed (no boundary edge), edge- and vertex-manifold, consistently and
// outward oriented, no degenerate triangle, no coincident or unused vertex,
// and each component a closed orientable surface (even Euler characteristic).
inline ::testing::AssertionResult clean_closed(const MeshMeasures& m) {
  const bool ok = m.boundary_edges == 0 && m.boundary_loops == 0 && m.non_manifold_edges == 0 && m.non_manifold_vertices == 0 &&
                  m.inconsistent_edges == 0 && m.degenerate_triangles == 0 && m.coincident_vertices == 0 &&
                  m.isolated_vertices == 0 && m.invalid_triangles == 0 && m.euler % 2 == 0 &&
                  (m.triangles == 0 ? m.vertices == 0 : m.volume > 0.0) && std::isfinite(m.area) && std::isfinite(m.volume);
  if (ok) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "not a clean closed surface: " << describe(m);
}

// Same as clean_closed, but the surface may be cut open by the volume's border.
inline ::testing::AssertionResult clean_open(const MeshMeasures& m) {
  const bool ok = m.non_manifold_edges == 0 && m.non_manifold_vertices == 0 && m.inconsistent_edges == 0 &&
                  m.degenerate_triangles == 0 && m.coincident_vertices == 0 && m.isolated_vertices == 0 && m.invalid_triangles == 0;
  if (ok) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "not a clean surface: " << describe(m);
}

// The figures that say what a mesh is (not where its vertices are).
inline void expect_same_topology(const MeshMeasures& a, const MeshMeasures& b) {
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.components, b.components);
  EXPECT_EQ(a.euler, b.euler);
  EXPECT_EQ(a.boundary_edges, b.boundary_edges);
  EXPECT_EQ(a.boundary_loops, b.boundary_loops);
  EXPECT_EQ(a.non_manifold_edges, b.non_manifold_edges);
}

// The rule for f = iso (see equal_to_iso_test.cpp): a sample equal to the
// threshold is inside, and the mesh has the topology of the same volume with
// that sample raised by an infinitesimal amount. This makes that volume: each
// such sample becomes the next float32 above it.
inline DenseVolume raise_samples_at(const DenseVolume& v, double iso) {
  DenseVolume r = v;
  for (std::size_t n = 0; n < r.size(); ++n)
    if (double(r.data()[n]) == iso) r.data()[n] = std::nextafter(r.data()[n], std::numeric_limits<float>::infinity());
  return r;
}

// For mc33, which promises the trilinear interpolant's topology: the mesh's
// components, Euler characteristic and boundary loops are the reference's
// (trilinear_reference.h; at ties the limit from below), and those of mc33 a
// hair below iso (1e-6 of a unit), where nothing is tied. Classic mc makes
// no such promise. The reference is finer than its default (tied fields
// need it); returns false where it could not certify the volume (then only
// the comparison below iso is made), and the caller counts those.
inline bool expect_trilinear_topology(MeshMethod method, const DenseVolume& v, double iso, const MeshMeasures& m) {
  if (method != MeshMethod::mc33) return true;
  test::TrilinearReferenceOptions o;
  o.attempts = 11;
  o.max_fine_samples = std::size_t(1) << 24;
  const test::TrilinearTopology r = test::trilinear_topology(v, iso, o);
  if (r.certified) {
    EXPECT_EQ(m.components, r.components);
    EXPECT_EQ(m.euler, r.euler);
    EXPECT_EQ(m.boundary_loops, r.boundary_loops);
  }
  MeshOptions mo;
  mo.compute_normals = false;
  const MeshMeasures below = measure_mesh(extract_isosurface(v, iso - 1e-6, method, mo));
  EXPECT_EQ(m.components, below.components);
  EXPECT_EQ(m.euler, below.euler);
  EXPECT_EQ(m.boundary_loops, below.boundary_loops);
  return r.certified;
}

inline std::size_t count_equal(const DenseVolume& v, double iso) {
  std::size_t n = 0;
  for (std::size_t s = 0; s < v.size(); ++s) n += double(v.data()[s]) == iso;
  return n;
}

}  // namespace isomesh::stability
