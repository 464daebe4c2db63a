// Ties (issue 14): samples, face saddles and interior critical values equal
// to the threshold. The topology at a tie is the limit from below (every
// sample raised by the same infinitesimal), for the mesher and the reference
// alike (trilinear_reference.h); these cases broke mc33 when its face
// decider and its interior took different readings of a face saddle at iso.
#include "cell_topology.h"
#include "heavy_tests.h"
#include "isomesh/io/volume_reader.h"
#include "test_data.h"
#include "topology_support.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>

namespace {

using namespace isomesh;
using namespace isomesh::test;

Topology mc33_topology(const DenseVolume& v, double iso) {
  MeshOptions mo;
  mo.compute_normals = false;
  return topology_of(measure_mesh(extract_isosurface(v, iso, MeshMethod::mc33, mo)));
}

// A 4^3 volume: the cell at samples 1..2, the border at `border`.
DenseVolume embedded(const CellValues& cell, float border) {
  DenseVolume v = make_volume(4, 4, 4, border);
  for (int c = 0; c < 8; ++c) v.at(1 + (c & 1), 1 + (c >> 1 & 1), 1 + (c >> 2 & 1)) = cell[std::size_t(c)];
  return v;
}

// The issue's cell: faces y = 1 and z = 1 have saddle value 0 exactly, no
// sample is 0; the interpolant is a sphere at iso 0 and on either side.
TEST(Ties, IssueCellIsASphereUnderEverySymmetry) {
  const CellValues cell{2, 1, -2, 2, -2, 2, 1, -1};
  for (const auto& perm : cube_symmetries()) {
    const DenseVolume v = embedded(apply_symmetry(cell, perm), -1.0f);
    for (double iso : {0.0, -1e-6, 1e-6}) {
      SCOPED_TRACE(testing::Message() << "iso " << iso << " " << describe(v));
      const Topology t = mc33_topology(v, iso);
      EXPECT_EQ(t.components, 1u);
      EXPECT_EQ(t.euler, 2);
      const TrilinearTopology r = trilinear_topology(v, iso);
      ASSERT_TRUE(r.certified);
      EXPECT_EQ(t, topology_of(r));
    }
  }
}

// Random integer samples in -m..m.
DenseVolume integer_block(Index n, int m, Random& r) {
  DenseVolume v = make_volume(n, n, n);
  for (std::size_t i = 0; i < v.size(); ++i) v.data()[i] = float(int(r.bits() % std::uint64_t(2 * m + 1)) - m);
  return v;
}

// An interior critical value at iso with no sample and no face saddle there:
// case 4 with corners 0 and 7 at 3, the rest at -1. By the point symmetry
// through the centre, the centre is critical, and f there is the mean, 0.
// The limit from below joins the two corners by a tube (one component, two
// loops, Euler characteristic 0); just above iso they are two disks.
TEST(Ties, InteriorCriticalValueAtIsoIsATubeUnderEverySymmetry) {
  const CellValues cell{3, -1, -1, -1, -1, -1, -1, 3};
  const Topology tube{1, 0, 2}, two_disks{2, 2, 2};
  for (const auto& perm : cube_symmetries()) {
    const DenseVolume v = cell_volume(apply_symmetry(cell, perm));
    SCOPED_TRACE(describe(v));
    EXPECT_EQ(mc33_topology(v, 0.0), tube);
    EXPECT_EQ(mc33_topology(v, -1e-6), tube);
    EXPECT_EQ(mc33_topology(v, 1e-6), two_disks);
    const TrilinearTopology r = trilinear_topology(v, 0.0);
    ASSERT_TRUE(r.certified);
    EXPECT_TRUE(r.tied);
    EXPECT_EQ(topology_of(r), tube);
  }
}

// Face and interior ties in one cell: the checkerboard of +1 and -1 has every
// face saddle at 0 and its centre critical at 0. Cell alone, and embedded
// with the border outside and inside, under every symmetry.
TEST(Ties, CheckerboardCellWithFaceAndInteriorTies) {
  const CellValues cell{1, -1, -1, 1, -1, 1, 1, -1};
  for (const auto& perm : cube_symmetries()) {
    const CellValues c = apply_symmetry(cell, perm);
    for (const DenseVolume& v : {cell_volume(c), embedded(c, -1.0f), embedded(c, 1.0f)}) {
      SCOPED_TRACE(describe(v));
      const TrilinearTopology r = trilinear_topology(v, 0.0);
      ASSERT_TRUE(r.certified);
      EXPECT_TRUE(r.tied);
      EXPECT_EQ(mc33_topology(v, 0.0), topology_of(r));
      EXPECT_EQ(mc33_topology(v, -1e-6), topology_of(r));
    }
  }
}

// Which of the six faces of a cell have a saddle exactly at 0 (integers:
// exact), and does the reference see an interior critical value there?
bool has_face_tie(const CellValues& c) {
  for (const auto& f : cell_faces()) {
    const double a = c[std::size_t(f[0])], b = c[std::size_t(f[1])], cc = c[std::size_t(f[2])], d = c[std::size_t(f[3])];
    if (face_ambiguous(a, b, cc, d, 0.0) && a * cc - b * d == 0.0) return true;
  }
  return false;
}
bool has_interior_tie(const CellValues& c) {
  std::array<double, 8> f{};
  for (int q = 0; q < 8; ++q) f[std::size_t(q)] = c[std::size_t(q)];
  for (const CriticalPoint& p : interior_critical_points(f))
    if (std::abs(p.value) < 1e-12) return true;
  return false;
}

// Every cell with samples in -2..2 (5^8 = 390 625, a set closed under the 48
// symmetries, so every tied case is met in all its orientations) whose sign
// pattern leaves its topology to the values: mc33 alone on the cell against
// the reference, which takes the limit from below at ties.
TEST(Ties, EveryIntegerCellFromMinus2To2) {
  std::vector<int> patterns;
  for (int p = 0; p < 256; ++p)
    if (sign_pattern_is_ambiguous(p)) patterns.push_back(p);
  constexpr std::size_t kCells = 390625;
  const std::size_t stride = heavy_stride();  // every cell but under the sanitizers
  struct Row {
    bool considered = false, skipped = false, differs = false, tied = false, face_tie = false, interior_tie = false, sample_tie = false;
  };
  const auto rows = parallel_map<Row>(kCells / stride, [&](std::size_t n) {
    const std::size_t i = n * stride;
    Row row;
    CellValues c{};
    std::size_t x = i;
    int pattern = 0;
    for (int q = 0; q < 8; ++q, x /= 5) {
      c[std::size_t(q)] = float(int(x % 5) - 2);
      pattern |= int(c[std::size_t(q)] >= 0.0f) << q;
    }
    if (!sign_pattern_is_ambiguous(pattern)) return row;
    row.considered = true;
    const DenseVolume v = cell_volume(c);
    const TrilinearTopology r = trilinear_topology(v, 0.0);
    row.skipped = !r.certified;
    row.tied = r.tied;
    row.differs = r.certified && mc33_topology(v, 0.0) != topology_of(r);
    row.face_tie = has_face_tie(c);
    row.interior_tie = has_interior_tie(c);
    for (float s : c) row.sample_tie = row.sample_tie || s == 0.0f;
    return row;
  });
  std::size_t considered = 0, skipped = 0, differs = 0, tied = 0, face = 0, interior = 0, both = 0, sample = 0, shown = 0;
  for (std::size_t n = 0; n < rows.size(); ++n) {
    const Row& r = rows[n];
    considered += r.considered;
    skipped += r.skipped;
    tied += r.tied;
    face += r.face_tie;
    interior += r.interior_tie;
    both += r.face_tie && r.interior_tie;
    sample += r.sample_tie && !r.face_tie && !r.interior_tie;
    if (r.differs) {
      ++differs;
      if (shown++ < 5) ADD_FAILURE() << "mc33 differs from the reference on cell " << n * stride;
    }
  }
  std::printf("[ties] integer cells -2..2: %zu with an ambiguous pattern, %zu tied (%zu face, %zu interior, %zu both, %zu samples only), "
              "%zu skipped, mc33 differs on %zu\n",
              considered, tied, face, interior, both, sample, skipped, differs);
  EXPECT_EQ(differs, 0u);
  EXPECT_LE(skipped * 1000, considered);
  EXPECT_GT(face * stride, 30000u);
  EXPECT_GT(interior * stride, 400u);
  EXPECT_GT(both * stride, 200u);
}

// Random integer blocks, as in the issue: mc33's whole mesh against the
// reference, and against mc33 a hair below iso (no ties there).
struct BlockSet {
  const char* name;
  Index n;
  int m;
  std::size_t count;
};

// Blocks with many ties need a finer reference: more attempts and samples.
void check_integer_blocks(const BlockSet& set, std::uint64_t seed) {
  TrilinearReferenceOptions reference_options;
  reference_options.attempts = 11;
  reference_options.max_fine_samples = std::size_t(1) << 24;
  struct Row {
    bool skipped = false, tied = false, differs = false, differs_below = false;
  };
  const std::size_t stride = heavy_stride();  // every block but under the sanitizers
  const auto rows = parallel_map<Row>(set.count, [&](std::size_t i) {
    if (i % stride != 0) return Row{};
    Random rng(seed, i);
    const DenseVolume v = integer_block(set.n, set.m, rng);
    Row row;
    const TrilinearTopology r = trilinear_topology(v, 0.0, reference_options);
    row.skipped = !r.certified;
    row.tied = r.tied;
    const Topology t = mc33_topology(v, 0.0);
    row.differs = r.certified && t != topology_of(r);
    row.differs_below = t != mc33_topology(v, -1e-6);
    return row;
  });
  std::size_t skipped = 0, tied = 0, differs = 0, below = 0, shown = 0;
  for (std::size_t i = 0; i < set.count; ++i) {
    const Row& r = rows[i];
    skipped += r.skipped;
    tied += r.tied;
    differs += r.differs;
    below += r.differs_below;
    if ((r.differs || r.differs_below) && shown++ < 5) {
      Random rng(seed, i);
      ADD_FAILURE() << set.name << " item " << i << (r.differs ? ": differs from the reference" : ": differs from iso - 1e-6") << ": "
                    << describe(integer_block(set.n, set.m, rng));
    }
  }
  std::printf("[ties] %s: %zu blocks, %zu tied, %zu skipped; mc33 differs from the reference on %zu, from iso - 1e-6 on %zu\n", set.name,
              set.count, tied, skipped, differs, below);
  EXPECT_EQ(differs, 0u);
  EXPECT_EQ(below, 0u);
  EXPECT_LE(skipped * 20, set.count);  // out of the reference's attempts: 2 of the 60 8^3 blocks
  EXPECT_GT(tied * stride * 2, set.count);
}

TEST(Ties, IntegerBlocksMinus2To2) {
  check_integer_blocks({"-2..2, 3^3", 3, 2, 1000}, 21);
  check_integer_blocks({"-2..2, 5^3", 5, 2, 300}, 22);
  check_integer_blocks({"-2..2, 8^3", 8, 2, 60}, 23);
}

TEST(Ties, IntegerBlocksMinus3To3) {
  check_integer_blocks({"-3..3, 4^3", 4, 3, 500}, 24);
  check_integer_blocks({"-3..3, 6^3", 6, 3, 100}, 25);
}

// An 8-bit scan at integer thresholds: a smooth field (three random plane
// waves) scaled to 0..255 and rounded, in blocks of 10^3 at thresholds from
// 60 to 200.
TEST(Ties, QuantizedSmoothFieldAtIntegerThresholds) {
  std::size_t blocks = 0, tied = 0, skipped = 0, differs = 0, shown = 0;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    Random rng(26, seed);
    std::array<std::array<double, 4>, 3> wave{};
    for (auto& w : wave)
      for (double& x : w) x = rng.uniform();
    DenseVolume v = make_volume(10, 10, 10);
    for (Index k = 0; k < 10; ++k)
      for (Index j = 0; j < 10; ++j)
        for (Index i = 0; i < 10; ++i) {
          double f = 0.0;
          for (const auto& w : wave) f += std::sin(0.9 * (w[0] * double(i) + w[1] * double(j) + w[2] * double(k)) + 6.3 * w[3]);
          v.at(i, j, k) = float(std::round(127.5 + 42.5 * f));
        }
    for (int iso = 60; iso <= 200; iso += 7) {
      ++blocks;
      const TrilinearTopology r = trilinear_topology(v, double(iso));
      tied += r.tied;
      skipped += !r.certified;
      if (r.certified && mc33_topology(v, double(iso)) != topology_of(r)) {
        ++differs;
        if (shown++ < 5) ADD_FAILURE() << "seed " << seed << " iso " << iso << ": mc33 differs from the reference";
      }
    }
  }
  std::printf("[ties] quantized smooth field: %zu blocks, %zu tied, %zu skipped, mc33 differs on %zu\n", blocks, tied, skipped, differs);
  EXPECT_EQ(differs, 0u);
  EXPECT_EQ(skipped, 0u);
  EXPECT_GT(tied, blocks / 2);
}

