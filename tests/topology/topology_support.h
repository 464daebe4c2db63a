#pragma once
// Helpers shared by the topology tests: topology figures of a mesh, a
// portable random source, cube symmetries, the face-decider prediction of
// boundary loops, volumes made from cells and random blocks, and a
// deterministic parallel map.
#include "trilinear_reference.h"

#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/method.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <array>
#include <cstdint>
#include <ostream>
#include <random>
#include <string>
#include <vector>

namespace isomesh::test {

// The figures the tests compare.
struct Topology {
  std::size_t components = 0;
  long long euler = 0;
  std::size_t boundary_loops = 0;
  friend bool operator==(const Topology&, const Topology&) = default;
};
Topology topology_of(const MeshMeasures& m);
Topology topology_of(const TrilinearTopology& t);
std::string to_string(const Topology& t);
inline void PrintTo(const Topology& t, std::ostream* os) { *os << to_string(t); }

// Same numbers on every platform: mt19937_64 is fully specified, and the
// conversion to [0, 1) is done here (std distributions are not portable).
class Random {
 public:
  // One stream per (set, item): items can be made in any order, in parallel.
  Random(std::uint64_t set, std::uint64_t item);
  double uniform();                        // [0, 1)
  double magnitude(double decades = 2.0);  // 10^(-decades u): log-uniform in [10^-decades, 1]
  bool coin() { return (rng_() >> 63) != 0; }
  std::uint64_t bits() { return rng_(); }

 private:
  std::mt19937_64 rng_;
};

using CellValues = std::array<float, 8>;

// Corner values for a sign pattern (bit c set: corner c inside), |f - iso|
// log-uniform in [0.01, 1].
CellValues random_cell(int pattern, double iso, Random& r);

// The 48 symmetries of the cube as corner permutations: corner c goes to
// corner perm[c].
const std::vector<std::array<int, 8>>& cube_symmetries();
CellValues apply_symmetry(const CellValues& f, const std::array<int, 8>& perm);

// Boundary loops of the trilinear isosurface of one cell as the asymptotic
// decider predicts them: corners joined along cube edges of one side and
// across ambiguous faces by the decider; with I inside and O outside groups
// the loops on the cube's surface are I + O - 1 (0 when one side is empty).
std::size_t decider_boundary_loops(const std::array<double, 8>& f, double iso);

// A volume of the given sample dims, spacing 1, origin 0, all `fill`.
DenseVolume make_volume(Index nx, Index ny, Index nz, float fill = 0.0f);
// Random samples: each inside or outside with probability 1/2, |f - iso|
// log-uniform in [0.01, 1].
DenseVolume random_block(Index nx, Index ny, Index nz, double iso, Random& r);
// The cell's corners at samples 1..2 of a 4 x 4 x 4 grid; the 56 others (the
// grid's border) at iso - m (outside) or iso + m (inside), m as above.
DenseVolume embed_cell(const CellValues& cell, double iso, bool border_inside, Random& r);

std::string describe(const DenseVolume& v);

// out[i] = f(i) for i < n, computed in parallel, stored by index.
template <typename T, typename F>
std::vector<T> parallel_map(std::size_t n, F f) {
  std::vector<T> out(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) out[i] = f(i);
  });
  return out;
}

}  // namespace isomesh::test
