isomesh_add_test(test_mesh mesh
  SOURCES measures_test.cpp reference_measures_test.cpp tri_mesh_test.cpp cgal_cross_check_test.cpp surface_error_test.cpp surface_refinement_test.cpp simplification_test.cpp
  LIBS isomesh_mesh isomesh_mesher isomesh_volume isomesh_test_cgal)
