# Install rules and packaging (included by the top CMakeLists.txt):
#   cmake --install build [--prefix P]   the commands (bin/), the public headers
#     (include/isomesh/), the static libraries (lib/), the CMake package
#     (lib/cmake/isomesh/: isomesh::isomesh and one target per layer), the
#     Python module (component python, see python/CMakeLists.txt);
#   cpack -G DEB (in the build folder)   a .deb of the same, its Depends
#     computed by dpkg-shlibdeps from the executables' shared libraries.
# No pkg-config file: the libraries are static and need VTK's, OpenVDB's and
# CGAL's CMake packages to link, which a .pc file cannot name.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(_layers core field volume mesh mesher render io)
foreach(layer IN LISTS _layers)
  set_target_properties(isomesh_${layer} PROPERTIES EXPORT_NAME ${layer})
endforeach()
# Every layer at once.
add_library(isomesh_all INTERFACE)
set_target_properties(isomesh_all PROPERTIES EXPORT_NAME isomesh)
foreach(layer IN LISTS _layers)
  target_link_libraries(isomesh_all INTERFACE isomesh_${layer})
endforeach()
add_library(isomesh::isomesh ALIAS isomesh_all)

list(TRANSFORM _layers PREPEND isomesh_ OUTPUT_VARIABLE _layer_targets)
# isomesh_build_options is only in the libraries' link interface (as
# LINK_ONLY: its warnings and -march stay ours); exported so that it resolves.
install(TARGETS ${_layer_targets} isomesh_all isomesh_build_options EXPORT isomeshTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/isomesh ${PROJECT_BINARY_DIR}/include/isomesh
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
install(EXPORT isomeshTargets NAMESPACE isomesh:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/isomesh COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/isomeshConfig.cmake.in ${PROJECT_BINARY_DIR}/isomeshConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/isomesh)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/isomeshConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/isomeshConfig.cmake ${PROJECT_BINARY_DIR}/isomeshConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/isomesh COMPONENT development)

# isomesh(1), made from the commands' own --help (cmake/make_man_page.cmake)
# whenever they are rebuilt, so that page and help agree.
set(ISOMESH_MAN_PAGE ${PROJECT_BINARY_DIR}/man/isomesh.1)
add_custom_command(OUTPUT ${ISOMESH_MAN_PAGE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
  COMMAND ${CMAKE_COMMAND} -DBIN=${PROJECT_BINARY_DIR}/bin -DOUT=${ISOMESH_MAN_PAGE} -DVERSION=${PROJECT_VERSION}
    -P ${PROJECT_SOURCE_DIR}/cmake/make_man_page.cmake
  DEPENDS isomesh isomesh-full isomesh-view ${PROJECT_SOURCE_DIR}/cmake/make_man_page.cmake
  COMMENT "Writing isomesh(1) from the commands' --help")
add_custom_target(man_page ALL DEPENDS ${ISOMESH_MAN_PAGE})
install(FILES ${ISOMESH_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT commands)

# The three executables, in one folder (they run each other from there).
install(TARGETS isomesh isomesh-full isomesh-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT commands)

set(CPACK_PACKAGE_NAME isomesh)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "isomesh maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Isosurface meshes from scans and procedural densities, measured")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Depends from the executables' and the module's shared libraries (Debian's package names).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The Python module needs numpy; building against the static libraries needs
# the -dev packages the CMake package finds.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-numpy")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libvtk9-dev, libopenvdb-dev, libcgal-dev, libopenmesh-dev, libglm-dev, libtbb-dev, nlohmann-json3-dev, libboost-iostreams-dev")
include(CPack)
