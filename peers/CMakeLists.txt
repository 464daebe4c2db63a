# Adapters to peer implementations, for tests, benchmarks and `isomesh bench`.
add_library(isomesh_peers STATIC vtk_peer.cpp)
target_include_directories(isomesh_peers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isomesh_peers PUBLIC isomesh_volume isomesh_mesh
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore isomesh_build_options)
# VTK 9.1's vtkSMPTools.h declares constructors as `X<T>(...)`, which C++20
# rejects; this file is the only one that includes it.
set_target_properties(isomesh_peers PROPERTIES CXX_STANDARD 17)

# VTK's label-map contouring (vtkDiscreteFlyingEdges3D, vtkDiscreteMarchingCubes:
# VTK::FiltersGeneral) on the project's SampleVolume. C++20: it does not include
# vtkSMPTools.h (the thread count is vtk_peer.h's set_vtk_threads).
add_library(isomesh_peers_discrete STATIC vtk_discrete_peer.cpp)
target_include_directories(isomesh_peers_discrete PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isomesh_peers_discrete PUBLIC isomesh_volume isomesh_mesh isomesh_io
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersGeneral isomesh_build_options)

# OpenVDB's volumeToMesh (C++20 is fine here).
add_library(isomesh_peers_vdb STATIC openvdb_peer.cpp)
target_include_directories(isomesh_peers_vdb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isomesh_peers_vdb PUBLIC isomesh_volume isomesh_mesh PRIVATE OpenVDB::openvdb isomesh_build_options)

# CGAL's Surface_mesher on the implicit function (the slow reference).
add_library(isomesh_peers_cgal STATIC cgal_peer.cpp)
target_include_directories(isomesh_peers_cgal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isomesh_peers_cgal PUBLIC isomesh_field isomesh_mesh PRIVATE CGAL::CGAL isomesh_build_options)
