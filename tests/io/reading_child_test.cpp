// The forked reading child (src/io/reading_child.h): it dies with the
// process that made it, and its failures reach the caller as InputError.
//
// The death test builds the situation of the bug: a process P starts a
// reading child C whose body spins at full CPU (as OpenVDB did on a damaged
// count) and is killed with SIGKILL. A watcher process W above P is made a
// child subreaper, so that the orphaned C is reparented to W and W can
// waitpid for it: C must end, by SIGKILL, within a few seconds (without the
// fix it spins until the watcher gives up and kills it).
#include "reading_child.h"

#include "isomesh/core/error.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <thread>

namespace isomesh::detail {
namespace {

// Exit codes of the watcher.
enum : int { kChildDied = 0, kChildLived = 1, kSetupFailed = 2 };

// Runs in W: starts P, learns C's pid from P, kills P, waits for C.
[[noreturn]] void watch() {
  if (::prctl(PR_SET_CHILD_SUBREAPER, 1) != 0) ::_exit(kSetupFailed);
  int fds[2], ready[2];
  if (::pipe(fds) != 0 || ::pipe(ready) != 0) ::_exit(kSetupFailed);
  const pid_t parent = ::fork();
  if (parent < 0) ::_exit(kSetupFailed);
  if (parent == 0) {
    ::close(fds[0]);
    ReadingChild child("spin.vdb", "test", 600, [&](int) {
      // Past its start-up (and its check for a parent already gone): busy,
      // as OpenVDB was on a damaged count.
      if (::write(ready[1], "r", 1) != 1) ::_exit(kSetupFailed);
      for (;;) asm volatile("" ::: "memory");
    });
    const pid_t c = child.pid();
    if (::write(fds[1], &c, sizeof c) != sizeof c) ::_exit(kSetupFailed);
    for (;;) ::pause();  // until killed
  }
  ::close(fds[1]);
  pid_t child = -1;
  if (::read(fds[0], &child, sizeof child) != sizeof child) ::_exit(kSetupFailed);
  char r = 0;
  if (::read(ready[0], &r, 1) != 1) ::_exit(kSetupFailed);
  ::kill(parent, SIGKILL);
  int status = 0;
  if (::waitpid(parent, &status, 0) != parent) ::_exit(kSetupFailed);
  // C is now W's child (the subreaper's): wait up to 10 s for its end.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < until) {
    const pid_t w = ::waitpid(child, &status, WNOHANG);
    if (w == child) ::_exit(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL ? kChildDied : kChildLived);
    if (w < 0) ::_exit(kSetupFailed);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(child, SIGKILL);
  ::waitpid(child, &status, 0);
  ::_exit(kChildLived);
}

TEST(ReadingChild, DiesWithItsParent) {
  const pid_t watcher = ::fork();
  ASSERT_GE(watcher, 0);
  if (watcher == 0) watch();
  int status = 0;
  ASSERT_EQ(::waitpid(watcher, &status, 0), watcher);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), kChildDied) << "1: the reading child outlived its killed parent; 2: the test's setup failed";
}

TEST(ReadingChild, DeliversWhatTheChildSends) {
  ReadingChild child("a.vdb", "test", 60, [](int fd) {
    child_send(fd, std::uint32_t(42));
    child_send_string(fd, "hello");
  });
  EXPECT_EQ(child.get<std::uint32_t>(), 42u);
  EXPECT_EQ(child.get_string(100), "hello");
  child.finish();
}

TEST(ReadingChild, ACrashOrAnEarlyExitIsAnInputErrorNamingTheFile) {
  try {
    ReadingChild child("crash.vdb", "Lib", 60, [](int) {
      ::signal(SIGSEGV, SIG_DFL);  // a sanitizer's handler would turn the crash into an exit
      ::raise(SIGSEGV);
    });
    (void)child.get<std::uint32_t>();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("crash.vdb: Lib crashed reading it (", 0), 0u) << e.what();
  }
  try {
    ReadingChild child("short.vdb", "Lib", 60, [](int fd) { child_send(fd, std::uint8_t(1)); });
    (void)child.get<std::uint32_t>();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "short.vdb: Lib cannot read it (its reading process ended early, exit code 0; a damaged file?)");
  }
}

TEST(ReadingChild, ASilentChildTimesOut) {
  try {
    ReadingChild child("slow.vdb", "Lib", 1, [](int) {
      for (;;) ::pause();
    });
    (void)child.get<std::uint32_t>();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "slow.vdb: Lib did not finish reading it in 1 s (a damaged file?)");
  }
}

}  // namespace
}  // namespace isomesh::detail
