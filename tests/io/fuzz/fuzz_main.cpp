// libFuzzer's entry for one target, chosen at build time
// (ISOMESH_FUZZ_TARGET, the function's name in fuzz_targets.h).
#include "fuzz_targets.h"

#ifndef ISOMESH_FUZZ_TARGET
#error "define ISOMESH_FUZZ_TARGET to a function of fuzz_targets.h"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)isomesh::fuzz::ISOMESH_FUZZ_TARGET(data, size);
  return 0;
}
