# Topology against the trilinear interpolant (issue 3): the reference
# (trilinear_reference.h), its validation against the literature, and every
# meshing method against it (cells, blocks, closed embeddings, CGAL).
# The reference is a library: the stability tests check tied fields with it.
add_library(isomesh_test_reference STATIC trilinear_reference.cpp)
target_include_directories(isomesh_test_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isomesh_test_reference PUBLIC isomesh_mesher isomesh_mesh isomesh_volume PRIVATE isomesh_build_options)

isomesh_add_test(test_topology topology
  SOURCES topology_support.cpp trilinear_reference_test.cpp method_topology_test.cpp closed_surface_test.cpp
    threshold_sweep_test.cpp ties_test.cpp
  LIBS isomesh_test_reference isomesh_mesher isomesh_mesh isomesh_field isomesh_volume isomesh_test_cgal isomesh_io isomesh_test_data TBB::tbb
  HEAVY "Ties.EveryIntegerCellFromMinus2To2:Ties.FilteredDecisionsEqualExactOnes:Ties.IntegerBlocks*")
# ties_test.cpp checks the mesher's private cell decisions (src/mesher/cell_topology.h) too.
target_include_directories(test_topology PRIVATE ${PROJECT_SOURCE_DIR}/src/mesher)
