# The Python module `isomesh` (pybind11 and numpy, Debian's pybind11-dev,
# python3-numpy and python3-dev): built when they are present, skipped with a
# line saying so when not. The package is laid out in build/python/isomesh
# (PYTHONPATH=build/python) and installed into the interpreter's
# dist-packages under the install prefix by `cmake --install build`.
#
# Debian's /usr/bin/python3 is preferred: a `python3` first on the PATH may be
# another interpreter without Debian's numpy.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the isomesh module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG)
endif()
if(NOT (Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND))
  message(STATUS "isomesh: the Python module is not built (needs python3-dev, python3-numpy and pybind11-dev)")
  set(ISOMESH_PYTHON_MODULE OFF PARENT_SCOPE)
  return()
endif()
set(ISOMESH_PYTHON_MODULE ON PARENT_SCOPE)

# The module is a shared object: the static libraries it links are compiled
# position-independent, and only they (not the tests or the executables).
foreach(lib isomesh_core isomesh_field isomesh_volume isomesh_mesh isomesh_mesher isomesh_render isomesh_io isomesh_cell_topology)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()

set(package_dir ${PROJECT_BINARY_DIR}/python/isomesh)
pybind11_add_module(isomesh_python MODULE module.cpp numpy_view.cpp marching_cubes_binding.cpp library_binding.cpp)
set_target_properties(isomesh_python PROPERTIES OUTPUT_NAME _isomesh LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(isomesh_python PRIVATE isomesh_mesher isomesh_io TBB::tbb isomesh_build_options)
target_compile_options(isomesh_python PRIVATE -Wno-shadow)  # pybind11's own headers

# The pure-Python half, copied next to the compiled one.
set(python_sources isomesh/__init__.py)
foreach(f IN LISTS python_sources)
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/${f} COPYONLY)
endforeach()
# The version, from the project's one source (CMakeLists.txt's project()).
file(CONFIGURE OUTPUT ${package_dir}/_version.py CONTENT "__version__ = \"${PROJECT_VERSION}\"\n")

set(ISOMESH_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where `cmake --install` puts the Python package, under the prefix")
install(TARGETS isomesh_python LIBRARY DESTINATION ${ISOMESH_PYTHON_INSTALL_DIR}/isomesh COMPONENT python)
install(FILES ${python_sources} ${package_dir}/_version.py DESTINATION ${ISOMESH_PYTHON_INSTALL_DIR}/isomesh COMPONENT python)
