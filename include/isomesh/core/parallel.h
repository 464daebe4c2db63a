#pragma once
// Thread-count control shared by every parallel algorithm (TBB underneath).
#include <memory>

namespace isomesh {

// While alive, limits TBB to `threads` worker threads (0 = all cores).
// Throws std::invalid_argument outside 0..max_thread_count().
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Number of hardware threads TBB would use by default.
int default_thread_count();

// The most threads a ThreadLimit takes: 4 x the hardware threads. More only
// adds stacks and scheduling (2^31 threads asked for grew past 6 GB).
int max_thread_count();

}  // namespace isomesh
