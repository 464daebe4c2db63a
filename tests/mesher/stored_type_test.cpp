// Meshing samples at their stored type (8- and 16-bit integers read through
// their value table) gives exactly the mesh of their float copy: every
// type, value maps with and without scaling (negative slopes and values
// beyond float's range too), random and smooth fields, thresholds at sample
// values (ties), between them and outside the range, both methods.
#include "isomesh/mesher/inside_mask.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/sample_volume.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace isomesh {
namespace {

struct ValueMap {
  double slope, intercept;
};

template <typename T>
SampleVolume random_samples(const Index3& dims, ValueMap map, bool smooth, std::uint32_t seed) {
  GridGeometry g;
  g.dims = dims;
  g.spacing = Vec3(0.5, 1.25, 2.0);
  g.origin = Vec3(-3.0, 1.0, 0.5);
  SampleVolume v(g, std::is_same_v<T, std::uint8_t>    ? StoredType::uint8
                    : std::is_same_v<T, std::int8_t>   ? StoredType::int8
                    : std::is_same_v<T, std::uint16_t> ? StoredType::uint16
                                                       : StoredType::int16,
                 map.slope, map.intercept);
  std::mt19937 rng(seed);
  const double lo = double(std::numeric_limits<T>::lowest()), hi = double(std::numeric_limits<T>::max());
  // Few distinct values for the random field, so that ties are common.
  std::uniform_int_distribution<int> pick(0, 6);
  T* s = static_cast<T*>(v.stored_data());
  for (Index k = 0; k < dims[2]; ++k)
    for (Index j = 0; j < dims[1]; ++j)
      for (Index i = 0; i < dims[0]; ++i) {
        double x;
        if (smooth) {
          const double r = std::sqrt(std::pow(double(i) - 0.45 * double(dims[0]), 2) + std::pow(double(j) - 0.5 * double(dims[1]), 2) +
                                     std::pow(double(k) - 0.55 * double(dims[2]), 2));
          x = 1.0 - r / (0.4 * double(dims[0]));  // a ball, 1 at its centre
          x = lo + (hi - lo) * std::clamp(0.5 + 0.5 * x, 0.0, 1.0);
        } else {
          x = lo + (hi - lo) * double(pick(rng)) / 6.0;
        }
        s[g.linear(i, j, k)] = T(std::lround(x));
      }
  return v;
}

// Byte for byte (an empty buffer has no data pointer to compare).
template <typename Buffer>
bool same_bytes(const Buffer& a, const Buffer& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
}

void expect_same_mesh(const IndexedMesh& a, const IndexedMesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  EXPECT_TRUE(same_bytes(a.positions, b.positions));
  EXPECT_TRUE(same_bytes(a.normals, b.normals));
  EXPECT_TRUE(same_bytes(a.triangles, b.triangles));
}

// Thresholds: every distinct value of the volume (ties), midpoints between
// neighbours, and beyond both ends.
std::vector<double> thresholds(const SampleVolume& v) {
  std::vector<double> values;
  const std::vector<std::uint64_t>& counts = v.stored_counts();
  for (std::size_t s = 0; s < counts.size(); ++s)
    if (counts[s] > 0 && std::isfinite(v.value_table()[s])) values.push_back(v.value_table()[s]);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  std::vector<double> out;
  const std::size_t step = std::max<std::size_t>(1, values.size() / 12);
  for (std::size_t n = 0; n < values.size(); n += step) {
    out.push_back(values[n]);
    if (n + 1 < values.size()) out.push_back(0.5 * (values[n] + values[n + 1]));
  }
  if (!values.empty()) {
    out.push_back(values.front() - 1.0);
    out.push_back(values.back() + 1.0);
  }
  return out;
}

template <typename T>
void check_type(std::uint32_t seed) {
  const ValueMap maps[] = {{1.0, 0.0}, {2.5, -1000.0}, {-0.75, 12.0}, {1e-3, 0.25}, {1e36, 0.0}};
  int meshes = 0;
  for (const ValueMap& map : maps)
    for (bool smooth : {false, true}) {
      // nx past one 64-bit word, and not a multiple of it.
      const SampleVolume stored = random_samples<T>({70, 9, 7}, map, smooth, seed++);
      const DenseVolume floats = SampleVolume(stored).to_dense();
      // The float copy holds slope * stored + intercept, rounded to float.
      const T* s = static_cast<const T*>(stored.stored_data());
      for (std::size_t n = 0; n < floats.size(); ++n) {
        const double exact = map.slope * double(s[n]) + map.intercept;
        const float expected = std::abs(exact) > double(std::numeric_limits<float>::max()) ? float(std::copysign(INFINITY, exact))
                                                                                          : float(exact);
        ASSERT_EQ(floats.data()[n], expected) << n;
      }
      const ValueRange ra = stored.range(), rb = floats.range();
      EXPECT_EQ(ra.min, rb.min);
      EXPECT_EQ(ra.max, rb.max);
      EXPECT_EQ(ra.inf_count, rb.inf_count);
      EXPECT_EQ(ra.has_finite, rb.has_finite);
      for (double iso : thresholds(stored)) {
        SCOPED_TRACE(testing::Message() << "slope " << map.slope << " intercept " << map.intercept << (smooth ? " smooth" : " random")
                                        << " iso " << iso);
        const InsideMask ma(stored, iso), mb(floats, iso);
        for (Index k = 0; k < 7; ++k)
          for (Index j = 0; j < 9; ++j)
            ASSERT_EQ(std::memcmp(ma.row(j, k), mb.row(j, k), std::size_t(ma.words_per_row()) * 8), 0) << j << " " << k;
        for (MeshMethod method : all_mesh_methods()) {
          expect_same_mesh(extract_isosurface(stored, iso, method), extract_isosurface(floats, iso, method));
          ++meshes;
        }
      }
    }
  EXPECT_GT(meshes, 100);
}

TEST(StoredType, Uint8MeshesAsItsFloatCopy) { check_type<std::uint8_t>(1); }
TEST(StoredType, Int8MeshesAsItsFloatCopy) { check_type<std::int8_t>(100); }
TEST(StoredType, Uint16MeshesAsItsFloatCopy) { check_type<std::uint16_t>(200); }
TEST(StoredType, Int16MeshesAsItsFloatCopy) { check_type<std::int16_t>(300); }

TEST(StoredType, ValueTableAndRange) {
  GridGeometry g;
  g.dims = {3, 1, 1};
  SampleVolume v(g, StoredType::int16, 2.0, -1.0);
  auto* s = static_cast<std::int16_t*>(v.stored_data());
  s[0] = -32768;
  s[1] = 0;
  s[2] = 32767;
  EXPECT_EQ(v.value(0, 0, 0), -65537.0f);
  EXPECT_EQ(v.value(1, 0, 0), -1.0f);
  EXPECT_EQ(v.value(2, 0, 0), 65533.0f);
  const ValueRange r = v.range();
  EXPECT_EQ(r.min, -65537.0f);
  EXPECT_EQ(r.max, 65533.0f);
  EXPECT_EQ(v.bytes(), 6u);
  // Beyond float's range: infinity with its sign, counted as such.
  SampleVolume big(g, StoredType::int8, 1e38, 0.0);
  auto* b = static_cast<std::int8_t*>(big.stored_data());
  b[0] = -100;
  b[1] = 0;
  b[2] = 100;
  EXPECT_EQ(big.value(0, 0, 0), -std::numeric_limits<float>::infinity());
  EXPECT_EQ(big.value(2, 0, 0), std::numeric_limits<float>::infinity());
  EXPECT_EQ(big.range().inf_count, 2);
  EXPECT_EQ(big.range().min, 0.0f);
}

}  // namespace
}  // namespace isomesh