// A real integer scan: the Colin27 MRI head (uint8, slope 1) in crops of 8^3
// samples where the crop's values straddle the threshold, at integer
// thresholds from the background to the white matter (Otsu's is 49).
TEST(Ties, MriHeadCropsAtIntegerThresholds) {
  ISOMESH_REQUIRE_DATA(head, "ch2.nii.gz");
  const DenseVolume v = read_volume(head);
  const Index3 n = v.dims();
  TrilinearReferenceOptions reference_options;
  reference_options.attempts = 11;
  reference_options.max_fine_samples = std::size_t(1) << 24;
  struct Crop {
    DenseVolume samples;
    double iso = 0.0;
  };
  std::vector<Crop> crops;
  Random rng(28, 0);
  const std::array<double, 5> thresholds{20.0, 49.0, 70.0, 85.0, 110.0};
  for (int attempt = 0; attempt < 20000 && crops.size() < 150; ++attempt) {
    const Index x = Index(rng.bits() % std::uint64_t(n[0] - 8)), y = Index(rng.bits() % std::uint64_t(n[1] - 8)),
                z = Index(rng.bits() % std::uint64_t(n[2] - 8));
    const double iso = thresholds[crops.size() % thresholds.size()];
    DenseVolume c = make_volume(8, 8, 8);
    bool above = false, below = false;
    for (Index k = 0; k < 8; ++k)
      for (Index j = 0; j < 8; ++j)
        for (Index i = 0; i < 8; ++i) {
          const float f = v.at(x + i, y + j, z + k);
          c.at(i, j, k) = f;
          (f >= iso ? above : below) = true;
        }
    if (above && below) crops.push_back({std::move(c), iso});
  }
  ASSERT_EQ(crops.size(), 150u);
  struct Row {
    bool skipped = false, tied = false, differs = false, differs_below = false;
  };
  const auto rows = parallel_map<Row>(crops.size(), [&](std::size_t i) {
    const Crop& c = crops[i];
    const TrilinearTopology r = trilinear_topology(c.samples, c.iso, reference_options);
    const Topology t = mc33_topology(c.samples, c.iso);
    return Row{!r.certified, r.tied, r.certified && t != topology_of(r), t != mc33_topology(c.samples, c.iso - 1e-6)};
  });
  std::size_t skipped = 0, tied = 0, differs = 0, below = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    skipped += rows[i].skipped;
    tied += rows[i].tied;
    differs += rows[i].differs;
    below += rows[i].differs_below;
    if (rows[i].differs || rows[i].differs_below) ADD_FAILURE() << "crop " << i << " at iso " << crops[i].iso << ": " << describe(crops[i].samples);
  }
  std::printf("[ties] MRI head crops: %zu crops of 8^3, %zu tied, %zu skipped; mc33 differs from the reference on %zu, from iso - 1e-6 on %zu\n",
              rows.size(), tied, skipped, differs, below);
  EXPECT_EQ(differs, 0u);
  EXPECT_EQ(below, 0u);
  EXPECT_LE(skipped * 10, rows.size());
  EXPECT_GT(tied * 2, rows.size());
}

