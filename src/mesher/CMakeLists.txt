# The exact cell decisions take CGAL's interval and exact number types, and
# CGAL's compile options with them (-frounding-math, which intervals need):
# one object library, so the options reach that file and no other.
add_library(isomesh_cell_topology OBJECT cell_topology.cpp)
target_link_libraries(isomesh_cell_topology PRIVATE isomesh_core CGAL::CGAL isomesh_build_options)

# VTK's case table, derived from VTK at build time (vtk_case_triangles.h), so
# that the mesher itself does not link VTK. Leak checks are off for the tool:
# under the sanitizers they would fail the build on VTK's own allocations.
add_executable(write_vtk_case_table write_vtk_case_table.cpp vtk_case_derivation.cpp edge_corners.cpp)
target_include_directories(write_vtk_case_table PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(write_vtk_case_table PRIVATE VTK::CommonDataModel isomesh_build_options)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/vtk_case_table.cpp
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:write_vtk_case_table> ${CMAKE_CURRENT_BINARY_DIR}/vtk_case_table.cpp
  DEPENDS write_vtk_case_table
  COMMENT "Deriving the marching-cubes case table from VTK's")

add_library(isomesh_mesher
  mc_table.cpp
  edge_corners.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/vtk_case_table.cpp
  inside_mask.cpp
  cell_selection.cpp
  method.cpp
  marching_cubes.cpp
  loop_table.cpp
  marching_cubes_33.cpp
  resolution_search.cpp
  sparse_marching_cubes.cpp
  slab_mesher.cpp
  label_samples.cpp
  label_surfaces.cpp
  label_interfaces.cpp
)
# The cell decisions' objects go into this archive (not linked as a target,
# which the installed package would then have to carry), CGAL's libraries
# (GMP, MPFR) with them, its compile options not.
target_sources(isomesh_mesher PRIVATE $<TARGET_OBJECTS:isomesh_cell_topology>)
target_link_libraries(isomesh_mesher PUBLIC isomesh_core isomesh_volume isomesh_mesh PRIVATE $<LINK_ONLY:CGAL::CGAL> TBB::tbb
  isomesh_build_options)
target_include_directories(isomesh_mesher PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
