#include "peak_memory.h"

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

std::size_t peak_extra_memory(const std::function<void()>& work) {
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
