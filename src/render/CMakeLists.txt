add_library(isomesh_render
  camera.cpp
  phase.cpp
  transfer.cpp
  occupancy_grid.cpp
  volume_marcher.cpp
  fog.cpp
)
target_link_libraries(isomesh_render PUBLIC isomesh_core isomesh_volume isomesh_mesh PRIVATE TBB::tbb isomesh_build_options)
