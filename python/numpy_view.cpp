#include "numpy_view.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

namespace isomesh::python {

std::optional<ElementType> element_type(const py::dtype& d) {
  if (d.is(py::dtype::of<std::uint8_t>())) return ElementType::uint8;
  if (d.is(py::dtype::of<std::int8_t>())) return ElementType::int8;
  if (d.is(py::dtype::of<std::uint16_t>())) return ElementType::uint16;
  if (d.is(py::dtype::of<std::int16_t>())) return ElementType::int16;
  if (d.is(py::dtype::of<std::uint32_t>())) return ElementType::uint32;
  if (d.is(py::dtype::of<std::int32_t>())) return ElementType::int32;
  if (d.is(py::dtype::of<float>())) return ElementType::float32;
  if (d.is(py::dtype::of<double>())) return ElementType::float64;
  return std::nullopt;
}

bool readable_in_place(const py::array& a) {
  const auto type = element_type(a.dtype());
  if (!type || a.ndim() != 3 || !a.dtype().attr("isnative").cast<bool>()) return false;
  for (py::ssize_t d = 0; d < 3; ++d)
    if (a.strides(d) % py::ssize_t(element_bytes(*type)) != 0) return false;
  return true;
}

std::array<int, 3> memory_order(const py::array& a) {
  std::array<int, 3> axis{2, 1, 0};  // stable from the last axis: C order keeps x = axis 2
  std::stable_sort(axis.begin(), axis.end(), [&](int p, int q) { return std::abs(a.strides(p)) < std::abs(a.strides(q)); });
  return axis;
}

ArrayView numpy_view(const py::array& a, const std::array<int, 3>& axis, Index step) {
  ArrayView v;
  v.data = a.data();
  v.type = *element_type(a.dtype());
  const auto bytes = py::ssize_t(element_bytes(v.type));
  for (std::size_t c = 0; c < 3; ++c) {
    v.geometry.dims[c] = (Index(a.shape(axis[c])) - 1) / step + 1;
    v.geometry.spacing[int(c)] = double(step);
    v.strides[c] = Index(a.strides(axis[c]) / bytes) * step;
  }
  return v;
}

}  // namespace isomesh::python
