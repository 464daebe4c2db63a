isomesh_add_test(test_mesher mesher
  SOURCES mc_table_test.cpp marching_cubes_test.cpp stored_type_test.cpp block_skip_test.cpp resolution_search_test.cpp mc_accuracy_test.cpp mc33_test.cpp orientation_test.cpp array_view_test.cpp slab_mesher_test.cpp
  LIBS isomesh_mesher isomesh_field isomesh_peers isomesh_test_cgal VTK::CommonDataModel)

# Label maps: discrete marching cubes per label and the interface mesh; VTK's
# label-map peers (peers/vtk_discrete_peer.h) against marching cubes of each
# label's indicator and against ours; the atlas timing (data cache) is heavy.
isomesh_add_test(test_labels mesher
  HEAVY "VtkDiscreteAal.*"
  SOURCES label_surfaces_test.cpp vtk_discrete_peer_test.cpp label_peer_test.cpp
  LIBS isomesh_mesher isomesh_mesh isomesh_io isomesh_peers isomesh_peers_discrete isomesh_test_data)
