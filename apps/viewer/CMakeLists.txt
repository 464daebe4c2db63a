# The VTK viewer (isomesh view). The only target that links VTK's rendering
# modules; the libraries below apps/ never do.
add_library(isomesh_viewer STATIC viewer.cpp background_mesher.cpp)
target_include_directories(isomesh_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isomesh_viewer
  PUBLIC isomesh_mesher isomesh_mesh isomesh_volume isomesh_core Threads::Threads
  PRIVATE isomesh_io VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::RenderingFreeType VTK::RenderingVolume VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle
    VTK::InteractionWidgets isomesh_build_options)
# VTK's object factories (OpenGL render window, FreeType text, volume mapper,
# interactor style) register through autoinit in whatever links this.
vtk_module_autoinit(TARGETS isomesh_viewer MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)

# isomesh-view: `isomesh view` (apps/isomesh/forwarding.h), beside isomesh.
add_executable(isomesh-view view_main.cpp view_command.cpp)
set_target_properties(isomesh-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(isomesh-view PRIVATE isomesh_viewer isomesh_cli isomesh_io isomesh_build_options)
target_link_options(isomesh-view PRIVATE -Wl,--as-needed)
