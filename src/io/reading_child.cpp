#include "reading_child.h"

#include "isomesh/core/error.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <system_error>

namespace isomesh::detail {
namespace fs = std::filesystem;

ReadingChild::ReadingChild(const fs::path& source, std::string reader, int seconds, const std::function<void(int fd)>& body)
    : source_(source), reader_(std::move(reader)), seconds_(seconds) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "pipe");
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::system_error(e, std::generic_category(), "fork");
  }
  if (pid == 0) {
    // Die with the parent; if it died before this took hold, the child now
    // belongs to another process (init or a subreaper) and must not run on.
    if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) ::_exit(5);
    ::close(fds[0]);
    // Whatever a damaged file makes the library (or a sanitizer's abort)
    // print would break the one-line error the parent gives.
    if (const int null = ::open("/dev/null", O_WRONLY); null >= 0) {
      ::dup2(null, STDERR_FILENO);
      ::close(null);
    }
    try {
      body(fds[1]);
    } catch (...) {
      ::_exit(4);
    }
    ::_exit(0);  // no atexit handlers, no TBB teardown: only this thread exists here
  }
  ::close(fds[1]);
  pid_ = pid;
  fd_ = fds[0];
}

ReadingChild::~ReadingChild() {
  ::close(fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
}

void ReadingChild::read(void* data, std::size_t n) {
  auto* p = static_cast<char*>(data);
  while (n > 0) {
    pollfd pfd{fd_, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, seconds_ * 1000);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      ::kill(pid_, SIGKILL);
      throw InputError(source_.string() + ": " + reader_ + " did not finish reading it in " + std::to_string(seconds_) +
                       " s (a damaged file?)");
    }
    const ssize_t r = ::read(fd_, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) child_ended();
    p += r;
    n -= std::size_t(r);
  }
}

std::string ReadingChild::get_string(std::size_t max) {
  const auto n = get<std::uint32_t>();
  if (n > max) throw InputError(source_.string() + ": " + reader_ + " reader: bad message from the reading process");
  std::string s(n, '\0');
  read(s.data(), n);
  return s;
}

void ReadingChild::finish() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
}

void ReadingChild::child_ended() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  const std::string at = source_.string() + ": ";
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGXCPU || sig == SIGKILL)
      throw InputError(at + reader_ + " did not finish reading it in " + std::to_string(seconds_) + " s of CPU time (a damaged file?)");
    throw InputError(at + reader_ + " crashed reading it (" + strsignal(sig) + "; a damaged file?)");
  }
  throw InputError(at + reader_ + " cannot read it (its reading process ended early, exit code " +
                   std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + "; a damaged file?)");
}

void child_write(int fd, const void* data, std::size_t n) {
  const auto* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) ::_exit(3);  // the parent is gone
    p += w;
    n -= std::size_t(w);
  }
}

void child_send_string(int fd, const std::string& s) {
  child_send(fd, std::uint32_t(s.size()));
  child_write(fd, s.data(), s.size());
}

}  // namespace isomesh::detail
