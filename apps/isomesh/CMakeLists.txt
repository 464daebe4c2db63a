add_executable(isomesh main.cpp extract_command.cpp sweep_command.cpp info_command.cpp render_command.cpp chart.cpp report.cpp non_finite_options.cpp grid_options.cpp
  volume_options.cpp view_command.cpp bench_command.cpp bench_methods.cpp bench_raymarch.cpp peak_memory.cpp
  compare_command.cpp image_size_option.cpp threshold_choice.cpp resolution_goal.cpp sparse_input.cpp
  option_checks.cpp progress.cpp)
set_target_properties(isomesh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(isomesh PRIVATE isomesh_viewer isomesh_peers isomesh_peers_vdb isomesh_peers_cgal isomesh_io isomesh_render
  isomesh_mesher isomesh_mesh isomesh_volume isomesh_field isomesh_core
  CLI11::CLI11 nlohmann_json::nlohmann_json isomesh_build_options)
