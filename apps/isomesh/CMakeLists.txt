# The commands and their shared option handling, as a library that the
# three executables link (forwarding.h): isomesh, the front end; isomesh-full,
# every command but view; isomesh-view (apps/viewer). Linked --as-needed, each
# loads only the shared libraries it calls.
add_library(isomesh_cli STATIC cli_main.cpp extract_command.cpp streamed_extraction.cpp memory_size.cpp sweep_command.cpp info_command.cpp render_command.cpp chart.cpp report.cpp
  non_finite_options.cpp grid_options.cpp volume_options.cpp bench_command.cpp bench_methods.cpp bench_raymarch.cpp peak_memory.cpp
  compare_command.cpp image_size_option.cpp threshold_choice.cpp resolution_goal.cpp sparse_input.cpp option_checks.cpp progress.cpp
  forwarding.cpp component_options.cpp listing_commands.cpp vector_options.cpp patient_frame.cpp camera_options.cpp compare_picture.cpp
  labels_command.cpp label_selection.cpp)
target_include_directories(isomesh_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(ISOMESH_WITH_MPI)
  target_compile_definitions(isomesh_cli PRIVATE ISOMESH_BUILT_WITH_MPI)  # --version says so
endif()
target_link_libraries(isomesh_cli PUBLIC CLI11::CLI11 isomesh_io isomesh_render isomesh_mesher isomesh_mesh isomesh_volume isomesh_field
  isomesh_core PRIVATE isomesh_peers isomesh_peers_vdb isomesh_peers_cgal nlohmann_json::nlohmann_json isomesh_build_options)

# extract under mpirun (distributed_extraction.h): isomesh-full alone links
# MPI, when the build finds it (Debian's libopenmpi-dev); the front end hands
# such runs on, and its stand-ins (front_stand_ins.cpp) say one process.
if(ISOMESH_WITH_MPI)
  add_library(isomesh_cli_mpi OBJECT mpi_session.cpp distributed_extraction.cpp)
  target_compile_definitions(isomesh_cli_mpi PRIVATE ISOMESH_HAVE_MPI)
  target_link_libraries(isomesh_cli_mpi PRIVATE isomesh_cli MPI::MPI_CXX isomesh_build_options)
else()
  add_library(isomesh_cli_mpi OBJECT mpi_session.cpp distributed_stand_in.cpp)
  target_link_libraries(isomesh_cli_mpi PRIVATE isomesh_cli isomesh_build_options)
endif()

add_executable(isomesh-full main.cpp $<TARGET_OBJECTS:isomesh_cli_mpi>)
set_target_properties(isomesh-full PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(isomesh-full PRIVATE isomesh_cli isomesh_build_options)
if(ISOMESH_WITH_MPI)
  target_link_libraries(isomesh-full PRIVATE MPI::MPI_CXX)
endif()
target_link_options(isomesh-full PRIVATE -Wl,--as-needed)

# The front end. Its stand-ins (the io layer's and front_stand_ins.cpp) come
# first on its link line, so that the linker takes none of the archive
# members that call VTK or OpenVDB.
add_executable(isomesh front_main.cpp front_stand_ins.cpp $<TARGET_OBJECTS:isomesh_io_without_libraries>)
set_target_properties(isomesh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(isomesh PRIVATE isomesh_cli isomesh_build_options)
target_link_options(isomesh PRIVATE -Wl,--as-needed)
# It runs both from the same folder.
add_dependencies(isomesh isomesh-full isomesh-view)
