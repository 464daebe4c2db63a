add_library(isomesh_mesh
  tri_mesh.cpp
  measures.cpp
  surface_error.cpp
  surface_refinement.cpp
  simplification.cpp
  unreferenced_vertices.cpp
  component_filter.cpp
  labeled_mesh.cpp
)
# surface_error measures a mesh against a field (the layer below).
target_link_libraries(isomesh_mesh PUBLIC isomesh_core isomesh_field OpenMeshCore PRIVATE OpenMeshTools TBB::tbb isomesh_build_options)
