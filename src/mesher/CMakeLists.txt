add_library(isomesh_mesher
  mc_table.cpp
  vtk_case_triangles.cpp
  inside_mask.cpp
  method.cpp
  marching_cubes.cpp
  loop_table.cpp
  cell_topology.cpp
  marching_cubes_33.cpp
  resolution_search.cpp
  sparse_marching_cubes.cpp
)
target_link_libraries(isomesh_mesher PUBLIC isomesh_core isomesh_volume isomesh_mesh PRIVATE TBB::tbb VTK::CommonDataModel CGAL::CGAL isomesh_build_options)
