// The viewer needs an X server. Without one (DISPLAY unset, as under ctest on
// a headless machine) this test binary runs itself again under `xvfb-run -a`;
// listing the tests (gtest discovery at build time) needs no X server.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <vector>

int main(int argc, char** argv) {
  bool listing = false;
  for (int i = 1; i < argc; ++i) listing |= std::strcmp(argv[i], "--gtest_list_tests") == 0;
  const char* display = std::getenv("DISPLAY");
  if (!listing && (!display || !*display) && !std::getenv("ISOMESH_UNDER_XVFB")) {
    setenv("ISOMESH_UNDER_XVFB", "1", 1);
    std::vector<char*> args = {const_cast<char*>("xvfb-run"), const_cast<char*>("-a")};
    for (int i = 0; i < argc; ++i) args.push_back(argv[i]);
    args.push_back(nullptr);
    execvp("xvfb-run", args.data());
    std::cerr << "test_viewer: no X display and xvfb-run could not be started: " << std::strerror(errno) << '\n';
    return 1;
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
