#pragma once
// Samples in someone else's memory, read in place: a numpy array (any memory
// order, a strided slice, a stepped view) or any buffer with element strides.
// Sample (i, j, k) is data[i * strides[0] + j * strides[1] + k * strides[2]]
// (in elements; strides may be negative). Its value is the sample converted to
// float, as a float copy would hold it: so a mesher reading the view gives,
// sample for sample, the float copy's mesh, without making the copy.
#include "isomesh/core/grid_geometry.h"

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace isomesh {

enum class ElementType : std::uint8_t { uint8, int8, uint16, int16, uint32, int32, float32, float64 };

const char* to_string(ElementType type);
std::size_t element_bytes(ElementType type);

struct ArrayView {
  const void* data = nullptr;  // sample (0, 0, 0)
  ElementType type = ElementType::float32;
  GridGeometry geometry;      // dims, and where the samples sit in the world
  Index3 strides{0, 0, 0};    // in elements

  const Index3& dims() const { return geometry.dims; }
  // The view of the same memory with x fastest in the usual dense layout.
  static ArrayView dense(const void* data, ElementType type, const GridGeometry& geometry) {
    return {data, type, geometry, {1, geometry.dims[0], geometry.dims[0] * geometry.dims[1]}};
  }
};

// How a mesher reads a view's samples of type T: value(n) is the float value
// of the element n places from sample (0, 0, 0), n = i * strides[0] +
// j * strides[1] + k * strides[2].
template <typename T>
struct StridedReader {
  const T* samples = nullptr;
  Index3 strides{0, 0, 0};
  float value(Index n) const { return float(samples[n]); }
};

// Calls f(StridedReader<T>{...}) with T the view's element type.
template <typename F>
decltype(auto) visit(const ArrayView& view, F&& f) {
  auto reader = [&view](auto* typed) { return StridedReader<std::remove_cvref_t<decltype(*typed)>>{typed, view.strides}; };
  switch (view.type) {
    case ElementType::uint8: return f(reader(static_cast<const std::uint8_t*>(view.data)));
    case ElementType::int8: return f(reader(static_cast<const std::int8_t*>(view.data)));
    case ElementType::uint16: return f(reader(static_cast<const std::uint16_t*>(view.data)));
    case ElementType::int16: return f(reader(static_cast<const std::int16_t*>(view.data)));
    case ElementType::uint32: return f(reader(static_cast<const std::uint32_t*>(view.data)));
    case ElementType::int32: return f(reader(static_cast<const std::int32_t*>(view.data)));
    case ElementType::float64: return f(reader(static_cast<const double*>(view.data)));
    case ElementType::float32: break;
  }
  return f(reader(static_cast<const float*>(view.data)));
}

}  // namespace isomesh
