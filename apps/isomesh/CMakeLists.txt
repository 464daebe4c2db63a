add_executable(isomesh main.cpp extract_command.cpp sweep_command.cpp info_command.cpp render_command.cpp chart.cpp report.cpp non_finite_options.cpp grid_options.cpp
  volume_options.cpp)
set_target_properties(isomesh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(isomesh PRIVATE isomesh_io isomesh_render isomesh_mesher isomesh_mesh isomesh_volume isomesh_field isomesh_core
  CLI11::CLI11 nlohmann_json::nlohmann_json isomesh_build_options)
