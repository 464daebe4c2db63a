#include "peak_memory.h"

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

namespace isomesh::cli {

std::size_t resident_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long size = 0, resident = 0;
  const int n = std::fscanf(f, "%lu %lu", &size, &resident);
  std::fclose(f);
  return n == 2 ? std::size_t(resident) * std::size_t(::sysconf(_SC_PAGESIZE)) : 0;
}

void release_freed_memory() {
  // A fixed mmap threshold stops glibc from raising it after large frees
  // (which would keep later large buffers in the heap, out of the resident
  // set's sight once reused); the trim returns what the heap holds free.
  static const bool fixed = mallopt(M_MMAP_THRESHOLD, 1 << 20) == 1;
  (void)fixed;
  malloc_trim(0);
}

std::size_t peak_extra_memory(const std::function<void()>& work) {
  release_freed_memory();
  const std::size_t start = resident_bytes();
  std::atomic<bool> done{false};
  std::atomic<std::size_t> peak{start};
  std::thread sampler([&] {
    while (!done.load(std::memory_order_relaxed)) {
      peak.store(std::max(peak.load(), resident_bytes()));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  try {
    work();
  } catch (...) {
    done = true;
    sampler.join();
    throw;
  }
  peak.store(std::max(peak.load(), resident_bytes()));
  done = true;
  sampler.join();
  return peak.load() > start ? peak.load() - start : 0;
}

}  // namespace isomesh::cli
