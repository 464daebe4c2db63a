# The viewer needs an X server: without one, the binary re-runs itself under
# xvfb-run (xvfb_main.cpp; scripts/setup.sh installs xvfb).
isomesh_add_test(test_viewer viewer HEAVY "LabelView.AtlasTimings"
  SOURCES xvfb_main.cpp viewer_test.cpp background_mesher_test.cpp view_cli_test.cpp label_view_test.cpp
  LIBS isomesh_viewer isomesh_io isomesh_test_data nlohmann_json::nlohmann_json)
target_include_directories(test_viewer PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_definitions(test_viewer PRIVATE ISOMESH_EXE="$<TARGET_FILE:isomesh>")
add_dependencies(test_viewer isomesh isomesh-view)
