# The exact cell decisions take CGAL's interval and exact number types, and
# CGAL's compile options with them (-frounding-math, which intervals need):
# one object library, so the options reach that file and no other.
add_library(isomesh_cell_topology OBJECT cell_topology.cpp)
target_link_libraries(isomesh_cell_topology PRIVATE isomesh_core CGAL::CGAL isomesh_build_options)

add_library(isomesh_mesher
  mc_table.cpp
  vtk_case_triangles.cpp
  inside_mask.cpp
  method.cpp
  marching_cubes.cpp
  loop_table.cpp
  marching_cubes_33.cpp
  resolution_search.cpp
  sparse_marching_cubes.cpp
)
target_link_libraries(isomesh_mesher PUBLIC isomesh_core isomesh_volume isomesh_mesh PRIVATE isomesh_cell_topology TBB::tbb VTK::CommonDataModel
  isomesh_build_options)
