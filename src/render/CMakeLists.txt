add_library(isomesh_render
  camera.cpp
  surface_shading.cpp
  surface_images.cpp
  iso_marcher.cpp
  mesh_raycaster.cpp
  surface_comparison.cpp
  phase.cpp
  transfer.cpp
  occupancy_grid.cpp
  volume_marcher.cpp
  fog.cpp
  default_transfer.cpp
  hit_accuracy.cpp
)
target_link_libraries(isomesh_render PUBLIC isomesh_core isomesh_field isomesh_volume isomesh_mesh PRIVATE TBB::tbb CGAL::CGAL isomesh_build_options)
