#pragma once
// Tests labelled "heavy" (tests/CMakeLists.txt) loop over many cases; under
// the sanitizers scripts/sanitize.sh sets ISOMESH_HEAVY_STRIDE=N and they run
// every N-th case only (a bounded subset), elsewhere all of them.
#include <cstdlib>
#include <cstddef>
#include <string>

namespace isomesh::test {

inline std::size_t heavy_stride() {
  const char* s = std::getenv("ISOMESH_HEAVY_STRIDE");
  if (!s || !*s) return 1;
  const long n = std::strtol(s, nullptr, 10);
  return n > 1 ? std::size_t(n) : 1;
}

}  // namespace isomesh::test
