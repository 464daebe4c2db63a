#pragma once
// What the binding files of the Python module share (private to python/).
#include "numpy_view.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace isomesh::python {

namespace py = pybind11;

// A numpy array that owns a moved-in library buffer (no copy out).
template <typename Buffer, typename Element>
py::array owning_array(Buffer&& buffer, std::vector<py::ssize_t> shape) {
  auto* owner = new Buffer(std::move(buffer));
  py::capsule free_it(owner, [](void* p) { delete static_cast<Buffer*>(p); });
  std::vector<py::ssize_t> strides(shape.size());
  py::ssize_t s = sizeof(Element);
  for (std::size_t d = shape.size(); d-- > 0;) {
    strides[d] = s;
    s *= shape[d];
  }
  return py::array(py::dtype::of<Element>(), std::move(shape), std::move(strides), reinterpret_cast<const Element*>(owner->data()),
                   free_it);
}

// The parts of the module, each adding its functions and classes.
void add_marching_cubes(py::module_& m);
void add_library(py::module_& m);

}  // namespace isomesh::python
