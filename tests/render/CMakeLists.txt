isomesh_add_test(test_render render
  SOURCES camera_test.cpp surface_shading_test.cpp iso_marcher_test.cpp mesh_raycaster_test.cpp surface_comparison_test.cpp
    iso_mesh_agreement_test.cpp hit_accuracy_test.cpp phase_test.cpp transfer_test.cpp volume_marcher_test.cpp
    tone_map_test.cpp bitmap_font_test.cpp visible_bounds_test.cpp
  LIBS isomesh_render isomesh_mesher isomesh_io isomesh_field isomesh_test_data)
