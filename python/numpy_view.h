#pragma once
// numpy arrays as the library's ArrayView, read in place (private to python/).
#include "isomesh/volume/array_view.h"

#include <pybind11/numpy.h>

#include <array>
#include <optional>

namespace isomesh::python {

namespace py = pybind11;

// The element type of a dtype the library reads in place, if it is one.
std::optional<ElementType> element_type(const py::dtype& d);

// A 3-D array of such a dtype, in native byte order, with strides of whole
// elements: what numpy_view() takes.
bool readable_in_place(const py::array& a);

// Array axes by increasing stride (C order: {2, 1, 0}), so that the grid's x
// rows are read in memory order whatever the layout.
std::array<int, 3> memory_order(const py::array& a);

// The array (readable_in_place) as a grid whose axis c is array axis
// axis[c], every `step`-th sample: dims (n - 1) / step + 1, spacing `step`,
// origin 0, identity axes.
ArrayView numpy_view(const py::array& a, const std::array<int, 3>& axis, Index step = 1);

}  // namespace isomesh::python
