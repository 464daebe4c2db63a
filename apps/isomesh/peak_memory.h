#pragma once
// Peak memory of a piece of work: a thread samples the process's resident
// set (/proc/self/statm) every millisecond while the work runs; the result is
// the peak above the resident set at the start. Freed memory is given back
// first and buffers of 1 MiB and more come from mmap (see
// release_freed_memory), so successive runs do not hide each other's peaks.
// Costs a little time: measure memory and time in separate runs.
#include <cstddef>
#include <functional>

namespace isomesh::cli {

std::size_t resident_bytes();  // now, 0 where /proc is missing
// Gives freed heap memory back to the system (glibc), so the next
// measurement starts from what is really in use.
void release_freed_memory();

// Runs `work` and returns its peak resident bytes above the start.
std::size_t peak_extra_memory(const std::function<void()>& work);

}  // namespace isomesh::cli
