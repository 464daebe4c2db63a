#include "isomesh/core/parallel.h"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace isomesh {

struct ThreadLimit::Impl {
  tbb::global_control control;
  explicit Impl(int threads) : control(tbb::global_control::max_allowed_parallelism, std::size_t(threads)) {}
};

ThreadLimit::ThreadLimit(int threads) {
  if (threads < 0 || threads > max_thread_count())
    throw std::invalid_argument("thread count " + std::to_string(threads) + " is outside 0.." + std::to_string(max_thread_count()));
  if (threads > 0) impl_ = std::make_unique<Impl>(threads);
}
ThreadLimit::~ThreadLimit() = default;

int default_thread_count() { return tbb::info::default_concurrency(); }

int max_thread_count() { return 4 * std::max(1, default_thread_count()); }

}  // namespace isomesh
