isomesh_add_test(test_sparse sparse
  SOURCES sparse_test.cpp
  LIBS isomesh_io isomesh_mesher isomesh_mesh isomesh_volume isomesh_field TBB::tbb)
