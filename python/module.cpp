// The compiled half of the Python module `isomesh` (imported as
// isomesh._isomesh; python/isomesh/__init__.py is the public face). Thin:
// numpy arrays in, read in place; numpy arrays out, owning the library's own
// buffers; the GIL released while the library works; the library's errors as
// Python's (InputError as ValueError, OutputError as OSError), their
// one-line messages unchanged.
#include "bindings.h"
#include "isomesh/core/error.h"

PYBIND11_MODULE(_isomesh, m) {
  namespace py = pybind11;
  m.doc() = "isomesh's compiled core; use the package isomesh.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const isomesh::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const isomesh::OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  isomesh::python::add_marching_cubes(m);
  isomesh::python::add_library(m);
}
