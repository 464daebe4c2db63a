# Topology against the trilinear interpolant (issue 3): the reference
# (trilinear_reference.h), its validation against the literature, and every
# meshing method against it (cells, blocks, closed embeddings, CGAL).
isomesh_add_test(test_topology topology
  SOURCES trilinear_reference.cpp topology_support.cpp trilinear_reference_test.cpp method_topology_test.cpp closed_surface_test.cpp
    threshold_sweep_test.cpp ties_test.cpp
  LIBS isomesh_mesher isomesh_mesh isomesh_field isomesh_volume isomesh_test_cgal TBB::tbb)