// The mesher's own decisions: intervals where they can tell, exact arithmetic
// where they cannot, always the same answer as exact arithmetic alone. On
// every -2..2 cell with two or more loops, and random float cells.
std::array<int, detail::kMaxLoops> canonical(const detail::InteriorTopology& t, int loops) {
  std::array<int, detail::kMaxLoops> out{};
  for (int l = 0; l < loops; ++l) {
    out[std::size_t(l)] = l;
    for (int m = 0; m < l; ++m)
      if (t.component[std::size_t(m)] == t.component[std::size_t(l)]) {
        out[std::size_t(l)] = out[std::size_t(m)];
        break;
      }
  }
  return out;
}

TEST(Ties, FilteredDecisionsEqualExactOnes) {
  const detail::LoopTable& table = detail::loop_table();
  std::atomic<std::size_t> cells{0}, exact{0}, with_critical{0}, mismatches{0};
  auto check = [&](const double* g) {
    const int cs = detail::case_of(g);
    const detail::LoopSet& s = table.get(cs, detail::joined_faces(g, table.ambiguous(cs)));
    if (s.loop_count < 2) return;
    const detail::InteriorTopology a = detail::interior_topology(g, s), b = detail::interior_topology_exact(g, s);
    ++cells;
    exact += a.exact;
    with_critical += b.critical_points > 0;
    if (a.critical_points != b.critical_points || canonical(a, s.loop_count) != canonical(b, s.loop_count)) ++mismatches;
  };
  const std::size_t stride = heavy_stride();
  parallel_map<int>(390625 / stride, [&](std::size_t i) {
    double g[8];
    std::size_t x = i * stride;
    for (int q = 0; q < 8; ++q, x /= 5) g[q] = double(int(x % 5) - 2);
    check(g);
    return 0;
  });
  parallel_map<int>(100000 / stride, [&](std::size_t i) {
    Random rng(27, i);
    double g[8];
    for (double& x : g) x = double(float(rng.coin() ? rng.magnitude(3.0) : -rng.magnitude(3.0)));
    check(g);
    return 0;
  });
  std::printf("[ties] cell decisions: %zu cells with two or more loops, %zu with interior critical points, %zu decided exactly\n",
              cells.load(), with_critical.load(), exact.load());
  EXPECT_EQ(mismatches.load(), 0u);
  EXPECT_GT(exact.load() * stride, 10000u);
  EXPECT_GT(with_critical.load() * stride, 40000u);
}

}  // namespace
