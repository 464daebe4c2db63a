#pragma once
// A forked child process that reads a file with a library that trusts its
// input (OpenVDB), so that whatever a damaged file makes the library do
// (allocate gigabytes, loop, crash) ends as one InputError line in the
// caller. The child sends its results through a pipe; the caller reads them
// with a time limit. Internal to the io layer.
//
// The child dies with the process that made it (PR_SET_PDEATHSIG, and a
// check that closes the race with a parent killed before that took hold):
// a reading child must not spin on, orphaned, after its caller was killed.
// Linux delivers that signal when the thread that forked ends, so a
// ReadingChild is for threads that outlive it (the main thread, a pool's).
#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <string>

namespace isomesh::detail {

class ReadingChild {
 public:
  // Forks; the child runs body(fd) with its standard error on /dev/null
  // (what it has to say goes through fd), then exits. `reader` names the
  // library in messages ("OpenVDB"); `seconds` bounds each wait for data.
  ReadingChild(const std::filesystem::path& source, std::string reader, int seconds, const std::function<void(int fd)>& body);
  // Kills the child if it still runs, and reaps it.
  ~ReadingChild();
  ReadingChild(const ReadingChild&) = delete;
  ReadingChild& operator=(const ReadingChild&) = delete;

  // Exactly n bytes, or an InputError saying why there are none: the
  // child's crash, exit, or the time limit.
  void read(void* data, std::size_t n);
  template <class T>
  T get() {
    T v;
    read(&v, sizeof v);
    return v;
  }
  // A string the child sent with send_string, of at most `max` bytes.
  std::string get_string(std::size_t max);
  // Waits for the child's exit once everything was received.
  void finish();

  pid_t pid() const { return pid_; }

 private:
  [[noreturn]] void child_ended();

  std::filesystem::path source_;
  std::string reader_;
  pid_t pid_ = -1;
  int fd_ = -1;
  int seconds_;
};

// For the child's body: all n bytes to fd, or _exit (the parent is gone).
void child_write(int fd, const void* data, std::size_t n);
template <class T>
void child_send(int fd, const T& v) {
  child_write(fd, &v, sizeof v);
}
void child_send_string(int fd, const std::string& s);

}  // namespace isomesh::detail
