#pragma once
// Allocator for large output buffers (mesh vertices and triangles).
//
// Two costs dominate filling a fresh buffer of tens of megabytes: zeroing it on
// resize, although every element is written afterwards, and a page fault per
// 4 KiB page on first touch. This allocator default-initialises elements
// (no zeroing pass for trivial types) and asks the kernel for transparent huge
// pages on large blocks (one fault per 2 MiB where the kernel allows it).
#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>

#include <sys/mman.h>

namespace isomesh {

template <typename T>
class BulkAllocator {
 public:
  using value_type = T;
  BulkAllocator() noexcept = default;
  template <typename U>
  BulkAllocator(const BulkAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    if (bytes >= kHugePage) {
      const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
      void* p = std::aligned_alloc(kHugePage, rounded);
      if (!p) throw std::bad_alloc();
      // Huge pages for the whole 2 MiB pages of the buffer only: a huge page
      // over the tail would make all of it resident (up to 2 MiB more per
      // buffer than is used); the tail gets 4 KiB pages. Advice only:
      // failure is harmless.
      ::madvise(p, bytes / kHugePage * kHugePage, MADV_HUGEPAGE);
      return static_cast<T*>(p);
    }
    void* p = std::malloc(bytes == 0 ? 1 : bytes);
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }

  // Default-initialise (no zeroing) when constructed without arguments.
  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  friend bool operator==(const BulkAllocator&, const BulkAllocator&) noexcept { return true; }

 private:
  static constexpr std::size_t kHugePage = std::size_t(2) << 20;
};

}  // namespace isomesh
